// Test plugin "wrong_output_derivative": right dynamics, and a task-space output whose
// derivative is deliberately wrong, for negative tests of the output check
// (tests/plugin_derivatives_test.cc, dirtrel_check_plugin).
//
//   x = [position, velocity], u = [force], w = [push]
//   f_0 = velocity,   f_1 = -k sin(position) - c velocity + force + push
//   output "tip" (2):  h_0 = sin(position),  h_1 = position velocity
//
// THE WRONG ENTRY: d h_1 / d velocity. For the SDK's Jet types h_1 is written as
// position velocity + kOutputJacobianError (velocity - value(velocity)), which has the right
// value (the added term is zero) but a derivative off by kOutputJacobianError = 0.5; Output()
// in doubles is right, so central differences see the true derivative. The second derivative
// of the added term is zero, so the output Hessian stays right: a checker must name
// "d tip[1] / d x[velocity]" and nothing else.
#include <string>
#include <type_traits>
#include <vector>

#include "dirtrel/sdk.h"

namespace dirtrel_test_plugins {

struct WrongOutputDerivative {
  static constexpr const char* kName = "wrong_output_derivative";
  static constexpr int kNx = 2;
  static constexpr int kNu = 1;
  static constexpr int kNw = 1;
  static constexpr int kNq = 1;
  static std::vector<std::string> StateNames() { return {"position", "velocity"}; }
  static std::vector<std::string> InputNames() { return {"force"}; }
  static std::vector<std::string> DisturbanceNames() { return {"push"}; }

  static constexpr double kOutputJacobianError = 0.5;

  double k = 2.0;  // stiffness, 1/s^2
  double c = 0.3;  // damping, 1/s

  static std::vector<dirtrel::sdk::Parameter<WrongOutputDerivative>> ParameterList() {
    return {{"k", "1/s^2", "stiffness", &WrongOutputDerivative::k, dirtrel::sdk::kNonNegative},
            {"c", "1/s", "damping", &WrongOutputDerivative::c, dirtrel::sdk::kNonNegative}};
  }

  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    using dirtrel::sdk::Constant;
    xdot[0] = x[1];
    xdot[1] = -Constant<T>(k) * sin(x[0]) - Constant<T>(c) * x[1] + u[0] + w[0];
    return true;
  }

  static std::vector<dirtrel::OutputInfo> OutputList() {
    return {{"tip", 2, "m", "sin(position) and position * velocity"}};
  }

  template <typename T>
  bool Output(int, const T* x, T* y) const {
    using dirtrel::sdk::Constant;
    y[0] = sin(x[0]);
    y[1] = x[0] * x[1];
    if constexpr (!std::is_same_v<T, double>) {
      // WRONG on purpose: zero in value, kOutputJacobianError in d / d velocity.
      y[1] += Constant<T>(kOutputJacobianError) * (x[1] - Constant<T>(dirtrel::sdk::ValueOf(x[1])));
    }
    return true;
  }
};

}  // namespace dirtrel_test_plugins

DIRTREL_REGISTER_ROBOT(dirtrel_test_plugins::WrongOutputDerivative)
