// Exports a robot plugin's two entry points (see robot_model.h) with Boost.DLL.
//
// Use this macro once, at namespace scope, in one source file of a plugin that implements
// RobotModel by hand. A plugin written with the SDK uses DIRTREL_REGISTER_ROBOT (sdk.h), which
// calls this macro for you.
//
//   std::unique_ptr<dirtrel::RobotModel> MakeMyRobot() { return std::make_unique<MyRobot>(); }
//   DIRTREL_EXPORT_ROBOT(MakeMyRobot)
#ifndef DIRTREL_PLUGIN_EXPORTS_H_
#define DIRTREL_PLUGIN_EXPORTS_H_

#include <boost/dll/alias.hpp>
#include <memory>

#include "dirtrel/robot_configuration.h"
#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"

namespace dirtrel {
namespace plugin_detail {
inline int ExportedAbiVersion() { return kRobotAbiVersion; }
// The outputs of a robot this plugin made: its RobotOutputs side, or nullptr when its class
// does not implement RobotOutputs. The cast runs inside the plugin, where both classes' type
// information is the plugin's own.
inline const RobotOutputs* ExportedOutputs(const RobotModel& robot) {
  return dynamic_cast<const RobotOutputs*>(&robot);
}
}  // namespace plugin_detail
}  // namespace dirtrel

// `factory` names a function `std::unique_ptr<dirtrel::RobotModel>()` with external linkage.
#define DIRTREL_EXPORT_ROBOT(factory)                                                  \
  BOOST_DLL_ALIAS(::dirtrel::plugin_detail::ExportedAbiVersion, dirtrel_robot_abi_version) \
  BOOST_DLL_ALIAS(factory, dirtrel_create_robot)

// Optional, beside DIRTREL_EXPORT_ROBOT: `factory` names a function
// `std::unique_ptr<dirtrel::RobotModel>(const dirtrel::RobotConfiguration&, std::string* error)`
// that builds the robot from a model file and options (dirtrel/robot_configuration.h).
#define DIRTREL_EXPORT_CONFIGURED_ROBOT(factory) \
  BOOST_DLL_ALIAS(factory, dirtrel_create_configured_robot_v1)

// Optional, beside DIRTREL_EXPORT_ROBOT, for a plugin whose robot class also implements
// dirtrel::RobotOutputs (dirtrel/robot_outputs.h): exports dirtrel_robot_outputs_v1.
#define DIRTREL_EXPORT_ROBOT_OUTPUTS() \
  BOOST_DLL_ALIAS(::dirtrel::plugin_detail::ExportedOutputs, dirtrel_robot_outputs_v1)

#endif  // DIRTREL_PLUGIN_EXPORTS_H_
