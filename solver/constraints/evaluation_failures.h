// Counting the residual evaluations that failed: a block returned false (a plugin that cannot
// evaluate, NaN from the dynamics) or produced a non-finite residual. Ceres rejects such a
// trial step without a word, so a plugin with a NaN region showed up only as steps of size 0;
// the outer loop reports the count on every progress line and the last failure (block and
// its first parameter block, e.g. the knot state x_i of "dynamics defect, interval 12").
//
//   auto failures = std::make_shared<EvaluationFailures>();
//   problem.AddResidualBlock(new FailureCountingCostFunction(f, "obstacle 0, knot 3",
//                                                            failures), ...);
//   ... failures->count(), failures->Last()
//
// Thread-safe: Ceres evaluates residual blocks from several threads.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_EVALUATION_FAILURES_H_
#define DIRTREL_SOLVER_CONSTRAINTS_EVALUATION_FAILURES_H_

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <ceres/cost_function.h>

namespace dirtrel {

class EvaluationFailures {
 public:
  void Record(const std::string& label, const double* values, int size) {
    count_.fetch_add(1);
    std::lock_guard<std::mutex> lock(mutex_);
    last_label_ = label;
    last_values_.assign(values, values + size);
  }

  std::int64_t count() const { return count_.load(); }

  // "dynamics defect, interval 12 at [0.61, -2.3]" (the block's first parameter block), or "".
  std::string Last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (last_label_.empty()) return "";
    std::ostringstream out;
    out.precision(6);
    out << last_label_ << " at [";
    for (size_t i = 0; i < last_values_.size(); ++i) out << (i ? ", " : "") << last_values_[i];
    out << "]";
    return out.str();
  }

 private:
  std::atomic<std::int64_t> count_{0};
  mutable std::mutex mutex_;
  std::string last_label_;
  std::vector<double> last_values_;
};

// Forwards to `inner` and records each failed evaluation in `failures`.
class FailureCountingCostFunction final : public ceres::CostFunction {
 public:
  FailureCountingCostFunction(std::shared_ptr<const ceres::CostFunction> inner,
                              std::string label, std::shared_ptr<EvaluationFailures> failures)
      : inner_(std::move(inner)), label_(std::move(label)), failures_(std::move(failures)) {
    set_num_residuals(inner_->num_residuals());
    *mutable_parameter_block_sizes() = inner_->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool evaluated = inner_->Evaluate(parameters, residuals, jacobians);
    bool finite = evaluated;
    for (int i = 0; finite && i < num_residuals(); ++i) finite = std::isfinite(residuals[i]);
    if (!finite) {
      const int size = parameter_block_sizes().empty() ? 0 : parameter_block_sizes()[0];
      failures_->Record(label_, size > 0 ? parameters[0] : nullptr, size);
    }
    return evaluated;  // unchanged: Ceres itself rejects non-finite residuals
  }

 private:
  const std::shared_ptr<const ceres::CostFunction> inner_;
  const std::string label_;
  const std::shared_ptr<EvaluationFailures> failures_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_EVALUATION_FAILURES_H_
