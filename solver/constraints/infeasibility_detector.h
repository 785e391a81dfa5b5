// Local infeasibility of the augmented-Lagrangian outer loop: the penalty grows and the
// violation does not fall.
//
// Each outer iteration ends at a (near) stationary point of the penalised subproblem. If the
// constraints can be met near the iterate, a larger penalty rho pulls the violation down
// (roughly as 1 / rho). If the inner solves converge, rho grows by kMinRhoGrowth or more (or
// sits at max_rho) over kWindow iterations of one phase, and the violation falls by less than
// kMinDecrease over them, the iterate is a local minimiser of the violation with a positive
// value: no feasible point is near, and more iterations will not find one. An inner solve that
// hit its iteration cap proves nothing (the LM may just be slow), so it restarts the window.
//
//   InfeasibilityDetector detector(options.tolerance, options.max_rho);
//   ... after each inner solve:
//   detector.Observe(phase, vmax, rho, inner_converged);
//   if (detector.Infeasible()) { status = "infeasible"; break; }
#ifndef DIRTREL_SOLVER_CONSTRAINTS_INFEASIBILITY_DETECTOR_H_
#define DIRTREL_SOLVER_CONSTRAINTS_INFEASIBILITY_DETECTOR_H_

#include <deque>

namespace dirtrel {

class InfeasibilityDetector {
 public:
  static constexpr int kWindow = 4;              // outer iterations, one phase
  static constexpr double kMinRhoGrowth = 100.0;  // rho_end / rho_start over the window
  static constexpr double kMinDecrease = 0.1;     // violation must fall by 10% to count

  InfeasibilityDetector(double tolerance, double max_rho)
      : tolerance_(tolerance), max_rho_(max_rho) {}

  // One outer iteration's end: `phase` identifies the phase (a change restarts the window).
  void Observe(int phase, double violation, double rho, bool inner_converged) {
    if (phase != phase_ || !inner_converged || !(violation > tolerance_)) window_.clear();
    phase_ = phase;
    if (!inner_converged || !(violation > tolerance_)) return;
    window_.push_back({violation, rho});
    while (static_cast<int>(window_.size()) > kWindow) window_.pop_front();
  }

  bool Infeasible() const {
    if (static_cast<int>(window_.size()) < kWindow) return false;
    const Sample& first = window_.front();
    const Sample& last = window_.back();
    const bool rho_grew = last.rho >= kMinRhoGrowth * first.rho || last.rho >= max_rho_;
    return rho_grew && last.violation > (1.0 - kMinDecrease) * first.violation;
  }

  // The penalty at the start and the end of the window (for the message).
  double WindowStartRho() const { return window_.empty() ? 0.0 : window_.front().rho; }
  double WindowEndRho() const { return window_.empty() ? 0.0 : window_.back().rho; }

 private:
  struct Sample {
    double violation, rho;
  };
  const double tolerance_, max_rho_;
  int phase_ = -1;
  std::deque<Sample> window_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_INFEASIBILITY_DETECTOR_H_
