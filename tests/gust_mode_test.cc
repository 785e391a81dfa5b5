// dirtrel_simulate --gusts end to end (solver/simulation/gust_mode.h): a quadrotor plan solved
// here by dirtrel_solve, a straight flight along y at x = 0.5 (the forest problem without its
// trees), flown under gusts through a problem with one tree on its line (every trial collides)
// and one with a tree 3 m to the side (none does); 1 and 2 threads write the same files; bad
// input exits 2 naming the flag or file.
#include <string>

#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_files.h"

namespace dirtrel {
namespace {

using testing::ReadAll;
using testing::RunCommand;
using testing::RunResult;
using testing::TempPath;
using testing::Tool;

// The forest problem's vehicle, task, weights and bounds (data/problems/quadrotor_forest.yaml)
// with `obstacles` (a YAML list, or "" for none) and 31 knots.
std::string Problem(const std::string& obstacles) {
  std::string text = R"(robot: quadrotor
method: dirtran
integrator: midpoint
knots: 31
time: {fixed: 3.0}
x0:   [0.5, -1.5, 0.5, 0, 0, 0, 0, 4.1666666666666667, 0, 0, 0, 0]
goal: [0.5, 11.0, 0.5, 0, 0, 0, 0, 4.1666666666666667, 0, 0, 0, 0]
constraints:
  initial_state: true
  terminal_state: true
  input_bounds: {lower: [0, 0, 0, 0], upper: [10, 10, 10, 10]}
)";
  if (!obstacles.empty()) text += "  obstacles:\n" + obstacles;
  text += R"(costs:
  running:
    Q: {diag: [0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15]}
    R: {diag: [0.5, 0.5, 0.5, 0.5]}
    time_weighted: true
lqr:
  Q: {diag: [10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1]}
  R: {diag: [0.1, 0.1, 0.1, 0.1]}
  QN: {diag: [10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1]}
)";
  return text;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = TempPath("gust_mode", name);
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

class GustMode : public ::testing::Test {
 protected:
  // The straight-line plan, solved once for the suite (DIRTRAN, well under a second).
  static void SetUpTestSuite() {
    const std::string problem = WriteFile("open.yaml", Problem(""));
    const std::string out = TempPath("gust_mode", "plan");
    const RunResult r = RunCommand(Tool("dirtrel_solve") + " --problem=" + problem +
                                   " --out=" + out + " --noplot 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Plan() = out + "/solution.json";
  }

  // The plan's solution.json.
  static std::string& Plan() {
    static std::string path;
    return path;
  }

  static RunResult Simulate(const std::string& problem, const std::string& out,
                            const std::string& extra) {
    return RunCommand(Tool("dirtrel_simulate") + " --solution=" + Plan() + "," + Plan() +
                      " --labels=a,b --problem=" + problem + " --out=" + out + " --noplot " +
                      extra + " 2>&1");
  }
};

// A tree centred on the plan's line: 0.3 m radius at (0.5, 4.75).
const char kTreeOnTheLine[] = "    - {center: [0.5, 4.75], radius: 0.3, states: [0, 1]}\n";
// A tree 3 m to the +x side.
const char kTreeAside[] = "    - {center: [3.5, 4.75], radius: 0.3, states: [0, 1]}\n";

TEST_F(GustMode, AStraightPlanThroughATreeCollidesInEveryTrial) {
  // The plan is straight: x = 0.5 at every knot to the solver's tolerance.
  const Solution plan = ReadSolutionJson(Plan());
  EXPECT_LT((plan.x.col(0).array() - 0.5).abs().maxCoeff(), 1e-6);
  const std::string out = TempPath("gust_mode", "through");
  const RunResult r = Simulate(WriteFile("through.yaml", Problem(kTreeOnTheLine)), out,
                               "--gusts=0.1,0.5 --trials=6 --threads=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = ReadAll(out + "/gusts.csv");
  // Every trial of both plans at both amplitudes: 6 of 6.
  EXPECT_NE(csv.find("\n0.1,a,6,6,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.5,b,6,6,0,"), std::string::npos) << csv;
  EXPECT_NE(r.output.find("gusts 0.5 N: a 6/6 collide"), std::string::npos) << r.output;
  // The path can be at most 0.3 m (the radius) inside this tree: with --collision_tolerance=0.5
  // no trial counts as a collision, and the rule says where its tolerance came from.
  const RunResult lenient = Simulate(WriteFile("through.yaml", Problem(kTreeOnTheLine)), out,
                                     "--gusts=0.5 --trials=6 --collision_tolerance=0.5");
  ASSERT_EQ(lenient.exit_code, 0) << lenient.output;
  EXPECT_NE(ReadAll(out + "/gusts.csv").find("\n0.5,a,6,0,0,"), std::string::npos);
  EXPECT_NE(lenient.output.find("clearance below -0.5 m (--collision_tolerance)"),
            std::string::npos)
      << lenient.output;
}

TEST_F(GustMode, APlanFarFromTheTreesCollidesInNoTrialAndKeepsItsDistance) {
  const std::string out = TempPath("gust_mode", "aside");
  const RunResult r = Simulate(WriteFile("aside.yaml", Problem(kTreeAside)), out,
                               "--gusts=0.5 --trials=6 --gust_paths=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = ReadAll(out + "/gusts.csv");
  EXPECT_NE(csv.find("\n0.5,a,6,0,0,"), std::string::npos) << csv;
  // The smallest clearance is the nominal 3 - 0.3 = 2.7 m, less what a 0.5 N gust on 0.5 kg
  // does against the TVLQR gains: centimetres, well within 0.2 m.
  const size_t row = csv.find("\n0.5,a,6,0,0,");
  ASSERT_NE(row, std::string::npos);
  const double min_clearance = std::stod(csv.substr(row + 13));
  EXPECT_GT(min_clearance, 2.5);
  EXPECT_LT(min_clearance, 2.7 + 1e-3);
  // gust_paths.csv: trial 0 of both plans, every substep (30 intervals of 20, plus the start).
  const std::string paths = ReadAll(out + "/gust_paths.csv");
  EXPECT_EQ(paths.rfind("amplitude,label,trial,t,x,y\n", 0), 0u) << paths.substr(0, 80);
  size_t lines = 0;
  for (char c : paths) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 2u * (30u * 20u + 1u));
}

TEST_F(GustMode, OneAndTwoThreadsWriteTheSameFiles) {
  const std::string problem = WriteFile("threads.yaml", Problem(kTreeOnTheLine));
  const std::string one = TempPath("gust_mode", "one"), two = TempPath("gust_mode", "two");
  ASSERT_EQ(Simulate(problem, one, "--gusts=0.3 --trials=8 --threads=1").exit_code, 0);
  ASSERT_EQ(Simulate(problem, two, "--gusts=0.3 --trials=8 --threads=2").exit_code, 0);
  const std::string json = ReadAll(one + "/gusts.json");
  EXPECT_NE(json.find("\"format\": \"dirtrel.gusts/1\""), std::string::npos);
  EXPECT_EQ(json, ReadAll(two + "/gusts.json"));
  EXPECT_EQ(ReadAll(one + "/gusts.csv"), ReadAll(two + "/gusts.csv"));
}

TEST_F(GustMode, BadInputExitsTwoAndSaysWhatToGive) {
  const std::string with_tree = WriteFile("bad.yaml", Problem(kTreeOnTheLine));
  const std::string out = TempPath("gust_mode", "bad");
  const struct {
    std::string problem, extra, phrase;
  } cases[] = {
      {WriteFile("no_trees.yaml", Problem("")), "--gusts=0.1", "has no obstacles"},
      {with_tree, "--gusts=0.1,0", "'0' is not a peak gust force > 0"},
      {with_tree, "--gusts=0.1 --trials=0", "--trials=0: give 1 to 10000"},
      {with_tree, "--gusts=0.1 --labels=a,b,c", "--labels has 3 names for 2 solutions"},
  };
  for (const auto& c : cases) {
    const RunResult r = Simulate(c.problem, out, c.extra);
    EXPECT_EQ(r.exit_code, 2) << c.extra << "\n" << r.output;
    EXPECT_NE(r.output.find(c.phrase), std::string::npos) << c.extra << "\n" << r.output;
  }
  const RunResult no_problem = RunCommand(Tool("dirtrel_simulate") + " --solution=" + Plan() +
                                          " --gusts=0.1 --out=" + out + " --noplot 2>&1");
  EXPECT_EQ(no_problem.exit_code, 2) << no_problem.output;
  EXPECT_NE(no_problem.output.find("--gusts needs --problem=FILE"), std::string::npos)
      << no_problem.output;
}

}  // namespace
}  // namespace dirtrel
