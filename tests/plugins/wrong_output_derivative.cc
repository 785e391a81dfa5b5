// Test plugin "wrong_output_derivative": the damped oscillator of damped_oscillator.h with
// right derivatives, and a task-space output whose derivative is deliberately wrong, for
// negative tests of the output check (tests/plugin_derivatives_test.cc, dirtrel_check_plugin).
//
//   output "tip" (2):  h_0 = sin(position),  h_1 = position velocity
//
// THE WRONG ENTRY: d h_1 / d velocity. For the SDK's Jet types h_1 is written as
// position velocity + kOutputJacobianError (velocity - value(velocity)), which has the right
// value (the added term is zero) but a derivative off by kOutputJacobianError = 0.5; Output()
// in doubles is right, so central differences see the true derivative. The second derivative
// of the added term is zero, so the output Hessian stays right: a checker must name
// "d tip[1] / d x[velocity]" and nothing else.
#include <type_traits>
#include <vector>

#include "dirtrel/sdk.h"
#include "tests/plugins/damped_oscillator.h"

namespace dirtrel_test_plugins {

struct WrongOutputDerivative : DampedOscillator<WrongOutputDerivative> {
  static constexpr const char* kName = "wrong_output_derivative";

  static constexpr double kOutputJacobianError = 0.5;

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
