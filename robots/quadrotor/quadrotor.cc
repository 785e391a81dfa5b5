// Quadrotor with a world-frame disturbance force (paper section 6.3: through a forest in wind
// gusts). Rigid-body model of D. Mellinger, N. Michael and V. Kumar, "Trajectory generation and
// control for precise aggressive maneuvers with quadrotors", IJRR 31(5), 2012, with their
// vehicle's parameters.
//
//   x = [x, y, z, roll, pitch, yaw, xd, yd, zd, rolld, pitchd, yawd]: world position (m), ZYX
//   Euler angles (rad), R = Rz(yaw) Ry(pitch) Rx(roll) maps body to world, and their rates.
//   u = [u1, u2, u3, u4]: rotor thrusts (N when kF = 1), "+" layout in the body frame: rotor 1
//   at (+L, 0), 2 at (0, +L), 3 at (-L, 0), 4 at (0, -L); rotors 1 and 3 spin one way, 2 and 4
//   the other, so their drag moments about body z have signs +, -, +, -.
//   w = [wx, wy, wz]: a disturbance force in the world frame (N), e.g. a wind gust.
//
//   p_dd    = ([0, 0, -m g] + R [0, 0, kF (u1 + u2 + u3 + u4)] + w) / m
//   omega   = T(rpy) rpy_d,  T = [1, 0, -s_p; 0, c_r, s_r c_p; 0, -s_r, c_r c_p]  (body rates)
//   omega_d = I^-1 (tau - omega x I omega),  I = diag(Ixx, Iyy, Izz),
//   tau     = [L kF (u2 - u4), L kF (u3 - u1), kM (u1 - u2 + u3 - u4)]
//   rpy_dd  = T^-1 (omega_d - T_d rpy_d)
//
// with s_r = sin(roll), c_p = cos(pitch) etc. and T_d the time derivative of T along rpy_d.
// T is singular at pitch = +-pi/2 (det T = cos(pitch)): there Euler rates are undefined and
// Dynamics returns false. At hover every rotor carries m g / (4 kF) and xdot = 0.
//
// Derivatives: none written here; the SDK derives them with ceres::Jet (nz = 12 + 4 + 3 = 19).
#include <cmath>
#include <string>
#include <vector>

#include "dirtrel/sdk.h"

namespace dirtrel_robots {

struct Quadrotor {
  static constexpr const char* kName = "quadrotor";
  static constexpr int kNx = 12;
  static constexpr int kNu = 4;
  static constexpr int kNw = 3;
  static constexpr int kNq = 6;  // x = [q; qdot], q = [x, y, z, roll, pitch, yaw]
  static std::vector<std::string> StateNames() {
    return {"x",    "y",    "z",    "roll",    "pitch",    "yaw",
            "xdot", "ydot", "zdot", "rolldot", "pitchdot", "yawdot"};
  }
  static std::vector<std::string> InputNames() {
    return {"thrust_1", "thrust_2", "thrust_3", "thrust_4"};
  }
  static std::vector<std::string> DisturbanceNames() { return {"force_x", "force_y", "force_z"}; }

  double m = 0.5;       // mass, kg
  double Ixx = 0.0023;  // moment of inertia about body x, kg m^2
  double Iyy = 0.0023;  // moment of inertia about body y, kg m^2
  double Izz = 0.004;   // moment of inertia about body z, kg m^2
  double L = 0.175;     // centre to each rotor axis, m
  double g = 9.81;      // gravitational acceleration, m / s^2
  double kF = 1.0;      // thrust per unit of input, N (1: the inputs are thrusts in N)
  double kM = 0.0245;   // drag moment about body z per unit of input, N m (m when kF = 1)

  static std::vector<dirtrel::sdk::Parameter<Quadrotor>> ParameterList() {
    using dirtrel::sdk::kNonNegative;
    using dirtrel::sdk::kPositive;
    return {{"m", "kg", "mass", &Quadrotor::m, kPositive},
            {"Ixx", "kg m^2", "moment of inertia about body x", &Quadrotor::Ixx, kPositive},
            {"Iyy", "kg m^2", "moment of inertia about body y", &Quadrotor::Iyy, kPositive},
            {"Izz", "kg m^2", "moment of inertia about body z", &Quadrotor::Izz, kPositive},
            {"L", "m", "centre to rotor axis", &Quadrotor::L, kPositive},
            {"g", "m/s^2", "gravitational acceleration", &Quadrotor::g, kNonNegative},
            {"kF", "N", "thrust per unit of input", &Quadrotor::kF, kPositive},
            {"kM", "N m", "yaw drag moment per unit of input", &Quadrotor::kM, kNonNegative}};
  }

  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    using dirtrel::sdk::Constant;
    const T& roll = x[3];
    const T& pitch = x[4];
    const T& yaw = x[5];
    const T& rolld = x[9];
    const T& pitchd = x[10];
    const T& yawd = x[11];
    const T sr = sin(roll), cr = cos(roll);
    const T sp = sin(pitch), cp = cos(pitch);
    const T sy = sin(yaw), cy = cos(yaw);
    if (!(std::abs(dirtrel::sdk::ValueOf(cp)) > 1e-9)) return false;  // gimbal lock

    // Translation: the thrust acts along the third column of R = Rz Ry Rx.
    const T M = Constant<T>(m);
    const T KF = Constant<T>(kF);
    const T thrust = KF * (u[0] + u[1] + u[2] + u[3]);
    const T r13 = cy * sp * cr + sy * sr;
    const T r23 = sy * sp * cr - cy * sr;
    const T r33 = cp * cr;
    for (int i = 0; i < 6; ++i) xdot[i] = x[6 + i];
    xdot[6] = (thrust * r13 + w[0]) / M;
    xdot[7] = (thrust * r23 + w[1]) / M;
    xdot[8] = (thrust * r33 + w[2]) / M - Constant<T>(g);

    // Body rates omega = T(rpy) rpy_d and Euler's equations.
    const T wx = rolld - sp * yawd;
    const T wy = cr * pitchd + sr * cp * yawd;
    const T wz = -sr * pitchd + cr * cp * yawd;
    const T ixx = Constant<T>(Ixx), iyy = Constant<T>(Iyy), izz = Constant<T>(Izz);
    const T arm = Constant<T>(L) * KF;
    const T tau_x = arm * (u[1] - u[3]);
    const T tau_y = arm * (u[2] - u[0]);
    const T tau_z = Constant<T>(kM) * (u[0] - u[1] + u[2] - u[3]);
    // omega x I omega = [(Izz - Iyy) wy wz, (Ixx - Izz) wz wx, (Iyy - Ixx) wx wy]
    const T wxd = (tau_x - (izz - iyy) * wy * wz) / ixx;
    const T wyd = (tau_y - (ixx - izz) * wz * wx) / iyy;
    const T wzd = (tau_z - (iyy - ixx) * wx * wy) / izz;

    // T_d rpy_d, the part of omega_d that does not involve rpy_dd.
    const T cx = -cp * pitchd * yawd;
    const T cyv = -sr * rolld * pitchd + cr * cp * rolld * yawd - sr * sp * pitchd * yawd;
    const T cz = -cr * rolld * pitchd - sr * cp * rolld * yawd - cr * sp * pitchd * yawd;
    // rpy_dd = T^-1 v with v = omega_d - T_d rpy_d:
    //   T^-1 v = [v1 + tan(p) (s_r v2 + c_r v3), c_r v2 - s_r v3, (s_r v2 + c_r v3) / c_p]
    const T v1 = wxd - cx, v2 = wyd - cyv, v3 = wzd - cz;
    const T yawdd = (sr * v2 + cr * v3) / cp;
    xdot[9] = v1 + sp * yawdd;
    xdot[10] = cr * v2 - sr * v3;
    xdot[11] = yawdd;
    return true;
  }
};

}  // namespace dirtrel_robots

DIRTREL_REGISTER_ROBOT(dirtrel_robots::Quadrotor)
