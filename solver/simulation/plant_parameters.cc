#include "solver/simulation/plant_parameters.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/join.h"
#include "solver/error.h"
#include "solver/io/parse_number.h"

namespace dirtrel {
namespace {

std::string Trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const size_t last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::string ParameterNames(const RobotModel& robot) {
  std::vector<std::string> names;
  for (const ParameterInfo& p : robot.Parameters()) {
    if (p.name.find('[') != std::string::npos) continue;  // matrix entries: too many to list
    names.push_back(p.name);
  }
  return Join(names);
}

}  // namespace

ParameterAssignments ParseParameterAssignments(const std::string& text, const std::string& what) {
  ParameterAssignments out;
  if (Trim(text).empty()) return out;
  size_t start = 0;
  while (start <= text.size()) {
    // Split on commas that are not inside brackets (a matrix entry is named "A[0,1]").
    size_t end = start;
    int depth = 0;
    while (end < text.size() && !(text[end] == ',' && depth == 0)) {
      if (text[end] == '[') ++depth;
      if (text[end] == ']') --depth;
      ++end;
    }
    const std::string item = Trim(text.substr(start, end - start));
    const size_t eq = item.find('=');
    if (eq == std::string::npos || Trim(item.substr(0, eq)).empty()) {
      throw InputError(what + ": '" + item + "' is not name=value (e.g. " + what + "=m=1.2,b=0.2)");
    }
    const std::string name = Trim(item.substr(0, eq));
    const std::string value_text = Trim(item.substr(eq + 1));
    double value = 0.0;
    if (!ParseNumber(value_text, &value) || !std::isfinite(value)) {
      throw InputError(what + ": the value of '" + name + "' is '" + value_text +
                       "', not a finite number");
    }
    out.emplace_back(name, value);
    start = end + 1;
  }
  return out;
}

void ApplyParameters(RobotModel* robot, const ParameterAssignments& parameters,
                     const std::string& what) {
  for (const auto& [name, value] : parameters) {
    std::string error;
    if (!robot->SetParameter(name, value, &error)) {
      char text[32];
      std::snprintf(text, sizeof(text), "%g", value);
      throw InputError(what + ": robot '" + robot->Name() + "' refused " + name + " = " + text +
                       ": " +
                       (error.empty() ? "(no reason given); its parameters: " +
                                            ParameterNames(*robot)
                                      : error));
    }
  }
}

bool HasParameter(const RobotModel& robot, const std::string& name) {
  for (const ParameterInfo& p : robot.Parameters()) {
    if (p.name == name) return true;
  }
  return false;
}

}  // namespace dirtrel
