#include "solver/prepare_problem.h"

#include <utility>

#include "plugins/loader.h"
#include "solver/problem_defaults.h"
#include "solver/problem_validation.h"

namespace dirtrel {

PreparedProblem PrepareProblem(ProblemFile file, const std::vector<std::string>& search_path,
                               const std::string& robot_path) {
  PreparedProblem out;
  out.problem = std::move(file.problem);
  out.lines = std::move(file.lines);
  const RobotConfiguration& configuration = out.problem.robot_configuration;
  out.robot = robot_path.empty() ? LoadRobot(out.problem.robot, search_path, configuration)
                                 : LoadRobotFromFile(robot_path, configuration);
  ApplyRobotParameters(out.problem, out.robot.get(), &out.lines);
  FillDefaults(*out.robot, &out.problem);
  ValidateProblem(out.problem, *out.robot, RobotOutputsOf(out.robot).get(), &out.lines);
  return out;
}

PreparedProblem PrepareProblemFile(const std::string& path) {
  return PrepareProblem(LoadProblemFile(path), RobotSearchPath(""));
}

}  // namespace dirtrel
