// Loads robot plugins (shared libraries) with Boost.DLL.
//
// A robot is found by name on a search path of directories, or loaded from an explicit file.
// The loader checks the ABI version (robot_model.h) and returns the model in a shared_ptr that
// keeps the library loaded for as long as the model lives: destroying a model after its library
// is unloaded would run code that is no longer mapped.
//
// Plugin files are named dirtrel_robot_<name>.so (what dirtrel_add_robot_plugin() builds). A
// robot whose file is named otherwise is still found by name: the loader then opens every .so
// on the path and asks each for its Name().
#ifndef DIRTREL_PLUGINS_LOADER_H_
#define DIRTREL_PLUGINS_LOADER_H_

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dirtrel/robot_configuration.h"
#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"

namespace dirtrel {

// Every loader failure: the message names the file and says what to do.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The environment variable that adds directories (colon-separated) to the search path.
constexpr const char* kRobotPathEnvironmentVariable = "DIRTREL_ROBOT_PATH";

// The search path: the directories in `flag_value` (colon-separated), then those in
// $DIRTREL_ROBOT_PATH, then the default directory next to the running executable
// (<exe>/../lib/dirtrel/robots, where both the build tree and an installation put plugins).
std::vector<std::string> RobotSearchPath(const std::string& flag_value);

// The default plugin directory (see above).
std::string DefaultRobotDirectory();

// Loads the plugin file at `path`. Throws PluginError: missing file, not a shared library, no
// factory symbol, wrong ABI version, or a factory that returned nothing.
std::shared_ptr<RobotModel> LoadRobotFromFile(const std::string& path);

// The same, handing the plugin a model file and options (dirtrel/robot_configuration.h); an
// empty `configuration` is the call above. Also throws PluginError when the plugin does not
// take a configuration, or its configured factory refuses this one (with the plugin's reason).
std::shared_ptr<RobotModel> LoadRobotFromFile(const std::string& path,
                                              const RobotConfiguration& configuration);

// Loads the robot called `name` from the first directory of `search_path` that has it.
// Throws PluginError listing the robots that are available when none matches.
std::shared_ptr<RobotModel> LoadRobot(const std::string& name,
                                      const std::vector<std::string>& search_path);
std::shared_ptr<RobotModel> LoadRobot(const std::string& name,
                                      const std::vector<std::string>& search_path,
                                      const RobotConfiguration& configuration);

// The task-space outputs of `robot` (dirtrel/robot_outputs.h), sharing its ownership, or
// nullptr when it has none: a plugin that does not export dirtrel_robot_outputs_v1 (one built
// before outputs existed, or without any), or whose list is empty. For a robot this loader
// made, the plugin's own symbol says; for one built in this program (tests), its class.
std::shared_ptr<const RobotOutputs> RobotOutputsOf(const std::shared_ptr<const RobotModel>& robot);

struct RobotListing {
  std::string name;
  std::string path;
  int nx = 0, nu = 0, nw = 0;
  std::vector<ParameterInfo> parameters;
};

// Every plugin found on the search path (the first of a name wins). Files that fail to load
// are reported in `problems` (one message each) when it is not null.
std::vector<RobotListing> ListRobots(const std::vector<std::string>& search_path,
                                     std::vector<std::string>* problems = nullptr);

}  // namespace dirtrel

#endif  // DIRTREL_PLUGINS_LOADER_H_
