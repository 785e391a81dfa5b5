// Failed residual evaluations (solver/constraints/evaluation_failures.h): counted, with the
// last one named, on a cost function, and end to end on a plugin with a NaN region away from
// the initial guess (before: 40 iterations of step 0 and no word of failed evaluations).
#include "solver/constraints/evaluation_failures.h"

#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

// r = sqrt(0.5 - x): false for x > 0.5, as a plugin that cannot evaluate there.
struct HalfSqrt {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    if (!(x[0] < T(0.5))) return false;
    r[0] = sqrt(T(0.5) - x[0]);
    return true;
  }
};

TEST(EvaluationFailures, CountsFailuresAndNamesTheLast) {
  auto failures = std::make_shared<EvaluationFailures>();
  const FailureCountingCostFunction f(
      std::make_shared<ceres::AutoDiffCostFunction<HalfSqrt, 1, 1>>(new HalfSqrt),
      "dynamics defect, interval 7", failures);
  double r = 0.0;
  for (double x : {0.1, 0.7, 0.3, 0.9}) {
    const double* p = &x;
    f.Evaluate(&p, &r, nullptr);
  }
  EXPECT_EQ(failures->count(), 2);  // 0.7 and 0.9
  EXPECT_EQ(failures->Last(), "dynamics defect, interval 7 at [0.9]");
}

TEST(EvaluationFailures, NothingFailedSaysNothing) {
  const EvaluationFailures none;
  EXPECT_EQ(none.count(), 0);
  EXPECT_EQ(none.Last(), "");
}

TEST(EvaluationFailures, ReportedOnTheProgressLineAndInTheSolution) {
  const std::string out = ::testing::TempDir() + "dirtrel_failed_evaluations";
  const testing::RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/tests/data/problems/nan_region.yaml --plugin_dir=" + DIRTREL_TEST_PLUGIN_DIR +
      " --noplot --out=" + out + " 2>&1");
  EXPECT_NE(r.output.find("failed evaluations (NaN/inf or false from a residual), last: "
                          "dynamics defect, interval "),
            std::string::npos)
      << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_GT(s.failed_evaluations, 0);
  EXPECT_EQ(s.last_failed_evaluation.rfind("dynamics defect, interval ", 0), 0u)
      << s.last_failed_evaluation;
  long long per_iteration = 0;
  for (const OuterIterationRecord& rec : s.history) per_iteration += rec.failed_evaluations;
  EXPECT_EQ(per_iteration, s.failed_evaluations);
}

}  // namespace
}  // namespace dirtrel
