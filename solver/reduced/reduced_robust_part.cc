#include "solver/reduced/reduced_robust_part.h"

#include <cmath>
#include <vector>

#include "solver/constraints/penalty_decorator.h"

namespace dirtrel {

ReducedRobustPart::ReducedRobustPart(const ReducedDirtrelProblem* problem,
                                     const TrajectoryVariables* vars)
    : problem_(problem), vars_(vars) {}

bool ReducedRobustPart::Map(Eigen::VectorXd* values, Eigen::VectorXd* slopes) const {
  const ReducedEvaluation& e = *problem_->evaluation;
  const Eigen::VectorXd& o = e.residuals();
  values->resize(o.size());
  slopes->resize(o.size());
  const auto& outputs = e.funnel().outputs();
  const ceres::Problem& ceres_problem = problem_->penalized->problem();
  for (size_t k = 0; k < outputs.size(); ++k) {
    const auto* decorator = dynamic_cast<const PenaltyDecorator*>(
        ceres_problem.GetCostFunctionForResidualBlock(problem_->output_blocks[k]));
    if (decorator == nullptr) return false;
    for (int i = 0; i < outputs[k].rows; ++i) {
      const int row = outputs[k].first_row + i;
      if (!decorator->Apply(i, o[row], &(*values)[row], &(*slopes)[row])) return false;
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
  if (!e.Prepare(e.Point(*vars_), true)) return false;
  Eigen::VectorXd r, slope;
  if (!Map(&r, &slope)) return false;
  const Eigen::MatrixXd J = slope.asDiagonal() * e.jacobian();
  *JtJ = Eigen::MatrixXd::Zero(J.cols(), J.cols());
  JtJ->selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
  *JtJ = JtJ->selfadjointView<Eigen::Lower>();
  return JtJ->allFinite();
}

}  // namespace dirtrel
