// The state shared by every penalised residual block during one ceres::Solve: the cost scale
// and the inequality mode (each constraint block has its own penalty weight rho). The outer loop (augmented_lagrangian.h)
// changes it between solves; residual blocks only read it (safe from Ceres' threads).
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PENALTY_STATE_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PENALTY_STATE_H_

namespace dirtrel {

enum class InequalityMode {
  kPenalty,  // PHR augmented Lagrangian: sqrt(rho) max(0, lambda/rho - g)
  kBarrier,  // log barrier: sqrt(2 mu phi(g / delta)); needs a strictly feasible start
};

struct PenaltyState {
  double cost_scale = 1.0;   // multiplies every cost term; 0 in the feasibility phase
  InequalityMode inequality_mode = InequalityMode::kPenalty;
  double mu = 1e-2;          // barrier weight
  // Penalty mode: the inequalities are penalised as g - shift delta >= 0, i.e. pushed inside
  // by a margin. The outer loop uses it once, to reach a strictly feasible point before the
  // switch to barriers (a PHR solution sits on the boundary, g ~ -1e-8).
  double inequality_shift = 0.0;
  // Penalty mode: the inequality residuals leave out their max(0, .) and report the linear
  // sqrt(rho) (lambda/rho + shift delta - g), negative where inactive, with its slope. Set
  // only while the projected LM evaluates: it takes the max itself and uses the inactive
  // rows' values and slopes for its piecewise model (projected_levenberg_marquardt.h).
  bool inactive_slopes = false;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PENALTY_STATE_H_
