#include "plugins/loader.h"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>
#include <utility>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>

#include "common/join.h"
#include "plugins/elf_symbol_probe.h"

namespace dirtrel {
namespace {

namespace fs = boost::filesystem;

constexpr const char* kPluginPrefix = "dirtrel_robot_";
constexpr const char* kPluginExtension = ".so";

// The deleter of every robot the loader hands out: it destroys the model, then lets go of the
// library, so the library stays loaded while the model lives. It also carries the robot's
// outputs (dirtrel/robot_outputs.h), which RobotOutputsOf finds with std::get_deleter.
struct PluginRobotDeleter {
  std::shared_ptr<boost::dll::shared_library> library;
  const RobotOutputs* outputs = nullptr;  // owned by the model; nullptr: none
  void operator()(RobotModel* model) {
    delete model;
    outputs = nullptr;
    library.reset();
  }
};

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ':')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::vector<fs::path> PluginFiles(const std::string& dir) {
  std::vector<fs::path> files;
  boost::system::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == kPluginExtension && fs::is_regular_file(it->path(), ec)) {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::string DefaultRobotDirectory() {
  boost::system::error_code ec;
  const fs::path exe = boost::dll::program_location(ec);
  if (ec) return "lib/dirtrel/robots";
  return (exe.parent_path().parent_path() / "lib" / "dirtrel" / "robots").string();
}

std::vector<std::string> RobotSearchPath(const std::string& flag_value) {
  std::vector<std::string> path = Split(flag_value);
  if (const char* env = std::getenv(kRobotPathEnvironmentVariable)) {
    for (auto& d : Split(env)) path.push_back(d);
  }
  path.push_back(DefaultRobotDirectory());
  return path;
}

std::shared_ptr<RobotModel> LoadRobotFromFile(const std::string& path) {
  return LoadRobotFromFile(path, RobotConfiguration());
}

std::shared_ptr<RobotModel> LoadRobotFromFile(const std::string& path,
                                              const RobotConfiguration& configuration) {
  boost::system::error_code ec;
  if (!fs::exists(path, ec)) {
    throw PluginError("robot plugin '" + path +
                      "' does not exist. Check the path, or build the plugin first "
                      "(cmake --build build).");
  }
  if (fs::is_directory(path, ec)) {
    throw PluginError("robot plugin '" + path +
                      "' is a directory; pass the .so file, or the directory as --plugin_dir");
  }
  // Read the file before dlopen runs any of its code (elf_symbol_probe.h).
  std::string why;
  switch (ProbeElfSymbol(path, kCreateRobotSymbol, &why)) {
    case ElfProbe::kNotLibrary:
      throw PluginError("robot plugin '" + path + "' is not a loadable shared library (" + why +
                        "; not loaded). A robot plugin is a .so built with "
                        "dirtrel_add_robot_plugin().");
    case ElfProbe::kUndefined:
      throw PluginError("'" + path + "' does not export '" + kCreateRobotSymbol +
                        "' (its ELF dynamic symbol table, read without loading it), so it is not "
                        "a dirtrel robot plugin and was not loaded. Register the robot with "
                        "DIRTREL_REGISTER_ROBOT(Model) (dirtrel/sdk.h) or "
                        "DIRTREL_EXPORT_ROBOT(factory) (dirtrel/plugin_exports.h).");
    case ElfProbe::kDefined:
      break;
  }
  auto library = std::make_shared<boost::dll::shared_library>();
  library->load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
  if (ec || !library->is_loaded()) {
    throw PluginError("robot plugin '" + path + "' is not a loadable shared library (" +
                      ec.message() +
                      "). A robot plugin is a .so built with dirtrel_add_robot_plugin().");
  }
  if (!library->has(kAbiVersionSymbol) || !library->has(kCreateRobotSymbol)) {
    throw PluginError("'" + path +
                      "' is a shared library but not a dirtrel robot plugin: it does not export '" +
                      (library->has(kAbiVersionSymbol) ? kCreateRobotSymbol : kAbiVersionSymbol) +
                      "'. Register the robot with DIRTREL_REGISTER_ROBOT(Model) (dirtrel/sdk.h) "
                      "or DIRTREL_EXPORT_ROBOT(factory) (dirtrel/plugin_exports.h).");
  }
  const int version = library->get_alias<RobotAbiVersionFunction>(kAbiVersionSymbol)();
  if (version != kRobotAbiVersion) {
    throw PluginError("robot plugin '" + path + "' was built for robot ABI version " +
                      std::to_string(version) + ", but this solver needs version " +
                      std::to_string(kRobotAbiVersion) +
                      ". Rebuild the plugin against this dirtrel's headers.");
  }
  std::unique_ptr<RobotModel> model;
  if (configuration.empty()) {
    model = library->get_alias<CreateRobotFunction>(kCreateRobotSymbol)();
  } else if (!library->has(kCreateConfiguredRobotSymbol)) {
    throw PluginError("robot plugin '" + path + "' takes no model file or options (it does " +
                      "not export '" + kCreateConfiguredRobotSymbol + "'). Write robot: " +
                      "<name> without file: or other keys.");
  } else {
    std::string error;
    model = library->get_alias<CreateConfiguredRobotFunction>(kCreateConfiguredRobotSymbol)(
        configuration, &error);
    if (!model) throw PluginError("robot plugin '" + path + "': " + error);
  }
  if (!model) {
    throw PluginError("robot plugin '" + path + "': its factory returned no robot");
  }
  PluginRobotDeleter deleter{library};
  if (library->has(kRobotOutputsSymbol)) {
    deleter.outputs = library->get_alias<RobotOutputsFunction>(kRobotOutputsSymbol)(*model);
  }
  // The deleter (and with it the library) moves into the control block.
  return std::shared_ptr<RobotModel>(model.release(), std::move(deleter));
}

std::shared_ptr<const RobotOutputs> RobotOutputsOf(const std::shared_ptr<const RobotModel>& robot) {
  if (!robot) return nullptr;
  const RobotOutputs* outputs = nullptr;
  if (const auto* deleter = std::get_deleter<PluginRobotDeleter>(robot)) {
    outputs = deleter->outputs;
  } else {
    outputs = dynamic_cast<const RobotOutputs*>(robot.get());  // a robot built in this program
  }
  if (outputs == nullptr || outputs->Outputs().empty()) return nullptr;
  return std::shared_ptr<const RobotOutputs>(robot, outputs);  // keeps the robot alive
}

std::shared_ptr<RobotModel> LoadRobot(const std::string& name,
                                      const std::vector<std::string>& search_path) {
  return LoadRobot(name, search_path, RobotConfiguration());
}

std::shared_ptr<RobotModel> LoadRobot(const std::string& name,
                                      const std::vector<std::string>& search_path,
                                      const RobotConfiguration& configuration) {
  // First the conventional file name, directory by directory.
  for (const auto& dir : search_path) {
    const fs::path candidate = fs::path(dir) / (kPluginPrefix + name + kPluginExtension);
    boost::system::error_code ec;
    if (fs::exists(candidate, ec)) {
      auto robot = LoadRobotFromFile(candidate.string(), configuration);
      if (robot->Name() != name) {
        throw PluginError("robot plugin '" + candidate.string() + "' calls itself '" +
                          robot->Name() + "', not '" + name + "'. Rename the file or the robot.");
      }
      return robot;
    }
  }
  // Then any plugin that says it is `name`.
  std::vector<std::string> problems;
  const std::vector<RobotListing> all = ListRobots(search_path, &problems);
  for (const auto& listing : all) {
    if (listing.name == name) return LoadRobotFromFile(listing.path, configuration);
  }
  std::vector<std::string> names;
  for (const auto& listing : all) names.push_back(listing.name + " (" + listing.path + ")");
  std::string message = "no robot named '" + name + "' in the plugin search path [" +
                        Join(search_path, "(none)") + "]. Robots available: " +
                        Join(names, "(none)") +
                        ". Check the name in the problem file, or point --plugin_dir (or $" +
                        kRobotPathEnvironmentVariable + ") at the directory of its plugin.";
  if (!problems.empty()) message += " Plugins that failed to load: " + Join(problems);
  throw PluginError(message);
}

std::vector<RobotListing> ListRobots(const std::vector<std::string>& search_path,
                                     std::vector<std::string>* problems) {
  std::vector<RobotListing> out;
  std::set<std::string> seen;
  for (const auto& dir : search_path) {
    for (const auto& file : PluginFiles(dir)) {
      try {
        auto robot = LoadRobotFromFile(file.string());
        if (!seen.insert(robot->Name()).second) continue;
        out.push_back({robot->Name(), file.string(), robot->NumStates(), robot->NumInputs(),
                       robot->NumDisturbances(), robot->Parameters()});
      } catch (const PluginError& e) {
        if (problems) problems->push_back(e.what());
      }
    }
  }
  return out;
}

}  // namespace dirtrel
