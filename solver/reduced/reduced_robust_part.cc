#include "solver/reduced/reduced_robust_part.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace dirtrel {

ReducedRobustPart::ReducedRobustPart(const ReducedDirtrelProblem* problem,
                                     const TrajectoryVariables* vars)
    : problem_(problem), vars_(vars) {
  const ceres::Problem& ceres_problem = problem_->penalized->problem();
  for (ceres::ResidualBlockId id : problem_->output_blocks) {
    maps_.push_back(
        dynamic_cast<const PenaltyDecorator*>(ceres_problem.GetCostFunctionForResidualBlock(id)));
    if (maps_.back() == nullptr) {
      throw std::logic_error("ReducedRobustPart: a robust output is not a penalty residual");
    }
  }
}

bool ReducedRobustPart::Map(Eigen::VectorXd* values, Eigen::VectorXd* slopes) const {
  const ReducedEvaluation& e = *problem_->evaluation;
  const Eigen::VectorXd& o = e.residuals();
  values->resize(o.size());
  slopes->resize(o.size());
  const auto& outputs = e.funnel().outputs();
  for (size_t k = 0; k < outputs.size(); ++k) {
    for (int i = 0; i < outputs[k].rows; ++i) {
      const int row = outputs[k].first_row + i;
      if (!maps_[k]->Apply(i, o[row], &(*values)[row], &(*slopes)[row])) return false;
    }
  }
  return values->allFinite() && slopes->allFinite();
}

bool ReducedRobustPart::Evaluate(double* cost, Eigen::VectorXd* gradient) {
  ReducedEvaluation& e = *problem_->evaluation;
  const std::vector<double> y = e.Point(*vars_);
  if (!(gradient ? e.PrepareSweeps(y) : e.Prepare(y, false))) return false;
  Eigen::VectorXd r, slope;
  if (!Map(&r, &slope)) return false;
  *cost = 0.5 * r.squaredNorm();
  if (gradient) {
    *gradient = e.Adjoint(slope.cwiseProduct(r));
    if (!gradient->allFinite()) return false;
  }
  return std::isfinite(*cost);
}

bool ReducedRobustPart::GaussNewton(Eigen::MatrixXd* JtJ) {
  ReducedEvaluation& e = *problem_->evaluation;
  if (!e.PrepareSweeps(e.Point(*vars_))) return false;
  Eigen::VectorXd r, slope;
  if (!Map(&r, &slope)) return false;
  // (diag(phi') J_o)'(diag(phi') J_o); an inactive inequality row (phi' = 0) adds nothing.
  *JtJ = e.funnel().WeightedGram(slope.cwiseAbs2());
  return JtJ->allFinite();
}

}  // namespace dirtrel
