// Test plugin "wrong_derivative": the damped oscillator of damped_oscillator.h, whose analytic
// Jacobian is deliberately wrong in exactly one entry, for negative tests of the derivative
// checker (tests/plugin_derivatives_test.cc) and of dirtrel_check_plugin.
//
// THE WRONG ENTRY: d f_1 / d u (row 1, column nx + 0 = 2 of the Jacobian), which Jacobian()
// reports as (1 + position^2 / 10) + jacobian_error, i.e. off by the parameter jacobian_error
// (default kJacobianError = 0.5; a problem file's -2 flips the entry's sign near position 0, so
// that a solve stalls: tests/stall_derivative_check_test.cc). Every other entry,
// the value, and the Hessian (derived by the SDK with nested Jets from Dynamics, since the model
// has no Hessian member) are right. So a checker must report "d f[velocity] / d u[force]" and
// nothing about the Hessian: differences of the wrong Jacobian see a constant offset, which
// cancels.
#include <cmath>

#include "dirtrel/sdk.h"
#include "tests/plugins/damped_oscillator.h"

namespace dirtrel_test_plugins {

struct WrongDerivative : DampedOscillator<WrongDerivative> {
  static constexpr const char* kName = "wrong_derivative";

  // The default error added to d f_1 / d u.
  static constexpr double kJacobianError = 0.5;

  double jacobian_error = kJacobianError;

  static std::vector<dirtrel::sdk::Parameter<WrongDerivative>> ParameterList() {
    auto list = DampedOscillator<WrongDerivative>::ParameterList();
    list.push_back({"jacobian_error", "1", "the error added to d f[velocity] / d u[force]",
                    &WrongDerivative::jacobian_error, dirtrel::sdk::kAnyValue});
    return list;
  }

  // Analytic Jacobian (row-major 2 x 4, z = [position, velocity, force, push]), right except
  // for d f_1 / d u.
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const {
    Dynamics(x, u, w, xdot);
    const double gain = 1.0 + x[0] * x[0] / 10.0;
    const double row0[4] = {0.0, 1.0, 0.0, 0.0};
    const double row1[4] = {-k * std::cos(x[0]) + x[0] / 5.0 * u[0], -c,
                            gain + jacobian_error,  // WRONG on purpose (true value: gain)
                            1.0};
    for (int j = 0; j < 4; ++j) {
      jacobian[j] = row0[j];
      jacobian[4 + j] = row1[j];
    }
    return true;
  }
};

}  // namespace dirtrel_test_plugins

DIRTREL_REGISTER_ROBOT(dirtrel_test_plugins::WrongDerivative)
