// The robot plugin ABI: what the solver sees of a robot.
//
// A robot plugin is a shared library that exports two symbols through Boost.DLL
// (see plugin_exports.h; the SDK's DIRTREL_REGISTER_ROBOT macro writes both):
//
//   dirtrel_robot_abi_version   int()                              -> kRobotAbiVersion
//   dirtrel_create_robot        std::unique_ptr<RobotModel>()      -> a new model
//
// Templates do not cross a dlopen boundary, so this interface speaks plain doubles. The
// continuous dynamics are
//
//   xdot = f(x, u, w),   x in R^nx, u in R^nu, w in R^nw,
//
// where w is the disturbance that DIRTREL designs against (an added mass, a force, ...). The
// solver wraps these calls in its own Jet bridge (solver/dynamics/), so a robot never sees a Jet
// from the solver.
//
// Layout of the derivative arrays (all row-major, z = [x; u; w], nz = nx + nu + nw):
//   jacobian  nx * nz        jacobian[i * nz + j]            = d f_i / d z_j
//   hessian   nx * nz * nz   hessian[(i * nz + j) * nz + k]  = d^2 f_i / d z_j d z_k
//
// THREAD SAFETY: Ceres evaluates residual blocks from several threads at once, so Dynamics,
// Jacobian and Hessian must be safe to call concurrently on one object: they are const and must
// not touch mutable state (no caches, no static scratch). SetParameter is never called while a
// solve is running.
//
// ABI VERSIONING: kRobotAbiVersion changes whenever this class changes in any way that breaks
// binary compatibility (a virtual added, removed or reordered, a signature changed). The loader
// refuses a plugin whose dirtrel_robot_abi_version() differs, and says to rebuild it against the
// installed headers. Plugins must be built with the same compiler and standard library as the
// solver (std::string and std::vector cross this boundary).
#ifndef DIRTREL_ROBOT_MODEL_H_
#define DIRTREL_ROBOT_MODEL_H_

#include <memory>
#include <string>
#include <vector>

#include <boost/config.hpp>

namespace dirtrel {

// Bump on every binary-incompatible change to RobotModel or ParameterInfo.
constexpr int kRobotAbiVersion = 1;

// The most states, inputs or disturbances a robot may have (each of nx, nu, nw). The solver
// refuses a robot with more, and bounds every list of a problem file by it before the robot is
// known, so that a list of a million entries is an error and not a dense million-squared
// matrix. A robot whose dimensions are parameters refuses larger values itself.
constexpr int kMaxRobotDimension = 200;

// A named physical parameter of a robot, e.g. {"m", "kg", "pendulum mass", 1.0}.
struct ParameterInfo {
  std::string name;
  std::string unit;
  std::string description;
  double value = 0.0;
};

class BOOST_SYMBOL_VISIBLE RobotModel {
 public:
  virtual ~RobotModel() = default;

  // Short lowercase identifier, e.g. "pendulum". Problem files refer to robots by this name.
  virtual std::string Name() const = 0;

  virtual int NumStates() const = 0;        // nx
  virtual int NumInputs() const = 0;        // nu
  virtual int NumDisturbances() const = 0;  // nw
  // Number of configuration variables nq when the state is x = [q; qdot] (so nx = 2 nq), or 0
  // when the state has no such structure. The default initial guess uses it to make rates
  // consistent with interpolated configurations.
  virtual int NumConfigurations() const = 0;

  virtual std::vector<std::string> StateNames() const = 0;        // nx entries
  virtual std::vector<std::string> InputNames() const = 0;        // nu entries
  virtual std::vector<std::string> DisturbanceNames() const = 0;  // nw entries

  // Physical parameters with their current values.
  virtual std::vector<ParameterInfo> Parameters() const = 0;
  // Sets a parameter. Returns false (and changes nothing) if `name` is unknown or the value is
  // not admissible (e.g. a negative mass); `error` then says why.
  virtual bool SetParameter(const std::string& name, double value, std::string* error) = 0;

  // xdot = f(x, u, w). Returns false if the dynamics cannot be evaluated at this point.
  virtual bool Dynamics(const double* x, const double* u, const double* w,
                        double* xdot) const = 0;
  // xdot and the first derivatives (layout above).
  virtual bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                        double* jacobian) const = 0;
  // xdot, the first and the second derivatives (layout above).
  virtual bool Hessian(const double* x, const double* u, const double* w, double* xdot,
                       double* jacobian, double* hessian) const = 0;
};

// Signatures of the two exported symbols.
using RobotAbiVersionFunction = int();
using CreateRobotFunction = std::unique_ptr<RobotModel>();

constexpr const char* kAbiVersionSymbol = "dirtrel_robot_abi_version";
constexpr const char* kCreateRobotSymbol = "dirtrel_create_robot";

}  // namespace dirtrel

#endif  // DIRTREL_ROBOT_MODEL_H_
