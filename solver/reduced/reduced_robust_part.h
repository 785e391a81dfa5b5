// The reduced formulation's robust terms as a DenseResidualPart (dense_residual_part.h): the
// funnel costs and the robust constraints' penalty residuals, r_k = phi_k(o_k(y)), where o_k
// is a robust output of ReducedFunnel and phi_k the map of its penalty residual block (a cost's
// scale, an inequality's PHR or barrier term: penalty_decorator.h). Their gradient
//
//   J'r = J_o' W,     W_k = phi_k'(o_k) phi_k(o_k),
//
// is one adjoint sweep of ReducedFunnel. J_o itself is never formed: GaussNewton sums
// J_o' diag(phi'^2) J_o over the active rows from tangent sweeps (ReducedFunnel::WeightedGram).
#ifndef DIRTREL_SOLVER_REDUCED_REDUCED_ROBUST_PART_H_
#define DIRTREL_SOLVER_REDUCED_REDUCED_ROBUST_PART_H_

#include <vector>

#include <Eigen/Core>

#include "solver/constraints/penalty_decorator.h"
#include "solver/optimizer/dense_residual_part.h"
#include "solver/reduced/reduced_transcription.h"

namespace dirtrel {

class ReducedRobustPart final : public DenseResidualPart {
 public:
  // `problem` (and its trajectory) must outlive this object. std::logic_error if an output's
  // residual block is not a penalty residual.
  ReducedRobustPart(const ReducedDirtrelProblem* problem, const TrajectoryVariables* vars);

  bool Evaluate(double* cost, Eigen::VectorXd* gradient) override;
  bool GaussNewton(Eigen::MatrixXd* JtJ) override;

 private:
  // The penalty map at the current point: r into `values`, phi' into `slopes`.
  bool Map(Eigen::VectorXd* values, Eigen::VectorXd* slopes) const;

  const ReducedDirtrelProblem* problem_;
  const TrajectoryVariables* vars_;
  std::vector<const PenaltyDecorator*> maps_;  // per output: its residual block's map
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_REDUCED_REDUCED_ROBUST_PART_H_
