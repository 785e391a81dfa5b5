// Task-space outputs: named functions y = h(x) of the state that a robot plugin may export,
// for example a frame's position (3 components) and its linear velocity (3), so that problem
// files can put costs and constraints on the end effector instead of on joint angles.
//
// A plugin that has outputs implements this interface on its robot object (besides
// RobotModel) and exports a third optional symbol through Boost.DLL:
//
//   dirtrel_robot_outputs_v1   const RobotOutputs*(const RobotModel& robot)
//
// which returns the outputs of a robot that this plugin created (nullptr: none). The SDK's
// DIRTREL_REGISTER_ROBOT exports it; a hand-written plugin uses
// DIRTREL_EXPORT_ROBOT_OUTPUTS() (plugin_exports.h) next to DIRTREL_EXPORT_ROBOT. The
// returned object lives as long as the robot.
//
// Layout of output k with m = Outputs()[k].size components (x in R^nx, row-major):
//   y         m                y[i]                         = h_i(x)
//   jacobian  m * nx           jacobian[i * nx + j]         = d h_i / d x_j
//   hessian   m * nx * nx      hessian[(i * nx + j) * nx + l] = d^2 h_i / d x_j d x_l
//
// THREAD SAFETY and finiteness as for RobotModel::Dynamics: const, no shared scratch; return
// false where h cannot be evaluated.
//
// VERSIONING: the symbol is optional, so a plugin built without it (for robot ABI version 1,
// before outputs existed) still loads and simply has no outputs; the solver then refuses a
// problem file that names an output. The _v1 suffix versions this class, OutputInfo and the
// symbol's signature together: a change to any of them gets a new symbol name (_v2) rather
// than a new kRobotAbiVersion, so RobotModel plugins are not invalidated by it.
#ifndef DIRTREL_ROBOT_OUTPUTS_H_
#define DIRTREL_ROBOT_OUTPUTS_H_

#include <boost/config.hpp>
#include <string>
#include <vector>

#include "dirtrel/robot_model.h"

namespace dirtrel {

// One output, e.g. {"tool0.position", 3, "m", "origin of link tool0 in the world frame"}.
struct OutputInfo {
  std::string name;  // unique; problem files refer to the output by it
  int size = 0;      // number of components m > 0
  std::string unit;
  std::string description;
};

class BOOST_SYMBOL_VISIBLE RobotOutputs {
 public:
  virtual ~RobotOutputs() = default;

  // Every output, in a fixed order; `output` below indexes this list.
  virtual std::vector<OutputInfo> Outputs() const = 0;

  // y = h(x) for output `output`. Returns false if it cannot be evaluated there.
  virtual bool Output(int output, const double* x, double* y) const = 0;
  // y and the first derivatives (layout above).
  virtual bool OutputJacobian(int output, const double* x, double* y, double* jacobian) const = 0;
  // y, the first and the second derivatives (layout above).
  virtual bool OutputHessian(int output, const double* x, double* y, double* jacobian,
                             double* hessian) const = 0;
};

using RobotOutputsFunction = const RobotOutputs*(const RobotModel& robot);

constexpr const char* kRobotOutputsSymbol = "dirtrel_robot_outputs_v1";

}  // namespace dirtrel

#endif  // DIRTREL_ROBOT_OUTPUTS_H_
