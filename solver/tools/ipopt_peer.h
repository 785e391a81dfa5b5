// IPOPT as a peer for the benchmark only (dirtrel_benchmark --mode=nlp): the nonlinear program
// of a PenalizedProblem (optimizer/nlp_blocks.h) through IPOPT's TNLP interface, with the same
// blocks' values, Jacobians and Hessians (NlpBlocks::BlockHessian) that the interior-point
// method uses. Built only when Debian's coinor-libipopt-dev is installed (DIRTREL_HAVE_IPOPT);
// the solver itself never depends on it.
#ifndef DIRTREL_SOLVER_TOOLS_IPOPT_PEER_H_
#define DIRTREL_SOLVER_TOOLS_IPOPT_PEER_H_

#include <string>

#include "solver/constraints/penalized_problem.h"

namespace dirtrel {

struct IpoptPeerResult {
  bool converged = false;
  std::string status;  // IPOPT's ApplicationReturnStatus, as a number and a word
  int iterations = 0;
  double seconds = 0.0;
  double objective = 0.0;
};

// Solves from the problem's current parameter values, in place. `tolerance`: IPOPT's `tol`
// and `constr_viol_tol`.
IpoptPeerResult SolveWithIpopt(PenalizedProblem* problem, double tolerance, int max_iterations);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TOOLS_IPOPT_PEER_H_
