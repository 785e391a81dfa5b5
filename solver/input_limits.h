// The limits that every input is checked against before anything is built from it. Each one
// keeps a value that the solver cannot use from reaching Ceres or the allocator, where it would
// show up as a Ceres dump, a silently wrong answer or unbounded memory instead of a message
// that names the field (README, "Input limits").
//
//   knots              2 <= N <= kMaxKnots
//   problem file       a regular file of at most kMaxProblemFileBytes (no FIFO, device, dir)
//   solution.json      a regular file of at most kMaxSolutionFileBytes
//   magnitudes         every finite number in state, input or time units (x0, goal, time
//                      bounds, bounds, obstacles, a guess's x, u, h, K) and every weight-matrix
//                      entry has |v| <= kMaxMagnitude. Squared and multiplied by a penalty of
//                      up to 1e9 this stays far below the double range (1e9^2 1e9 = 1e27).
//                      Where a bound is meant to be absent, write .inf, not 1e308.
//   robust.D           eigenvalues in [kMinDisturbanceEigenvalue, kMaxMagnitude] and
//                      lambda_max / lambda_min <= kMaxDisturbanceConditioning. Below the floor
//                      the funnel is numerically a point (DIRTREL is DIRTRAN at many times
//                      the cost); beyond the ratio the funnel's square roots lose every digit.
#ifndef DIRTREL_SOLVER_INPUT_LIMITS_H_
#define DIRTREL_SOLVER_INPUT_LIMITS_H_

#include <cstdint>

namespace dirtrel {

constexpr int kMaxKnots = 10000;
constexpr std::uintmax_t kMaxProblemFileBytes = std::uintmax_t{1} << 20;    // 1 MiB
constexpr std::uintmax_t kMaxSolutionFileBytes = std::uintmax_t{64} << 20;  // 64 MiB
constexpr double kMaxMagnitude = 1e9;
constexpr const char* kMaxMagnitudeText = "1e9";  // kMaxMagnitude as the messages write it
constexpr double kMinDisturbanceEigenvalue = 1e-12;
constexpr double kMaxDisturbanceConditioning = 1e12;

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_INPUT_LIMITS_H_
