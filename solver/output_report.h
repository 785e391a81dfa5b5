// What a trajectory does with the problem's task-space output terms (output_terms.h), one line
// each, for dirtrel_solve's summary:
//
//   terminal weight_link.position = [0.4, 3.1e-09, 1.03] (required [0.4, 0, 1.03]; error 2.1e-07)
//   terminal cost on weight_link.velocity: y = [...], 1/2 y'Wy = 1.2e-03
//   output obstacle 0 (weight_link.position, box): smallest g 0.0312 at knot 33
//
// g is the obstacle's function (output_obstacle_geometry.h): for a box the distance beyond the
// face furthest out, for a half-space the signed distance, for a sphere |y - c|^2 - r^2 (the
// line then also gives |y - c| - r).
#ifndef DIRTREL_SOLVER_OUTPUT_REPORT_H_
#define DIRTREL_SOLVER_OUTPUT_REPORT_H_

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/robot_outputs.h"
#include "solver/problem.h"

namespace dirtrel {

// `x` holds the knots' states by rows (Solution::x). Terms whose output cannot be evaluated
// say so on their line.
std::vector<std::string> DescribeOutputTerms(const Problem& problem,
                                             const std::shared_ptr<const RobotOutputs>& outputs,
                                             const Eigen::MatrixXd& x);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OUTPUT_REPORT_H_
