// The urdf robot plugin: exports UrdfRobot (urdf_robot.h) through both factories of the plugin
// ABI. With a configuration (robot: {plugin: urdf, file: ..., disturbance_frame: ...}) it reads
// that URDF; without one it builds the two-link arm compiled into it (default_model.h), so that
// listings and dirtrel_check_plugin work on the bare plugin. Its robots have task-space outputs
// (every frame's position and velocity, urdf_robot.h), exported too. Neither factory throws
// across the plugin boundary: errors come back as nullptr and a message.
#include <exception>
#include <map>
#include <memory>
#include <string>

#include "dirtrel/plugin_exports.h"
#include "dirtrel/robot_configuration.h"
#include "robots/urdf/default_model.h"
#include "robots/urdf/urdf_chain_parser.h"
#include "robots/urdf/urdf_robot.h"

namespace dirtrel_urdf_plugin {

std::unique_ptr<dirtrel::RobotModel> CreateDefault() {
  using namespace dirtrel::urdf;
  try {
    return UrdfRobot::FromChain(ParseUrdfString(kDefaultModelUrdf, kDefaultModelSource),
                                kDefaultModelSource,
                                {{"disturbance_frame", kDefaultModelDisturbanceFrame}});
  } catch (const std::exception&) {
    return nullptr;  // the loader reports "its factory returned no robot"
  }
}

std::unique_ptr<dirtrel::RobotModel> CreateConfigured(
    const dirtrel::RobotConfiguration& configuration, std::string* error) {
  try {
    return dirtrel::urdf::UrdfRobot::Create(configuration);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return nullptr;
  }
}

}  // namespace dirtrel_urdf_plugin

DIRTREL_EXPORT_ROBOT(dirtrel_urdf_plugin::CreateDefault)
DIRTREL_EXPORT_CONFIGURED_ROBOT(dirtrel_urdf_plugin::CreateConfigured)
DIRTREL_EXPORT_ROBOT_OUTPUTS()
