// Costs and constraints on a robot's task-space outputs y = h(x) (dirtrel/robot_outputs.h),
// named in a problem file by the output's name (docs/problem_files.md, "Task-space outputs"):
//
//   terminal cost      1/2 (h(x_{N-1}) - ref)' W (h(x_{N-1}) - ref)
//   running cost       sum_{i=0}^{N-2} c_i 1/2 (h(x_i) - ref)' W (h(x_i) - ref),
//                      c_i = h (the time step) when time_weighted, else 1
//   terminal equality  h(x_{N-1}) = value
//   obstacle           g(h(x_i)) >= 0 at knots first_knot..last_knot, for a sphere, an
//                      axis-aligned box or a half-space (output_obstacle_geometry.h)
//
// Part of Problem (problem.h); sizes are checked against the robot's outputs by
// ValidateOutputTerms (output_terms_validation.h) once the robot is loaded.
#ifndef DIRTREL_SOLVER_OUTPUT_TERMS_H_
#define DIRTREL_SOLVER_OUTPUT_TERMS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dirtrel {

struct OutputCost {
  std::string output;
  Eigen::MatrixXd W;          // m x m, symmetric positive semi-definite
  Eigen::VectorXd ref;        // m; empty: zeros (FillDefaults)
  bool time_weighted = true;  // running costs only
};

struct OutputEquality {
  std::string output;
  Eigen::VectorXd value;  // m
};

enum class ObstacleShape { kSphere, kBox, kHalfSpace };

// The region the output must stay out of:
//   sphere      |y - center| < radius
//   box         lower < y < upper (componentwise)
//   half-space  normal' y < offset (normal points out of the obstacle, into free space)
struct OutputObstacle {
  std::string output;
  ObstacleShape shape = ObstacleShape::kSphere;
  Eigen::VectorXd center;  // sphere
  double radius = 0.0;
  Eigen::VectorXd lower, upper;  // box
  Eigen::VectorXd normal;        // half-space
  double offset = 0.0;
  // As written (0..N-1, or -N..-1 from the end) until FillDefaults resolves them (problem.h).
  int first_knot = 0, last_knot = -1;
};

struct OutputTerms {
  std::vector<OutputCost> terminal_costs, running_costs;
  std::vector<OutputEquality> terminal_equalities;
  std::vector<OutputObstacle> obstacles;

  bool empty() const {
    return terminal_costs.empty() && running_costs.empty() && terminal_equalities.empty() &&
           obstacles.empty();
  }
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OUTPUT_TERMS_H_
