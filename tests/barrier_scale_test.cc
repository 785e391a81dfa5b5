// solver.barrier_delta: every inequality's activation distance delta (where the log barrier
// starts, and the penalty mode's interior shift) is barrier_delta times the constraint's
// natural scale: a quarter of a two-sided bound's range, 1 for a one-sided bound, r^2 for an
// obstacle of radius r.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/prepare_problem.h"
#include "solver/transcription/transcription.h"

namespace dirtrel {
namespace {

// The delta vector of the first constraint block whose label starts with `prefix`.
std::vector<double> DeltasOf(const PenalizedProblem& p, const std::string& prefix) {
  for (int k = 0; k < p.NumConstraintBlocks(); ++k) {
    if (p.constraint_block(k).label.rfind(prefix, 0) == 0) return p.constraint_block(k).delta;
  }
  ADD_FAILURE() << "no constraint block labelled '" << prefix << "...'";
  return {};
}

std::vector<double> TranscribedDeltas(const std::string& file, double barrier_delta,
                                      const std::string& prefix) {
  PreparedProblem prepared =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + file);
  prepared.problem.solver.barrier_delta = barrier_delta;
  const Problem& pr = prepared.problem;
  TrajectoryVariables vars(pr.knots, prepared.robot->NumStates(), prepared.robot->NumInputs());
  PenalizedProblem penalized;
  AddDirtranTerms(pr, prepared.robot, &vars, &penalized);
  return DeltasOf(penalized, prefix);
}

// Pendulum input bounds [-3, 3]: natural scale 6 / 4 = 1.5 for both sides.
TEST(BarrierScale, InputBoundsScaleWithBarrierDelta) {
  EXPECT_EQ(TranscribedDeltas("pendulum.yaml", 1.0, "input bounds"),
            (std::vector<double>{1.5, 1.5}));
  EXPECT_EQ(TranscribedDeltas("pendulum.yaml", 2.0, "input bounds"),
            (std::vector<double>{3.0, 3.0}));
}

// Pendulum time-step bounds, written on the duration (duration_bound_residual.h): T in
// [1, 4] s, natural scale 3 / 4 = 0.75 s.
TEST(BarrierScale, TimeStepBoundsScaleWithBarrierDelta) {
  const std::vector<double> d = TranscribedDeltas("pendulum.yaml", 0.5, "time step bounds");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d[0], 0.5 * 0.75);
  EXPECT_DOUBLE_EQ(d[1], 0.5 * 0.75);
}

// The obstacle's scale is r^2 (g = |p - c|^2 - r^2 has units of length^2).
TEST(BarrierScale, ObstacleScalesWithBarrierDelta) {
  const std::vector<double> one = TranscribedDeltas("obstacle.yaml", 1.0, "obstacle 0");
  const std::vector<double> three = TranscribedDeltas("obstacle.yaml", 3.0, "obstacle 0");
  ASSERT_EQ(one.size(), 1u);
  ASSERT_EQ(three.size(), 1u);
  EXPECT_DOUBLE_EQ(three[0], 3.0 * one[0]);
}

// The floor 1e-3 keeps delta positive for a tiny factor.
TEST(BarrierScale, FloorKeepsDeltaPositive) {
  EXPECT_EQ(TranscribedDeltas("pendulum.yaml", 1e-9, "input bounds"),
            (std::vector<double>{1e-3, 1e-3}));
}

}  // namespace
}  // namespace dirtrel
