// Cart-pole with a force on the cart and unmodelled Coulomb friction (paper section 6.2;
// docs/examples.md).
//
//   x = [x, theta, xd, thetad], theta = 0 hangs down; u = force on the cart (N);
//   w = disturbance force on the cart (N). Manipulator form H qdd + C qd + G = B (u + w) + F:
//     H = [mc + mp, mp l cos; mp l cos, mp l^2],  C qd = [-mp l thetad^2 sin; 0],
//     G = [0; mp g l sin],  B = [1; 0],
//     F = [-sign(xd) mu (mc + mp) g; 0]   (Coulomb friction; mu = 0 while planning).
#include <string>
#include <vector>

#include "dirtrel/sdk.h"

namespace dirtrel_robots {

struct CartPole {
  static constexpr const char* kName = "cartpole";
  static constexpr int kNx = 4;
  static constexpr int kNu = 1;
  static constexpr int kNw = 1;
  static constexpr int kNq = 2;
  static std::vector<std::string> StateNames() { return {"x", "theta", "xdot", "thetadot"}; }
  static std::vector<std::string> InputNames() { return {"force"}; }
  static std::vector<std::string> DisturbanceNames() { return {"cart_force"}; }

  double mc = 1.0;   // cart mass, kg
  double mp = 0.2;   // pole tip mass, kg
  double l = 0.5;    // pole length, m
  double g = 9.81;   // gravity, m / s^2
  double mu = 0.0;   // Coulomb friction coefficient between cart and ground, 1

  static std::vector<dirtrel::sdk::Parameter<CartPole>> ParameterList() {
    using dirtrel::sdk::kNonNegative;
    using dirtrel::sdk::kPositive;
    return {{"mc", "kg", "cart mass", &CartPole::mc, kPositive},
            {"mp", "kg", "point mass at the pole tip", &CartPole::mp, kPositive},
            {"l", "m", "pole length", &CartPole::l, kPositive},
            {"g", "m/s^2", "gravitational acceleration", &CartPole::g, kNonNegative},
            {"mu", "1", "Coulomb friction coefficient (cart on ground)", &CartPole::mu,
             kNonNegative}};
  }

  // Coulomb friction force on the cart: -sign(xd) mu (mc + mp) g.
  template <typename T>
  T FrictionForce(const T& xd) const {
    using dirtrel::sdk::Constant;
    if (mu == 0.0) return Constant<T>(0.0);
    const double sign = xd > 0.0 ? 1.0 : (xd < 0.0 ? -1.0 : 0.0);
    return Constant<T>(-sign * mu * (mc + mp) * g);
  }

  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    using dirtrel::sdk::Constant;
    const T s = sin(x[1]);
    const T c = cos(x[1]);
    const T thd = x[3];
    const T Mc = Constant<T>(mc), Mp = Constant<T>(mp), L = Constant<T>(l), G = Constant<T>(g);
    // H qdd = rhs
    const T h11 = Mc + Mp, h12 = Mp * L * c, h22 = Mp * L * L;
    const T rhs1 = u[0] + w[0] + FrictionForce(x[2]) + Mp * L * thd * thd * s;
    const T rhs2 = -Mp * G * L * s;
    const T det = h11 * h22 - h12 * h12;  // = mp l^2 (mc + mp sin^2) > 0
    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = (h22 * rhs1 - h12 * rhs2) / det;
    xdot[3] = (h11 * rhs2 - h12 * rhs1) / det;
    return true;
  }
};

}  // namespace dirtrel_robots

DIRTREL_REGISTER_ROBOT(dirtrel_robots::CartPole)
