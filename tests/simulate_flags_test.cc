// dirtrel_simulate's flags as text -> SimulateOptions (solver/simulation/simulate_flags.h): each
// flag through its own parser, and the counts bounded (before: --substeps=1000000000 sized a
// path of (N - 1) 1e9 + 1 states, an int overflow and then the out-of-memory killer).
#include "solver/simulation/simulate_flags.h"

#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "solver/error.h"
#include "solver/problem.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "tests/support/input_error.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

SimulateFlags Flags() {
  SimulateFlags f;
  f.solution = "a/solution.json,b/solution.json";
  return f;
}

std::string ErrorOf(const SimulateFlags& f) {
  return testing_support::InputErrorOf([&] { ParseSimulateFlags(f); });
}

TEST(SimulateFlags, EachFlagGoesThroughItsParser) {
  SimulateFlags f = Flags();
  f.labels = "dirtran,dirtrel";
  f.set = "m=1.2,A[0,1]=3";
  f.disturbance = "noise:2";
  f.sweep = "m:0.5:2:0.5";
  f.samples = 3;
  f.sample_parameter = "m:0.8:1.2";
  f.u_lower = "-3,-inf";
  f.goal = "pi,0";
  const SimulateOptions o = ParseSimulateFlags(f);
  EXPECT_EQ(o.solutions, (std::vector<std::string>{"a/solution.json", "b/solution.json"}));
  EXPECT_EQ(o.labels, (std::vector<std::string>{"dirtran", "dirtrel"}));
  ASSERT_EQ(o.set.size(), 2u);
  EXPECT_EQ(o.set[1], std::make_pair(std::string("A[0,1]"), 3.0));
  EXPECT_EQ(o.disturbance.kind, DisturbanceSpec::Kind::kNoise);
  EXPECT_EQ(o.sweep.Values(), (std::vector<double>{0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(o.sample.parameter, "m");
  EXPECT_EQ(o.sample.hi, 1.2);
  ASSERT_EQ(o.u_lower.size(), 2);
  EXPECT_EQ(o.u_lower[1], -kInfinity);
  EXPECT_EQ(o.u_upper.size(), 0);
  ASSERT_EQ(o.goal.size(), 2);
  EXPECT_EQ(o.goal[0], M_PI);
}

// --angle_tolerance or --rate_tolerance given, even at its default value, asks for the swing-up
// criterion (simulation_case.h); neither given leaves the problem's per-state verdict.
TEST(SimulateFlags, AToleranceFlagGivenAsksForTheSwingUpCriterion) {
  SimulateFlags f = Flags();
  EXPECT_FALSE(ParseSimulateFlags(f).swing_up_tolerance_given);
  f.rate_tolerance_given = true;
  EXPECT_TRUE(ParseSimulateFlags(f).swing_up_tolerance_given);
  f.rate_tolerance_given = false;
  f.angle_tolerance_given = true;
  EXPECT_TRUE(ParseSimulateFlags(f).swing_up_tolerance_given);
}

TEST(SimulateFlags, CountsAndTolerancesOutOfRangeNameTheFlag) {
  SimulateFlags f = Flags();
  f.substeps = 0;
  EXPECT_NE(ErrorOf(f).find("--substeps=0: give 1 to 10000 RK4 substeps"), std::string::npos);
  f.substeps = 1000000000;
  EXPECT_NE(ErrorOf(f).find("--substeps=1000000000: give 1 to 10000"), std::string::npos);
  f = Flags();
  f.samples = -1;
  EXPECT_NE(ErrorOf(f).find("--samples=-1: give 0 to 10000 sampled runs"), std::string::npos);
  f = Flags();
  f.angle_tolerance = std::nan("");
  EXPECT_NE(ErrorOf(f).find("--angle_tolerance=nan: give a tolerance >= 0"), std::string::npos);
  f = Flags();
  f.solution = "";
  EXPECT_NE(ErrorOf(f).find("--solution is required"), std::string::npos);
}

TEST(SimulateFlags, GustFlagsAreParsedAndChecked) {
  SimulateFlags f = Flags();
  f.gusts = "0.1,0.2,0.5";
  f.gust_z = 0.07;
  f.trials = 30;
  f.threads = 2;
  f.gust_paths = 3;
  const SimulateOptions o = ParseSimulateFlags(f);
  EXPECT_EQ(o.gusts.amplitudes, (std::vector<double>{0.1, 0.2, 0.5}));
  EXPECT_EQ(o.gusts.vertical, 0.07);
  EXPECT_EQ(o.gusts.trials, 30);
  EXPECT_EQ(o.gusts.threads, 2);
  EXPECT_EQ(o.gusts.kept_paths, 3);
  EXPECT_FALSE(o.gusts.tolerance.has_value());  // the problem's solver.tolerance
  f.collision_tolerance = 0.01;
  f.collision_tolerance_given = true;
  EXPECT_EQ(ParseSimulateFlags(f).gusts.tolerance, 0.01);
  const std::pair<std::function<void(SimulateFlags*)>, std::string> cases[] = {
      {[](SimulateFlags* f) { f->gusts = "0.1,0"; },
       "--gusts=0.1,0: '0' is not a peak gust force > 0"},
      {[](SimulateFlags* f) { f->gusts = "-0.2"; }, "'-0.2' is not a peak gust force > 0"},
      {[](SimulateFlags* f) { f->gusts = "0.1,inf"; }, "'inf' is not a peak gust force"},
      {[](SimulateFlags* f) { f->gusts = "x"; }, "'x' is not a peak gust force"},
      {[](SimulateFlags* f) { f->gusts = ","; }, "--gusts=,: '' is not a peak gust force"},
      {[](SimulateFlags* f) { f->trials = 0; }, "--trials=0: give 1 to 10000 gust trials"},
      {[](SimulateFlags* f) { f->trials = -5; }, "--trials=-5: give 1 to 10000"},
      {[](SimulateFlags* f) { f->threads = 0; }, "--threads=0: give 1 to 256 threads"},
      {[](SimulateFlags* f) { f->gust_paths = 101; }, "--gust_paths=101: give 0 to 100"},
      {[](SimulateFlags* f) { f->gust_z = -1; }, "--gust_z=-1: give the vertical gust's peak"},
      {[](SimulateFlags* f) {
         f->gusts = "0.1";
         f->disturbance = "noise:1,1,1";
       },
       "--gusts with --disturbance=noise:1,1,1: the gust Monte Carlo draws its own"},
      {[](SimulateFlags* f) {
         f->collision_tolerance = -0.01;
         f->collision_tolerance_given = true;
       },
       "--collision_tolerance=-0.01: give a depth >= 0"}};
  for (const auto& [edit, phrase] : cases) {
    SimulateFlags g = Flags();
    edit(&g);
    const std::string message = ErrorOf(g);
    EXPECT_NE(message.find(phrase), std::string::npos)
        << "expected '" << phrase << "' in " << message;
  }
}

TEST(SimulateFlags, MalformedTextNamesTheFlag) {
  const std::pair<std::function<void(SimulateFlags*)>, std::string> cases[] = {
      {[](SimulateFlags* f) { f->sweep = "mu:0:1"; }, "--sweep=mu:0:1: use name:start:stop:step"},
      {[](SimulateFlags* f) { f->disturbance = "noise:a"; }, "--disturbance=noise:a: use none"},
      {[](SimulateFlags* f) { f->set = "m"; }, "--set: 'm' is not name=value"},
      {[](SimulateFlags* f) { f->goal = "1,x"; }, "--goal: 'x' is not a number"},
      {[](SimulateFlags* f) { f->sample_parameter = "m:1"; }, "--sample_parameter=m:1: use"},
      {[](SimulateFlags* f) { f->sample_parameter = "m:-inf:1"; },
       "--sample_parameter: '-inf' is not a finite number"},
      {[](SimulateFlags* f) { f->u_upper = std::string(401, ','); }, "--u_upper: 402 numbers"}};
  for (const auto& [edit, phrase] : cases) {
    SimulateFlags f = Flags();
    edit(&f);
    const std::string message = ErrorOf(f);
    EXPECT_NE(message.find(phrase), std::string::npos)
        << "expected '" << phrase << "' in " << message;
  }
}

// The path's length is bounded once the plan's N and nx are known: (N - 1) substeps + 1 states
// of nx entries at most kMaxSimulationValues.
TEST(SimulateFlags, SimulatedPathIsBounded) {
  Solution plan;
  plan.h = 0.01;
  plan.x = Eigen::MatrixXd::Zero(10001, 2);
  plan.u = Eigen::MatrixXd::Zero(10000, 1);
  plan.K.assign(10000, Eigen::MatrixXd::Zero(1, 2));
  ClosedLoopOptions options;
  options.substeps = 10000;  // within the flag's range: 1e8 steps of 2 states here
  try {
    ClosedLoopSimulator simulator(plan, options);
    FAIL() << "a path of 2e8 state entries was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--substeps=10000 with N = 10001 knots and nx = 2 makes "
                                         "a path of 200000002 state entries"),
              std::string::npos)
        << e.what();
  }
  options.substeps = 20;
  EXPECT_NO_THROW(ClosedLoopSimulator(plan, options));
}

// Through the program: before, --substeps had no upper bound.
TEST(SimulateFlags, ProgramRejectsHugeSubstepsWithExitTwo) {
  const testing::RunResult r =
      testing::RunCommand(testing::Tool("dirtrel_simulate") +
                          " --solution=none.json --substeps=1000000000 --noplot 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--substeps=1000000000: give 1 to 10000"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dirtrel
