#include "robots/urdf/urdf_robot.h"

#include <cmath>
#include <type_traits>
#include <utility>

#include "robots/urdf/chunked_derivatives.h"
#include "robots/urdf/jacobian_memo.h"
#include "robots/urdf/rigid_body_dynamics.h"
#include "robots/urdf/urdf_chain_parser.h"

namespace dirtrel {
namespace urdf {
namespace {

// Jet lanes per chunk: 8 covers a 2-link arm (nz = 9) in 2 chunks and a 7-joint arm (nz = 24)
// in 3, so the Hessian takes 3 and 6 nested evaluations of 81 coefficients each.
constexpr int kLanes = 8;

// Dynamics() and Jacobian() compute in long double. In double, rounding of the large torques
// near the base (77 N m of gravity at the iiwa's shoulder) reaches the light wrist through
// M^{-1} (entries up to ~200 / (kg m^2)) as ~1e-12 rad/s^2 of noise in qdd: harmless to the
// solver, but central differences with step 1e-6 (dirtrel_check_plugin, the plugin test) turn
// it into derivative errors of ~1e-6, the check's tolerance. Long double (64-bit mantissa)
// makes that noise 2000 times smaller; the results are rounded to double once. The Hessian's
// nested Jets stay double: it is checked against differences of Jacobian(), not of itself.
using Precise = long double;

constexpr const char* kDisturbanceFrameOption = "disturbance_frame";
constexpr const char* kPayloadLinkOption = "payload_link";

int FrameIndex(const ChainModel& chain, const std::string& name, const std::string& source,
               const char* option) {
  for (size_t i = 0; i < chain.frames.size(); ++i) {
    if (chain.frames[i].name == name) return static_cast<int>(i);
  }
  throw UrdfError(source + ": robot option " + option + ": no link named '" + name +
                  "'. The links of this URDF are: " + chain.FrameNames());
}

bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<UrdfRobot> UrdfRobot::Create(const RobotConfiguration& configuration) {
  if (configuration.model_file.empty()) {
    throw UrdfError(
        "the urdf robot needs a model file: robot: {plugin: urdf, file: arm.urdf, "
        "disturbance_frame: <link>}");
  }
  return FromChain(ParseUrdfFile(configuration.model_file), configuration.model_file,
                   configuration.options);
}

std::unique_ptr<UrdfRobot> UrdfRobot::FromChain(ChainModel chain, const std::string& source,
                                                const std::map<std::string, std::string>& options) {
  for (const auto& option : options) {
    if (option.first != kDisturbanceFrameOption && option.first != kPayloadLinkOption) {
      throw UrdfError(source + ": the urdf robot has no option '" + option.first +
                      "'; its options are " + kDisturbanceFrameOption + " and " +
                      kPayloadLinkOption);
    }
  }
  const auto frame = options.find(kDisturbanceFrameOption);
  if (frame == options.end()) {
    throw UrdfError(source + ": the urdf robot needs the option " + kDisturbanceFrameOption +
                    ", the link where the disturbance force acts (robot: {plugin: urdf, file: "
                    "..., disturbance_frame: <link>}); the links are: " +
                    chain.FrameNames());
  }
  const int disturbance = FrameIndex(chain, frame->second, source, kDisturbanceFrameOption);
  const auto payload = options.find(kPayloadLinkOption);
  const int payload_frame = payload == options.end()
                                ? disturbance
                                : FrameIndex(chain, payload->second, source, kPayloadLinkOption);
  return std::unique_ptr<UrdfRobot>(new UrdfRobot(std::move(chain), disturbance, payload_frame));
}

UrdfRobot::UrdfRobot(ChainModel chain, int disturbance_frame, int payload_frame)
    : chain_(std::move(chain)),
      disturbance_frame_(disturbance_frame),
      payload_frame_(payload_frame),
      payload_mass_(chain_.frames[payload_frame].inertia.mass),
      version_(NewModelVersion()) {}

void UrdfRobot::UpdateBodies() {
  for (BodyInertia& b : chain_.bodies) b = BodyInertia();
  for (size_t i = 0; i < chain_.frames.size(); ++i) {
    const Frame& f = chain_.frames[i];
    BodyInertia inertia = f.inertia;
    if (static_cast<int>(i) == payload_frame_) {
      if (f.inertia.mass > 0.0) {
        inertia.inertia *= payload_mass_ / f.inertia.mass;
      } else {
        inertia.com = f.position;
        inertia.inertia.setZero();
      }
      inertia.mass = payload_mass_;
    }
    chain_.bodies[f.body] = chain_.bodies[f.body] + inertia;
  }
}

std::vector<double> UrdfRobot::EffortLimits() const {
  std::vector<double> out;
  for (const ChainJoint& j : chain_.joints) out.push_back(j.effort);
  return out;
}

std::vector<std::string> UrdfRobot::StateNames() const {
  std::vector<std::string> names;
  for (const ChainJoint& j : chain_.joints) names.push_back(j.name);
  for (const ChainJoint& j : chain_.joints) names.push_back(j.name + "_dot");
  return names;
}

std::vector<std::string> UrdfRobot::InputNames() const {
  std::vector<std::string> names;
  for (const ChainJoint& j : chain_.joints) {
    names.push_back(j.name + (j.type == JointType::kRevolute ? "_torque" : "_force"));
  }
  return names;
}

std::vector<std::string> UrdfRobot::DisturbanceNames() const {
  const std::string& frame = disturbance_frame().name;
  return {frame + "_force_x", frame + "_force_y", frame + "_force_z"};
}

std::vector<ParameterInfo> UrdfRobot::Parameters() const {
  return {
      {"payload_mass", "kg", "mass of link " + chain_.frames[payload_frame_].name, payload_mass_},
      {"g", "m/s^2", "gravitational acceleration (along -z of the root link)",
       -chain_.gravity.z()}};
}

bool UrdfRobot::SetParameter(const std::string& name, double value, std::string* error) {
  if (name != "payload_mass" && name != "g") {
    if (error) *error = "robot 'urdf' has no parameter '" + name + "'; it has: payload_mass g";
    return false;
  }
  if (!std::isfinite(value) || value < 0.0) {
    if (error) {
      *error = "parameter '" + name + "' of robot 'urdf' must be non-negative, got " +
               std::to_string(value);
    }
    return false;
  }
  if (name == "g") {
    chain_.gravity = Eigen::Vector3d(0.0, 0.0, -value);
  } else {
    payload_mass_ = value;
    UpdateBodies();
  }
  version_ = NewModelVersion();
  return true;
}

template <typename T>
bool UrdfRobot::Evaluate(const T* z, T* xdot) const {
  const int n = chain_.NumJoints();
  const T* q = z;
  const T* qd = z + n;
  const T* u = z + 2 * n;
  const T* w = z + 3 * n;
  const ChainPose<T> pose = ForwardKinematics(chain_, q);
  std::vector<T> tau(n);
  for (int i = 0; i < n; ++i) tau[i] = u[i] - sdk::Constant<T>(chain_.joints[i].damping) * qd[i];
  AddFrameForceTorques(chain_, pose, disturbance_frame(), w, tau.data());
  for (int i = 0; i < n; ++i) xdot[i] = qd[i];
  return ForwardDynamics(chain_, pose, qd, tau.data(), xdot + n);
}

std::vector<double> UrdfRobot::Stack(const double* x, const double* u, const double* w) const {
  const int nx = NumStates(), nu = NumInputs();
  std::vector<double> z(nx + nu + 3);
  std::copy(x, x + nx, z.begin());
  std::copy(u, u + nu, z.begin() + nx);
  std::copy(w, w + 3, z.begin() + nx + nu);
  return z;
}

bool UrdfRobot::Dynamics(const double* x, const double* u, const double* w, double* xdot) const {
  const std::vector<double> z = Stack(x, u, w);
  const std::vector<Precise> zp(z.begin(), z.end());
  std::vector<Precise> out(NumStates());
  if (!Evaluate(zp.data(), out.data())) return false;
  std::copy(out.begin(), out.end(), xdot);
  return AllFinite(xdot, NumStates());
}

// The Jacobian by differentiating inverse dynamics instead of forward dynamics. With
// a = qdd(z) the forward dynamics' result, the residual
//
//   r(q, qd, u, w; a) = ID(q, qd, a) + b qd - J(q)^T w - u        (ID = M a + C qd + g)
//
// vanishes at a = a(z) for every z, and dr/da = M(q), so
//
//   da/dz = -M^{-1} dr/dz |_{a fixed}:   da/du = M^{-1},   da/dw = M^{-1} J^T,
//   da/d(q, qd) = -M^{-1} dr/d(q, qd),
//
// the last by Jets over the 2n entries of (q, qd) through recursive Newton-Euler only (no mass
// matrix or Cholesky factorisation in Jets). Everything in long double (see Precise).
bool UrdfRobot::ImplicitJacobian(const std::vector<double>& z, double* xdot,
                                 double* jacobian) const {
  const int n = chain_.NumJoints(), nx = 2 * n, nz = static_cast<int>(z.size());
  const std::vector<Precise> zp(z.begin(), z.end());
  std::vector<Precise> f(nx);
  if (!Evaluate(zp.data(), f.data())) return false;
  const std::vector<Precise> a(f.begin() + n, f.end());
  const Precise* w = zp.data() + 3 * n;
  // dr/d(q, qd) at fixed a: n x 2n.
  const auto residual = [this, n, &a, w](const auto* y, auto* r) {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(y)>>;
    const ChainPose<T> pose = ForwardKinematics(chain_, y);
    std::vector<T> acceleration(n), wt(3);
    for (int i = 0; i < n; ++i) acceleration[i] = T(a[i]);
    for (int k = 0; k < 3; ++k) wt[k] = T(w[k]);
    InverseDynamics(chain_, pose, y + n, acceleration.data(), chain_.gravity, r);
    std::vector<T> force_torque(n, sdk::Constant<T>(0.0));
    AddFrameForceTorques(chain_, pose, disturbance_frame(), wt.data(), force_torque.data());
    for (int i = 0; i < n; ++i) {
      r[i] = r[i] + sdk::Constant<T>(chain_.joints[i].damping) * y[n + i] - force_torque[i];
    }
    return true;
  };
  std::vector<double> r_value(n), dr(static_cast<size_t>(n) * nx);
  if (!ChunkedJacobian<kLanes, Precise>(residual, nx, n, z.data(), r_value.data(), dr.data())) {
    return false;
  }
  // J^T (n x 3) at q, in long double.
  const ChainPose<Precise> pose = ForwardKinematics(chain_, zp.data());
  const Vec3<Precise> p = pose.Point(disturbance_frame().body, disturbance_frame().position);
  std::vector<Precise> jt(static_cast<size_t>(n) * 3, 0.0L);
  for (int j = 1; j <= disturbance_frame().body; ++j) {
    const Vec3<Precise> column = PointJacobianColumn(chain_, pose, j, p);
    for (int k = 0; k < 3; ++k) jt[(j - 1) * 3 + k] = column[k];
  }
  // The columns of -dr/dz, each solved with M: column c of da/dz.
  const std::vector<Precise> M = MassMatrix(chain_, pose);
  std::vector<Precise> column(n);
  for (int c = 0; c < nz; ++c) {
    for (int i = 0; i < n; ++i) {
      if (c < nx) {
        column[i] = -static_cast<Precise>(dr[static_cast<size_t>(i) * nx + c]);
      } else if (c < nx + n) {
        column[i] = c - nx == i ? 1.0L : 0.0L;
      } else {
        column[i] = jt[static_cast<size_t>(i) * 3 + (c - nx - n)];
      }
    }
    if (!CholeskySolve(n, M, column.data(), column.data())) return false;
    for (int i = 0; i < n; ++i) {
      jacobian[static_cast<size_t>(i) * nz + c] = c == n + i ? 1.0 : 0.0;  // d qd_i / dz_c
      jacobian[static_cast<size_t>(n + i) * nz + c] = static_cast<double>(column[i]);
    }
  }
  for (int i = 0; i < nx; ++i) xdot[i] = static_cast<double>(f[i]);
  return true;
}

bool UrdfRobot::Jacobian(const double* x, const double* u, const double* w, double* xdot,
                         double* jacobian) const {
  const std::vector<double> z = Stack(x, u, w);
  const int nz = static_cast<int>(z.size()), nx = NumStates();
  JacobianMemo& memo = JacobianMemo::ForThisThread();
  if (memo.Find(version_, z, xdot, jacobian)) return true;  // stored only when it succeeded
  if (!ImplicitJacobian(z, xdot, jacobian) || !AllFinite(xdot, nx) ||
      !AllFinite(jacobian, nx * nz)) {
    return false;
  }
  memo.Store(version_, z, xdot, nx, jacobian);
  return true;
}

bool UrdfRobot::Hessian(const double* x, const double* u, const double* w, double* xdot,
                        double* jacobian, double* hessian) const {
  const std::vector<double> z = Stack(x, u, w);
  const int nz = static_cast<int>(z.size()), nx = NumStates();
  const auto f = [this](const auto* zz, auto* out) { return Evaluate(zz, out); };
  return ChunkedHessian<kLanes>(f, nz, nx, z.data(), xdot, jacobian, hessian) &&
         AllFinite(xdot, nx) && AllFinite(jacobian, nx * nz) && AllFinite(hessian, nx * nz * nz);
}

std::vector<OutputInfo> UrdfRobot::Outputs() const {
  std::vector<OutputInfo> out;
  for (const Frame& f : chain_.frames) {
    out.push_back({f.name + ".position", 3, "m", "origin of link " + f.name + ", world frame"});
    out.push_back({f.name + ".velocity", 3, "m/s",
                   "linear velocity of the origin of link " + f.name + ", world frame"});
  }
  return out;
}

template <typename T>
bool UrdfRobot::EvaluateOutput(int output, const T* x, T* y) const {
  const Frame& frame = chain_.frames[output / 2];
  const ChainPose<T> pose = ForwardKinematics(chain_, x);
  const Vec3<T> v = output % 2 == 0 ? pose.Point(frame.body, frame.position)
                                    : FrameVelocity(chain_, pose, frame, x + chain_.NumJoints());
  for (int i = 0; i < 3; ++i) y[i] = v[i];
  return true;
}

bool UrdfRobot::Output(int output, const double* x, double* y) const {
  if (!IsOutput(output)) return false;
  const std::vector<Precise> xp(x, x + NumStates());
  Precise out[3];
  if (!EvaluateOutput(output, xp.data(), out)) return false;
  for (int i = 0; i < 3; ++i) y[i] = static_cast<double>(out[i]);
  return AllFinite(y, 3);
}

bool UrdfRobot::OutputJacobian(int output, const double* x, double* y, double* jacobian) const {
  if (!IsOutput(output)) return false;
  const int nx = NumStates();
  const auto h = [this, output](const auto* xx, auto* out) {
    return EvaluateOutput(output, xx, out);
  };
  return ChunkedJacobian<kLanes, Precise>(h, nx, 3, x, y, jacobian) && AllFinite(y, 3) &&
         AllFinite(jacobian, 3 * nx);
}

bool UrdfRobot::OutputHessian(int output, const double* x, double* y, double* jacobian,
                              double* hessian) const {
  if (!IsOutput(output)) return false;
  const int nx = NumStates();
  const auto h = [this, output](const auto* xx, auto* out) {
    return EvaluateOutput(output, xx, out);
  };
  return ChunkedHessian<kLanes>(h, nx, 3, x, y, jacobian, hessian) && AllFinite(y, 3) &&
         AllFinite(jacobian, 3 * nx) && AllFinite(hessian, 3 * nx * nx);
}

}  // namespace urdf
}  // namespace dirtrel
