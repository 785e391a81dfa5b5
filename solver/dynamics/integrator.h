// Explicit one-step maps x_{i+1} = f_h(x_i, u_i, w) with u and w held over the interval
// (docs/examples.md, "Linearisation"):
//
//   euler      x + h f(x, u, w)
//   midpoint   x + h f(x + h/2 f(x, u, w), u, w)
//   rk4        x + h/6 (k1 + 2 k2 + 2 k3 + k4),  k1 = f(x), k2 = f(x + h/2 k1),
//              k3 = f(x + h/2 k2), k4 = f(x + h k3)
//
// One templated map serves the dynamics defect (T = Jet), TVLQR and the funnel's A, B, G
// (first-order Jets), and the funnel's derivatives of A, B, G (nested Jets), so the defect and
// the linearisation always agree.
#ifndef DIRTREL_SOLVER_DYNAMICS_INTEGRATOR_H_
#define DIRTREL_SOLVER_DYNAMICS_INTEGRATOR_H_

#include <vector>

#include "dirtrel/constant.h"
#include "dirtrel/robot_model.h"
#include "solver/dynamics/dynamics_bridge.h"
#include "solver/problem.h"

namespace dirtrel {

// x_next = f_h(x, u, w). Returns false if the dynamics failed at any stage.
template <typename T>
bool IntegratorStep(Integrator integrator, const RobotModel& robot, const T* x, const T* u,
                    const T* w, const T& h, T* x_next) {
  using sdk::Constant;
  const int nx = robot.NumStates();
  std::vector<T> k1(nx);
  if (!EvaluateDynamics(robot, x, u, w, k1.data())) return false;
  if (integrator == Integrator::kEuler) {
    for (int i = 0; i < nx; ++i) x_next[i] = x[i] + h * k1[i];
    return true;
  }
  const T half_h = Constant<T>(0.5) * h;
  std::vector<T> stage(nx), k2(nx);
  for (int i = 0; i < nx; ++i) stage[i] = x[i] + half_h * k1[i];
  if (!EvaluateDynamics(robot, stage.data(), u, w, k2.data())) return false;
  if (integrator == Integrator::kMidpoint) {
    for (int i = 0; i < nx; ++i) x_next[i] = x[i] + h * k2[i];
    return true;
  }
  std::vector<T> k3(nx), k4(nx);
  for (int i = 0; i < nx; ++i) stage[i] = x[i] + half_h * k2[i];
  if (!EvaluateDynamics(robot, stage.data(), u, w, k3.data())) return false;
  for (int i = 0; i < nx; ++i) stage[i] = x[i] + h * k3[i];
  if (!EvaluateDynamics(robot, stage.data(), u, w, k4.data())) return false;
  const T sixth_h = h / Constant<T>(6.0);
  const T two = Constant<T>(2.0);
  for (int i = 0; i < nx; ++i) {
    x_next[i] = x[i] + sixth_h * (k1[i] + two * k2[i] + two * k3[i] + k4[i]);
  }
  return true;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_INTEGRATOR_H_
