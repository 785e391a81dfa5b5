// PenalizedProblem: a ceres::Problem whose constraints are penalty residuals.
//
// Ceres minimises 1/2 sum |r|^2 subject to parameter bounds only, so every constraint is
// added as a residual that the outer loop (augmented_lagrangian.h) reshapes between solves:
//   AddCost        r = sqrt(cost_scale) r_cost                  (cost_term_residual.h)
//   AddEquality    r = sqrt(rho) c + lambda / sqrt(rho)         (equality_penalty_residual.h)
//   AddInequality  PHR penalty or log barrier on g >= 0         (inequality_residual.h)
// Each call also keeps the raw term (c, g or r_cost) to evaluate it in doubles, so the
// objective (costs only) and the constraint violation can be measured at the current
// parameter values.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PENALIZED_PROBLEM_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PENALIZED_PROBLEM_H_

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/problem.h>

#include "solver/constraints/constraint_block.h"
#include "solver/constraints/evaluation_failures.h"
#include "solver/constraints/penalty_state.h"
#include "solver/residuals/autodiff.h"

namespace dirtrel {

struct ViolationReport {
  double equality = 0.0;    // max |c|
  double inequality = 0.0;  // max max(0, -g)
  double min_slack = kNoInequalities;  // min g over all inequalities
  std::string worst;        // label of the most violated block
  bool evaluation_failed = false;
  // max over the inequality rows of min(g, lambda / rho) where g > 0: a multiplier kept on a
  // constraint that is not active (PHR complementarity). Not part of max(): a feasible point
  // where it is positive is no KKT point (two bounds of one variable could both carry a
  // multiplier and hold it between them, anywhere but at the optimum).
  double complementarity = 0.0;
  double max() const { return equality > inequality ? equality : inequality; }
  static constexpr double kNoInequalities = 1e300;
};

// A constraint block that is not met: its label ("obstacle 0, knot 12") and violation.
struct UnmetConstraint {
  std::string label;
  double violation = 0.0;
};

namespace penalized_detail {
template <class T>
struct IsCostFunctionPointer : std::false_type {};
template <class T>
struct IsCostFunctionPointer<std::unique_ptr<T>>
    : std::is_base_of<ceres::CostFunction, T> {};
// A residual functor: anything but a std::unique_ptr to a ceres::CostFunction.
template <class F>
using EnableIfFunctor = std::enable_if_t<!IsCostFunctionPointer<F>::value, int>;
}  // namespace penalized_detail

class PenalizedProblem {
 public:
  explicit PenalizedProblem(ceres::Problem::Options options = ceres::Problem::Options());

  ceres::Problem& problem() { return *problem_; }
  PenaltyState& state() { return *state_; }
  const PenaltyState& state() const { return *state_; }
  // The evaluations of this problem's residual blocks inside the solver that failed.
  const EvaluationFailures& failures() const { return *failures_; }

  // Each Add returns the residual block it added to problem().
  // A residual block is given either as a functor (residuals/autodiff.h), which is autodiffed
  // with DynamicAutoDiffCostFunction, or as a ready ceres::CostFunction (e.g. one with
  // analytic derivatives). `group` names the part of the objective a cost belongs to
  // ("nominal", "robust").
  template <class Functor, penalized_detail::EnableIfFunctor<Functor> = 0>
  ceres::ResidualBlockId AddCost(Functor cost, std::vector<double*> blocks, std::string label,
                                 std::string group = "nominal") {
    return AddCost(MakeAutoDiffCostFunction(std::move(cost)), std::move(blocks),
                   std::move(label), std::move(group));
  }
  // `hessian`: as AddEquality's.
  ceres::ResidualBlockId AddCost(std::unique_ptr<ceres::CostFunction> cost,
                                 std::vector<double*> blocks, std::string label,
                                 std::string group = "nominal",
                                 std::shared_ptr<const WeightedHessian> hessian = nullptr);

  template <class Functor, penalized_detail::EnableIfFunctor<Functor> = 0>
  ceres::ResidualBlockId AddEquality(Functor constraint, std::vector<double*> blocks,
                                     std::string label) {
    return AddEquality(MakeAutoDiffCostFunction(std::move(constraint)), std::move(blocks),
                       std::move(label));
  }
  // `hessian`: the block's exact second derivatives, if it has them (weighted_hessian.h);
  // solvers that use second derivatives difference its Jacobian else.
  ceres::ResidualBlockId AddEquality(std::unique_ptr<ceres::CostFunction> constraint,
                                     std::vector<double*> blocks, std::string label,
                                     std::shared_ptr<const WeightedHessian> hessian = nullptr);

  // `delta`: the barrier's activation scale per component (empty: 1 for all).
  template <class Functor, penalized_detail::EnableIfFunctor<Functor> = 0>
  ceres::ResidualBlockId AddInequality(Functor constraint, std::vector<double*> blocks,
                                       std::string label, std::vector<double> delta = {}) {
    return AddInequality(MakeAutoDiffCostFunction(std::move(constraint)), std::move(blocks),
                         std::move(label), std::move(delta));
  }
  ceres::ResidualBlockId AddInequality(std::unique_ptr<ceres::CostFunction> constraint,
                                       std::vector<double*> blocks, std::string label,
                                       std::vector<double> delta = {});

  // Sum of the cost terms at the current parameter values (cost_scale ignored), of one group
  // or (empty) of all. NaN if any term cannot be evaluated.
  double Objective(const std::string& group = "") const;
  // Violation of every constraint at the current parameter values.
  ViolationReport Violation() const;
  // The constraint blocks violated by more than `tolerance` (the largest violation of each
  // block's rows, infinity where it cannot be evaluated), largest first.
  std::vector<UnmetConstraint> UnmetConstraints(double tolerance) const;
  // lambda += rho c (equalities); lambda = max(0, lambda - rho g) (inequalities), with each
  // block's rho.
  void UpdateMultipliers();
  // Every block's penalty weight (projected blocks keep theirs; so below: those updates act
  // on the penalised blocks only).
  void SetPenalty(double rho);
  // Multiplies the penalty weight of every block whose violation exceeds `threshold` by
  // `factor` (at most max_rho): the penalty grows only where the constraint does not yield.
  // A negative threshold grows every block.
  void GrowPenalty(double factor, double threshold, double max_rho);
  double MaxPenalty() const;
  void ResetMultipliers();
  // First-order estimate of the equality multipliers at the current point: the least-squares
  // solution of grad f + J_c' lambda = 0 (Nocedal & Wright, eq. 18.21), from one sparse
  // factorisation of J_c J_c'. Inequality multipliers are set to 0. Started from a feasible
  // point (DIRTREL after DIRTRAN, or after the feasibility phase), the outer loop then needs
  // far fewer iterations than from lambda = 0, where the costs first pull the constraints
  // open. Returns false (multipliers unchanged) if the evaluation fails.
  bool EstimateEqualityMultipliers();
  bool HasInequalities() const;
  // The residual blocks of every inequality, for SolveProjectedLm's working-set model.
  std::vector<ceres::ResidualBlockId> InequalityResidualBlocks() const;
  // Marks the equality blocks `blocks` (indices as in constraint_block) as restored by a
  // projection (ConstraintBlock::projected): rho = 1 (their residual is c), lambda = 0, and no
  // outer update touches them. Returns their residual blocks, for SolveProjectedLm.
  std::vector<ceres::ResidualBlockId> SetProjected(const std::vector<int>& blocks);
  int NumConstraintBlocks() const { return int(constraints_.size()); }
  // Constraint block k (0 <= k < NumConstraintBlocks()), in the order they were added.
  const ConstraintBlock& constraint_block(int k) const { return *constraints_.at(size_t(k)); }
  ConstraintBlock& constraint_block(int k) { return *constraints_.at(size_t(k)); }
  // Cost term k (0 <= k < NumCostTerms()), in the order they were added: its label, group and
  // raw residual r_cost (the objective is 1/2 |r_cost|^2).
  int NumCostTerms() const { return int(costs_.size()); }
  const std::string& cost_label(int k) const { return costs_.at(size_t(k)).label; }
  const std::string& cost_group(int k) const { return costs_.at(size_t(k)).group; }
  const RawBlock& cost_raw(int k) const { return costs_.at(size_t(k)).raw; }

 private:
  struct CostTerm {
    std::string label;
    std::string group;
    int size;
    std::function<bool(double*)> evaluate;
    RawBlock raw;  // the counting cost function and its parameter blocks
    ceres::ResidualBlockId id = nullptr;
  };

  // `counted`: `raw` wrapped to record failed evaluations (evaluation_failures.h).
  std::shared_ptr<ConstraintBlock> NewBlock(std::shared_ptr<const ceres::CostFunction> raw,
                                            std::shared_ptr<const ceres::CostFunction> counted,
                                            const std::vector<double*>& blocks,
                                            std::string label, ConstraintKind kind);

  std::shared_ptr<PenaltyState> state_;
  std::shared_ptr<EvaluationFailures> failures_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<CostTerm> costs_;
  std::vector<std::shared_ptr<ConstraintBlock>> constraints_;
  std::vector<ceres::ResidualBlockId> constraint_ids_;  // parallel to constraints_
  // The blocks the outer loop's penalty and multiplier updates act on: every constraint block
  // except the projected ones (SetProjected removes them).
  std::vector<std::shared_ptr<ConstraintBlock>> penalized_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PENALIZED_PROBLEM_H_
