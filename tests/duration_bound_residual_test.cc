// DurationBoundResidual: g = [(N - 1) h - T_min, T_max - (N - 1) h], in seconds. The value against
// the closed form, the Jacobian against central differences (a wrong one:
// tests/wrong_jacobian_test.cc); and, end to end, the reason it exists: minimum time with no finite
// input bound reaches T = T_min (before, written on h, the bound's penalty was (N - 1)^2 times
// weaker than the cost and the solve "converged" at the middle of the time bounds).
#include "solver/residuals/duration_bound_residual.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

constexpr int kIntervals = 50;  // N = 51 knots
constexpr double kMin = 1.0, kMax = 4.0, kH = 0.03;

TEST(DurationBoundResidual, ValueMatchesClosedForm) {
  auto g = MakeAutoDiffCostFunction(DurationBoundResidual(kMin, kMax, kIntervals));
  ASSERT_EQ(g->num_residuals(), 2);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*g, {{kH}}, &r));
  // T = 50 * 0.03 = 1.5 s: 0.5 s above T_min, 2.5 s below T_max (one product: rounding only).
  EXPECT_NEAR(r[0], 0.5, 1e-14);
  EXPECT_NEAR(r[1], 2.5, 1e-14);
}

TEST(DurationBoundResidual, JacobianMatchesCentralDifferences) {
  auto g = MakeAutoDiffCostFunction(DurationBoundResidual(kMin, kMax, kIntervals));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*g, {{kH}}, &r, &jac));
  // d g / d h = [N - 1, -(N - 1)], exactly.
  EXPECT_EQ(jac[0][0], 50.0);
  EXPECT_EQ(jac[0][1], -50.0);
  // kJacobianTolerance: tests/support/jacobian_check.h (g is linear: no truncation error).
  const auto check = testing::CheckJacobians(*g, {{kH}});
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

// `problem` without finite input bounds; with `guess` (a duration in seconds), that initial
// guess instead of the file's own.
std::string WithoutInputBounds(const std::string& problem, const std::string& name,
                               double guess = 0.0) {
  std::ifstream in(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + problem);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const size_t at = yaml.find("  input_bounds:");
  EXPECT_NE(at, std::string::npos);
  // Unbounded written out, as in the issue: the same as no input_bounds at all.
  if (at != std::string::npos) {
    yaml.replace(at, yaml.find('\n', at) - at, "  input_bounds: {lower: [-.inf], upper: [.inf]}");
  }
  if (guess > 0.0) {
    // Drop the file's initial_guess section (its key line and its duration line), if any.
    for (const char* line : {"\ninitial_guess:", "\n  duration:"}) {
      const size_t at_line = yaml.find(line);
      if (at_line != std::string::npos) {
        yaml.erase(at_line + 1, yaml.find('\n', at_line + 1) - at_line);
      }
    }
    yaml += "\ninitial_guess: {duration: " + std::to_string(guess) + "}\n";
  }
  const std::string path = ::testing::TempDir() + "dirtrel_duration_" +
                           std::to_string(getpid()) + "_" + name + ".yaml";
  std::ofstream(path) << yaml;
  return path;
}

// Minimum time with no input bound: any T can be reached with enough input, so the optimum is
// T = T_min. Both shipped minimum-time problems, from their own initial guess and from a
// guess near T_max (the old answer, the middle of the bounds, did not depend on the guess).
TEST(DurationBoundResidual, MinimumTimeWithoutInputBoundsReachesTheLowerBound) {
  const struct {
    const char* problem;
    double min_duration;
    double guess;  // 0: the file's own initial guess
  } cases[] = {{"pendulum.yaml", 1.0, 0.0},
               {"pendulum.yaml", 1.0, 3.9},  // T_max = 4
               {"double_integrator.yaml", 0.5, 0.0},
               {"double_integrator.yaml", 0.5, 4.9}};  // T_max = 5
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.problem) + ", guess " + std::to_string(c.guess));
    const std::string tag = std::to_string(getpid()) + "_" + std::to_string(int(c.guess * 10));
    const std::string out = ::testing::TempDir() + "dirtrel_duration_out_" + tag + "_" + c.problem;
    const testing::RunResult r =
        testing::RunCommand(testing::Tool("dirtrel_solve") +
                            " --problem=" + WithoutInputBounds(c.problem, tag, c.guess) +
                            " --noplot --out=" + out + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Solution s = ReadSolutionJson(out + "/solution.json");
    // The time-step bound holds to the solver's constraint tolerance 1e-6 (in seconds of T).
    EXPECT_NEAR(s.h * (s.N - 1), c.min_duration, 1e-6) << r.output;
    EXPECT_LE(s.max_defect, 1e-6);
  }
}

}  // namespace
}  // namespace dirtrel
