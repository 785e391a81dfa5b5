// Torque-limited pendulum with an uncertain mass (paper section 6.1; docs/examples.md).
//
//   x = [theta, thetadot], theta = 0 hangs down; u = torque (N m); w = added mass (kg).
//   m' = m + w,   thetadd = (u - m' g lc sin(theta) - b thetadot) / (m' lc^2)
//
// Outputs (task space, in the plane of the swing with the pivot at the origin, z up):
//   bob.position  = lc (sin theta, -cos theta)                 m
//   bob.velocity  = lc thetadot (cos theta, sin theta)         m/s
//
// The inertia follows the mass (I = m' lc^2), as in the paper's code, which swept m and kept
// I = m lc^2. The paper's text says "unit length"; its code used lc = 0.5, which is the default.
#include <string>
#include <vector>

#include "dirtrel/sdk.h"

namespace dirtrel_robots {

struct Pendulum {
  static constexpr const char* kName = "pendulum";
  static constexpr int kNx = 2;
  static constexpr int kNu = 1;
  static constexpr int kNw = 1;
  static constexpr int kNq = 1;
  static std::vector<std::string> StateNames() { return {"theta", "thetadot"}; }
  static std::vector<std::string> InputNames() { return {"torque"}; }
  static std::vector<std::string> DisturbanceNames() { return {"added_mass"}; }

  double m = 1.0;    // point mass, kg
  double lc = 0.5;   // pivot to the mass, m
  double b = 0.1;    // viscous damping at the pivot, N m s
  double g = 9.81;   // gravity, m / s^2

  static std::vector<dirtrel::sdk::Parameter<Pendulum>> ParameterList() {
    using dirtrel::sdk::kNonNegative;
    using dirtrel::sdk::kPositive;
    return {{"m", "kg", "point mass", &Pendulum::m, kPositive},
            {"lc", "m", "distance from the pivot to the mass", &Pendulum::lc, kPositive},
            {"b", "N m s", "viscous damping at the pivot", &Pendulum::b, kNonNegative},
            {"g", "m/s^2", "gravitational acceleration", &Pendulum::g, kNonNegative}};
  }

  static std::vector<dirtrel::OutputInfo> OutputList() {
    return {{"bob.position", 2, "m", "the mass in the swing plane (horizontal, vertical)"},
            {"bob.velocity", 2, "m/s", "the mass's velocity (horizontal, vertical)"}};
  }

  template <typename T>
  bool Output(int output, const T* x, T* y) const {
    using dirtrel::sdk::Constant;
    const T l = Constant<T>(lc);
    if (output == 0) {
      y[0] = l * sin(x[0]);
      y[1] = -l * cos(x[0]);
    } else {
      y[0] = l * x[1] * cos(x[0]);
      y[1] = l * x[1] * sin(x[0]);
    }
    return true;
  }

  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    using dirtrel::sdk::Constant;
    const T mass = Constant<T>(m) + w[0];
    const T l = Constant<T>(lc);
    const T inertia = mass * l * l;
    xdot[0] = x[1];
    xdot[1] = (u[0] - mass * Constant<T>(g) * l * sin(x[0]) - Constant<T>(b) * x[1]) / inertia;
    return true;
  }
};

}  // namespace dirtrel_robots

DIRTREL_REGISTER_ROBOT(dirtrel_robots::Pendulum)
