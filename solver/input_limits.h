// The limits that every input is checked against before anything is built from it. Each one
// keeps a value that the solver cannot use from reaching Ceres or the allocator, where it would
// show up as a Ceres dump, a silently wrong answer or unbounded memory instead of a message
// that names the field (docs/problem_files.md, "Input limits").
//
//   knots              2 <= N <= kMaxKnots
//   dimensions         a robot's nx, nu, nw each at most kMaxDimension (robot_model.h's
//                      kMaxRobotDimension); every list of a problem file that stands for a
//                      vector or a matrix over them (x0, goal, bounds, a matrix's rows, a row,
//                      a {diag: [...]}) has at most kMaxDimension entries, checked before it is
//                      built, and ValidateProblem then checks each against the robot's own
//                      dimension before anything else is built from it
//   obstacles          at most kMaxObstacles circles (each adds a constraint block per knot)
//   parameters         at most kMaxParameterValues values in a problem file's `parameters`,
//                      a matrix counting its entries ({diag: [...]} of n entries: n^2)
//   problem file       a regular file of at most kMaxProblemFileBytes (no FIFO, device, dir)
//   solution.json      a regular file of at most kMaxSolutionFileBytes
//   magnitudes         every finite number in state, input or time units (x0, goal, time
//                      bounds, bounds, obstacles, a guess's x, u, h, K) and every weight-matrix
//                      entry has |v| <= kMaxMagnitude. Squared and multiplied by a penalty of
//                      up to 1e9 this stays far below the double range (1e9^2 1e9 = 1e27).
//                      Where a bound is meant to be absent, write .inf, not 1e308.
//   dirtrel_simulate   1 <= --substeps <= kMaxSubsteps, 0 <= --samples <= kMaxSamples, and a
//                      simulated path of at most kMaxSimulationValues state entries
//                      (((N - 1) substeps + 1) nx, checked when the plan is read);
//                      --gusts: at most kMaxGustAmplitudes amplitudes, 1 <= --trials <=
//                      kMaxSamples, 1 <= --threads <= kMaxThreads
//   robust.D           eigenvalues in [kMinDisturbanceEigenvalue, kMaxMagnitude] and
//                      lambda_max / lambda_min <= kMaxDisturbanceConditioning. Below the floor
//                      the funnel is numerically a point (DIRTREL is DIRTRAN at many times
//                      the cost); beyond the ratio the funnel's square roots lose every digit.
#ifndef DIRTREL_SOLVER_INPUT_LIMITS_H_
#define DIRTREL_SOLVER_INPUT_LIMITS_H_

#include <cstdint>

#include "dirtrel/robot_model.h"

namespace dirtrel {

constexpr int kMaxKnots = 10000;
constexpr int kMaxDimension = kMaxRobotDimension;
constexpr int kMaxObstacles = 100;
// The linear robot's A, B and G at nx = nu = nw = kMaxDimension are 3 x 200^2 = 120000 values.
constexpr int kMaxParameterValues = 200000;
constexpr std::uintmax_t kMaxProblemFileBytes = std::uintmax_t{1} << 20;    // 1 MiB
constexpr std::uintmax_t kMaxSolutionFileBytes = std::uintmax_t{64} << 20;  // 64 MiB
constexpr int kMaxSubsteps = 10000;
constexpr int kMaxSamples = 10000;
constexpr int kMaxGustAmplitudes = 100;
constexpr int kMaxThreads = 256;
constexpr long long kMaxSimulationValues = 10000000;  // 80 MB of doubles
constexpr double kMaxMagnitude = 1e9;
constexpr const char* kMaxMagnitudeText = "1e9";  // kMaxMagnitude as the messages write it
constexpr double kMinDisturbanceEigenvalue = 1e-12;
constexpr double kMaxDisturbanceConditioning = 1e12;

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_INPUT_LIMITS_H_
