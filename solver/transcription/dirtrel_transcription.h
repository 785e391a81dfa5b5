// DIRTREL (paper eq. 32) as a penalised Ceres problem with lifted P and S (docs/design.md:
// funnel, lifting). On top of the DIRTRAN terms (transcription.h), one functor each
// (residuals/; the list is transcription/lifted_terms.h):
//   per interval i   Riccati defect (x_i, u_i, h, P_{i+1}, P_i)              equality
//                    funnel defect (x_i, u_i, h, P_{i+1}, S_i, S_{i+1})        equality
//                    funnel cost (x_i, u_i, h, P_{i+1}, S_i)                   cost, "robust"
//                    robust input bounds (x_i, u_i, h, P_{i+1}, S_i)           inequality
//   per knot i       robust state bounds, robust obstacles (x_i, S_i)         inequality
//   terminal         terminal funnel cost (S_{N-1})                            cost, "robust"
// Every block touches one knot pair, so the Jacobian is block-banded and SPARSE_NORMAL_CHOLESKY
// factors it in time linear in N. A_i, B_i, G_i come from the LinearizationCache, which must
// be the problem's evaluation callback.
#ifndef DIRTREL_SOLVER_TRANSCRIPTION_DIRTREL_TRANSCRIPTION_H_
#define DIRTREL_SOLVER_TRANSCRIPTION_DIRTREL_TRANSCRIPTION_H_

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/robot_model.h"
#include "solver/constraints/penalized_problem.h"
#include "solver/dynamics/linearization_cache.h"
#include "solver/problem.h"
#include "solver/transcription/funnel_variables.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

// A factor F (nx x r) with F F' = E_1, r = rank E_1 (eigenvalues above 1e-12 max(1, |E_1|)).
Eigen::MatrixXd InitialFunnelFactor(const Eigen::MatrixXd& E1);

// The cache's knot pointers into `vars` and (for the closed-loop layer) `funnel`, one per
// interval.
std::vector<LinearizationCache::KnotPointers> CacheKnots(TrajectoryVariables* vars,
                                                         FunnelVariables* funnel);

// P and S by the exact recursions (TVLQR backward, funnel forward) on the nominal trajectory
// in `vars`, so that the lifted defects start at zero.
FunnelVariables InitialFunnel(const Problem& problem, const RobotModel& robot,
                              const TrajectoryVariables& vars);

// Adds every DIRTREL term; returns the indices (PenalizedProblem::constraint_block) of the
// Riccati and funnel defect blocks, which ProjectLiftedVariables restores.
std::vector<int> AddDirtrelTerms(const Problem& problem, std::shared_ptr<const RobotModel> robot,
                                 std::shared_ptr<const LinearizationCache> cache,
                                 TrajectoryVariables* vars, FunnelVariables* funnel,
                                 PenalizedProblem* out);

// Rewrites P and S in `funnel` (in place: they are the problem's parameter blocks) by the exact
// recursions on the nominal trajectory in `vars`, so every Riccati and funnel defect is zero.
// Returns false, leaving `funnel` unchanged, if the dynamics or TVLQR fail there or the result
// is not finite.
bool ProjectLiftedVariables(const Problem& problem, const RobotModel& robot,
                            const TrajectoryVariables& vars, FunnelVariables* funnel);

// Everything a DIRTREL solve optimises over `vars` (which must outlive it): the lifted
// variables initialised by the exact recursions, the linearisation cache (with its closed-loop
// layer) as the problem's evaluation callback, and the penalised problem with every term.
struct DirtrelProblem {
  FunnelVariables funnel;
  std::vector<int> lifted_defects;  // the Riccati and funnel defect blocks
  std::shared_ptr<LinearizationCache> cache;
  std::unique_ptr<PenalizedProblem> penalized;
};
std::unique_ptr<DirtrelProblem> MakeDirtrelProblem(const Problem& problem,
                                                   std::shared_ptr<const RobotModel> robot,
                                                   TrajectoryVariables* vars);

// From the lifted variables: K_i from P_{i+1} and the linearisation, E_i = S_i S_i', and
// l_W = sum |Q^l^1/2 S_i|^2 + |R^l^1/2 K_i S_i|^2 + |Q_N^l^1/2 S_N|^2.
struct LiftedFunnel {
  std::vector<Eigen::MatrixXd> K, P, E;
  double robust_cost = 0.0;
};
LiftedFunnel EvaluateLiftedFunnel(const Problem& problem, const RobotModel& robot,
                                  const TrajectoryVariables& vars, const FunnelVariables& funnel);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TRANSCRIPTION_DIRTREL_TRANSCRIPTION_H_
