// Dynamics defect of one interval, in derivative form (docs/design.md: convergence):
//
//   c_i = (x_{i+1} - f_h(x_i, u_i, 0)) / h          (nx residuals)
//
// Parameter blocks: x_i (nx), u_i (nu), h (1), x_{i+1} (nx). Dividing by h keeps the penalty
// from favouring small steps (unscaled, the solver drives h to its lower bound); c_i = 0 is the
// same constraint. An equality constraint: the augmented Lagrangian wraps it.
#ifndef DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_RESIDUAL_H_

#include <memory>
#include <vector>

#include "dirtrel/constant.h"
#include "dirtrel/robot_model.h"
#include "solver/dynamics/integrator.h"
#include "solver/problem.h"

namespace dirtrel {

class DynamicsDefectResidual {
 public:
  DynamicsDefectResidual(std::shared_ptr<const RobotModel> robot, Integrator integrator)
      : robot_(std::move(robot)),
        integrator_(integrator),
        nx_(robot_->NumStates()),
        nu_(robot_->NumInputs()),
        nw_(robot_->NumDisturbances()) {}

  std::vector<int> ParameterBlockSizes() const { return {nx_, nu_, 1, nx_}; }
  int NumResiduals() const { return nx_; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    const T* x = p[0];
    const T* u = p[1];
    const T& h = p[2][0];
    const T* x_next = p[3];
    if (!(sdk::ValueOf(h) > 0.0)) return false;  // a trial step past h = 0
    std::vector<T> w(nw_ > 0 ? nw_ : 1, sdk::Constant<T>(0.0));
    std::vector<T> f(nx_);
    if (!IntegratorStep(integrator_, *robot_, x, u, w.data(), h, f.data())) return false;
    for (int i = 0; i < nx_; ++i) residual[i] = (x_next[i] - f[i]) / h;
    return true;
  }

 private:
  std::shared_ptr<const RobotModel> robot_;
  const Integrator integrator_;
  const int nx_, nu_, nw_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_RESIDUAL_H_
