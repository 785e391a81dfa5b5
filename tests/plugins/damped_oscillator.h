// The system the wrong-derivative test plugins are built on (wrong_derivative.cc,
// wrong_output_derivative.cc), each adding one deliberate mistake:
//
//   x = [position, velocity], u = [force], w = [push]
//   f_0 = velocity
//   f_1 = -k sin(position) - c velocity + (1 + position^2 / 10) force + push
//
// `Self` is the plugin's model struct (for the parameters' member pointers).
#ifndef DIRTREL_TESTS_PLUGINS_DAMPED_OSCILLATOR_H_
#define DIRTREL_TESTS_PLUGINS_DAMPED_OSCILLATOR_H_

#include <string>
#include <vector>

#include "dirtrel/sdk.h"

namespace dirtrel_test_plugins {

template <class Self>
struct DampedOscillator {
  static constexpr int kNx = 2;
  static constexpr int kNu = 1;
  static constexpr int kNw = 1;
  static constexpr int kNq = 1;
  static std::vector<std::string> StateNames() { return {"position", "velocity"}; }
  static std::vector<std::string> InputNames() { return {"force"}; }
  static std::vector<std::string> DisturbanceNames() { return {"push"}; }

  double k = 2.0;  // stiffness, 1/s^2
  double c = 0.3;  // damping, 1/s

  static std::vector<dirtrel::sdk::Parameter<Self>> ParameterList() {
    return {{"k", "1/s^2", "stiffness", &Self::k, dirtrel::sdk::kNonNegative},
            {"c", "1/s", "damping", &Self::c, dirtrel::sdk::kNonNegative}};
  }

  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    using dirtrel::sdk::Constant;
    const T gain = Constant<T>(1.0) + x[0] * x[0] / Constant<T>(10.0);
    xdot[0] = x[1];
    xdot[1] = -Constant<T>(k) * sin(x[0]) - Constant<T>(c) * x[1] + gain * u[0] + w[0];
    return true;
  }
};

}  // namespace dirtrel_test_plugins

#endif  // DIRTREL_TESTS_PLUGINS_DAMPED_OSCILLATOR_H_
