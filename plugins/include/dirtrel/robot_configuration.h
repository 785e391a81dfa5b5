// Configured robots: a plugin that is told a model file and named options when it is loaded.
//
// A plugin may export a third symbol besides the two of robot_model.h:
//
//   dirtrel_create_configured_robot_v1
//       std::unique_ptr<RobotModel>(const RobotConfiguration&, std::string* error)
//
// The loader calls it instead of dirtrel_create_robot when the problem file gives the robot a
// model file or options:
//
//   robot: {plugin: urdf, file: ../robots/two_link.urdf, disturbance_frame: tip}
//
// `plugin` names the plugin as `robot: <name>` does; `file` becomes model_file (a relative path
// is resolved against the problem file's directory before the plugin sees it); every other key
// becomes an option, its value as written. The factory returns nullptr and sets *error (what
// is wrong and what to write instead) when it cannot build a robot from them; it must not throw.
//
// VERSIONING: the symbol is optional, so a plugin built for robot ABI version 1 without it
// still loads, and `robot: <name>` keeps calling dirtrel_create_robot. The _v1 suffix versions
// this signature and RobotConfiguration together: a change to either gets a new symbol (_v2),
// which a loader can look for beside the old one. A plugin that exports it must still export
// dirtrel_create_robot (for `robot: <name>`, listings and dirtrel_check_plugin without options).
#ifndef DIRTREL_ROBOT_CONFIGURATION_H_
#define DIRTREL_ROBOT_CONFIGURATION_H_

#include <map>
#include <memory>
#include <string>

#include "dirtrel/robot_model.h"

namespace dirtrel {

struct RobotConfiguration {
  std::string model_file;                      // empty: none given
  std::map<std::string, std::string> options;  // key -> value, as written in the problem file

  bool empty() const { return model_file.empty() && options.empty(); }
};

using CreateConfiguredRobotFunction = std::unique_ptr<RobotModel>(const RobotConfiguration&,
                                                                  std::string* error);

constexpr const char* kCreateConfiguredRobotSymbol = "dirtrel_create_configured_robot_v1";

}  // namespace dirtrel

#endif  // DIRTREL_ROBOT_CONFIGURATION_H_
