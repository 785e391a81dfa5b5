// Every parameter value of a ceres::Problem, in its block order: to keep an iterate and put it
// back (the outer loop's best point, the projected LM's last accepted one).
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_SNAPSHOT_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_SNAPSHOT_H_

#include <vector>

#include <ceres/problem.h>

namespace dirtrel {

std::vector<double> Snapshot(const ceres::Problem& problem);
// Writes `values` (from Snapshot of the same problem) back into the parameter blocks.
void Restore(const ceres::Problem& problem, const std::vector<double>& values);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_SNAPSHOT_H_
