// The default closed-loop verdict comes from the problem, for every robot
// (solver/simulation/simulation_case.h, success_criterion.h; docs/problem_files.md,
// "Closed-loop verdict"): every state within the default goal tolerance of the goal when the
// problem has no `simulation` section, the state and its excess named when it fails; the
// shipped swing-up files state the old criterion in their section; the swing-up flags still
// override; the documented defaults are the code's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "solver/error.h"
#include "solver/io/problem_file.h"
#include "solver/simulation/simulation_case.h"
#include "solver/simulation/success_criterion.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_files.h"

namespace dirtrel {
namespace {

std::string Source(const std::string& path) { return std::string(DIRTREL_SOURCE_DIR) + "/" + path; }

// A DIRTRAN plan of the double integrator (robot linear, states x0 and x1: no state is named
// theta or thetadot); returns its solution.json.
std::string DoubleIntegratorPlan() {
  const std::string dir = testing::TempPath("verdict", "plan");
  const testing::RunResult r = testing::RunCommand(testing::Tool("dirtrel_solve") + " --problem=" +
                                                   Source("data/problems/double_integrator.yaml") +
                                                   " --noplot --out=" + dir + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir + "/solution.json";
}

// double_integrator.yaml with its goal line replaced by `goal` (no simulation section).
std::string DoubleIntegratorWithGoal(const std::string& goal) {
  std::string text = testing::ReadAll(Source("data/problems/double_integrator.yaml"));
  const std::string line = "goal: [1, 0]";
  const size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos) << "double_integrator.yaml's goal line changed";
  text.replace(at, line.size(), "goal: " + goal);
  const std::string path = testing::TempPath("verdict", "problem.yaml");
  std::ofstream(path) << text;
  return path;
}

SimulateOptions Options(const std::string& plan, const std::string& problem) {
  SimulateOptions o;
  o.solutions = {plan};
  o.problem = problem;
  o.plugin_dir = DIRTREL_PLUGIN_DIR;
  o.plot = false;
  return o;
}

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(ProblemVerdictTest, TheDefaultJudgesEveryStateOfARobotWithoutThetaNames) {
  const std::string plan = DoubleIntegratorPlan();
  const SimulationSettings settings =
      SimulationSettingsOf(Options(plan, Source("data/problems/double_integrator.yaml")));
  ASSERT_FALSE(settings.simulation.defined) << "double_integrator.yaml has no simulation section";
  const std::vector<SimulationCase> cases = LoadSimulationCases(settings);
  ASSERT_EQ(cases.size(), 1u);
  const SimulationCase& c = cases[0];
  EXPECT_EQ(c.plan.state_names, (std::vector<std::string>{"x0", "x1"}));
  EXPECT_THROW(SwingUpCriterion(c.plan.state_names), InputError)
      << "the old default had no verdict for this robot";
  ASSERT_EQ(c.criterion.goal_tolerance.size(), 2);
  EXPECT_EQ(c.criterion.goal_tolerance[0], 0.1);
  EXPECT_EQ(c.criterion.goal_tolerance[1], 0.1);
  EXPECT_TRUE(c.criterion.angle_states.empty());
  EXPECT_NE(CriterionText(c, settings).find("|x0 - 1| <= 0.1, |x1 - 0| <= 0.1 at T"),
            std::string::npos)
      << CriterionText(c, settings);
  EXPECT_NE(CriterionText(c, settings).find("the default goal tolerance 0.1 per state"),
            std::string::npos)
      << CriterionText(c, settings);

  const SimulationTrial t = RunTrial(c, settings, {}, 1);
  EXPECT_TRUE(t.verdict.success) << VerdictLine(c, t);
  EXPECT_TRUE(t.verdict.path_checked);
  // The plant is the plan's model, and a double integrator with the input held over each
  // interval is integrated exactly by the plan's midpoint rule and by RK4: the closed loop ends
  // where the plan does, at the goal within the solver's tolerance 1e-6 (1e-4 leaves room).
  EXPECT_LT(t.verdict.worst_state_error, 1e-4) << VerdictLine(c, t);
}

// The same plan judged against a goal 0.25 further on: the run ends 0.25 short in position,
// which the default (0.1) rejects, naming the state and how far off it is.
TEST(ProblemVerdictTest, TheDefaultFailsARunThatEndsOffTheGoalAndNamesTheState) {
  const std::string plan = DoubleIntegratorPlan();
  const SimulationSettings settings =
      SimulationSettingsOf(Options(plan, DoubleIntegratorWithGoal("[1.25, 0]")));
  const std::vector<SimulationCase> cases = LoadSimulationCases(settings);
  ASSERT_EQ(cases.size(), 1u);
  const SimulationTrial t = RunTrial(cases[0], settings, {}, 1);
  EXPECT_FALSE(t.verdict.success);
  EXPECT_EQ(t.verdict.worst_state, 0);
  // The run ends at x0 = 1 within the solver's tolerance 1e-6 (exact integration, as above).
  EXPECT_NEAR(t.verdict.worst_state_error, 0.25, 1e-4);
  const std::string line = VerdictLine(cases[0], t);
  EXPECT_NE(line.find("FAILURE (largest final error, relative to its tolerance: x0 0.25;"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("> tolerance 0.1"), std::string::npos) << line;
}

// The cart-pole's cart position: the swing-up criterion never looked at it, the default does.
TEST(ProblemVerdictTest, TheDefaultJudgesTheCartPosition) {
  const std::vector<std::string> names = {"x", "theta", "xdot", "thetadot"};
  const Eigen::VectorXd goal = Vec({0, M_PI, 0, 0});
  const Eigen::VectorXd cart_off = Vec({0.7, M_PI + 0.02, 0.05, 0.03});
  EXPECT_TRUE(Judge(SwingUpCriterion(names), cart_off, goal).success)
      << "the swing-up criterion does not judge the cart";
  SuccessCriterion c;
  c.goal_tolerance = DefaultGoalTolerance(4);
  const Verdict v = Judge(c, cart_off, goal);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.worst_state, 0);
  EXPECT_NEAR(v.worst_state_error, 0.7, 1e-12);  // one subtraction: rounding only
  EXPECT_NE(v.reason.find("final state 0 is 0.7 from the goal > tolerance 0.1"), std::string::npos)
      << v.reason;
  SimulationCase sc;
  sc.label = "dirtran";
  sc.plan.state_names = names;
  sc.criterion = c;
  SimulationTrial t;
  t.verdict = v;
  EXPECT_NE(
      VerdictLine(sc, t).find("FAILURE (largest final error, relative to its tolerance: x 0.7;"),
      std::string::npos)
      << VerdictLine(sc, t);
}

// pendulum.yaml and cartpole.yaml state the swing-up criterion their reproductions use
// (docs/results.md): the same verdict as SwingUpCriterion on every final state tried, on both
// sides of each threshold, with the cart never judged.
TEST(ProblemVerdictTest, TheShippedSwingUpSectionsAreTheOldCriterion) {
  const double inf = std::numeric_limits<double>::infinity();
  const ProblemFile pendulum = LoadProblemFile(Source("data/problems/pendulum.yaml"));
  const ProblemFile cartpole = LoadProblemFile(Source("data/problems/cartpole.yaml"));
  ASSERT_TRUE(pendulum.problem.simulation.defined);
  ASSERT_TRUE(cartpole.problem.simulation.defined);
  ASSERT_EQ(pendulum.problem.simulation.goal_tolerance.size(), 2);
  EXPECT_EQ(pendulum.problem.simulation.goal_tolerance, Vec({0.1, 1.0}));
  EXPECT_EQ(pendulum.problem.simulation.angle_states, std::vector<int>{0});
  ASSERT_EQ(cartpole.problem.simulation.goal_tolerance.size(), 4);
  EXPECT_EQ(cartpole.problem.simulation.goal_tolerance, Vec({inf, 0.1, inf, 1.0}));
  EXPECT_EQ(cartpole.problem.simulation.angle_states, std::vector<int>{1});

  const std::vector<double> angles = {
      0.0, 0.05, 0.0999, 0.1, 0.1001, 0.3, -0.1, -0.10001, 2 * M_PI + 0.05, -2 * M_PI - 0.2, M_PI};
  const std::vector<double> rates = {0.0, 0.5, 1.0, -1.0, 1.0001, -1.2, 30.0};
  int cases = 0;
  for (double a : angles) {
    for (double r : rates) {
      SuccessCriterion p;
      p.goal_tolerance = pendulum.problem.simulation.goal_tolerance;
      p.angle_states = pendulum.problem.simulation.angle_states;
      const Eigen::VectorXd pg = pendulum.problem.goal;
      const Eigen::VectorXd px = Vec({pg[0] + a, pg[1] + r});
      EXPECT_EQ(Judge(p, px, pg).success,
                Judge(SwingUpCriterion({"theta", "thetadot"}), px, pg).success)
          << "pendulum, angle offset " << a << ", rate " << r;
      for (double cart : {0.0, 0.7, -25.0}) {
        SuccessCriterion q;
        q.goal_tolerance = cartpole.problem.simulation.goal_tolerance;
        q.angle_states = cartpole.problem.simulation.angle_states;
        const Eigen::VectorXd qg = cartpole.problem.goal;
        const Eigen::VectorXd qx = Vec({qg[0] + cart, qg[1] + a, qg[2] - cart, qg[3] + r});
        EXPECT_EQ(Judge(q, qx, qg).success,
                  Judge(SwingUpCriterion({"x", "theta", "xdot", "thetadot"}), qx, qg).success)
            << "cart-pole, cart " << cart << ", angle offset " << a << ", rate " << r;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 231);
  // Both outcomes occur: the grid tests the thresholds, not only one side of them.
  SuccessCriterion p;
  p.goal_tolerance = pendulum.problem.simulation.goal_tolerance;
  p.angle_states = {0};
  EXPECT_TRUE(Judge(p, Vec({M_PI + 0.0999, 1.0}), Vec({M_PI, 0})).success)
      << "the rate limit itself is inside";
  EXPECT_FALSE(Judge(p, Vec({M_PI + 0.1001, 0}), Vec({M_PI, 0})).success);
}

// --angle_state / --rate_state (and the tolerance flags) still ask for the swing-up criterion;
// on a robot without theta names the tolerance flags alone judge nothing and say what to do.
TEST(ProblemVerdictTest, TheSwingUpFlagsOverrideTheDefault) {
  const std::string plan = DoubleIntegratorPlan();
  SimulateOptions o = Options(plan, Source("data/problems/double_integrator.yaml"));
  o.angle_state = "none";
  o.rate_state = "x1";
  const SimulationSettings settings = SimulationSettingsOf(o);
  const std::vector<SimulationCase> cases = LoadSimulationCases(settings);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].criterion.goal_tolerance.size(), 0) << "swing-up mode";
  EXPECT_TRUE(cases[0].criterion.angle_states.empty());
  EXPECT_EQ(cases[0].criterion.rate_states, std::vector<int>{1});
  EXPECT_EQ(CriterionText(cases[0], settings), "|x1 - 0| <= 1 at T");

  SimulateOptions only_tolerance = Options(plan, Source("data/problems/double_integrator.yaml"));
  only_tolerance.swing_up_tolerance_given = true;
  try {
    LoadSimulationCases(SimulationSettingsOf(only_tolerance));
    FAIL() << "a swing-up criterion that judges no state was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("judges no state of robot 'linear' (states x0, x1;"), std::string::npos)
        << message;
    EXPECT_NE(message.find("name them with --angle_state and --rate_state"), std::string::npos)
        << message;
  }
}

// docs/problem_files.md, "Closed-loop verdict", states the defaults; they are the code's.
TEST(ProblemVerdictTest, TheDocumentedDefaultsAreTheCodes) {
  const std::string doc = testing::ReadAll(Source("docs/problem_files.md"));
  const std::string row = "| `simulation.goal_tolerance` | ";
  const size_t at = doc.find(row);
  ASSERT_NE(at, std::string::npos) << "the table row of simulation.goal_tolerance is gone";
  EXPECT_EQ(std::stod(doc.substr(at + row.size())), kDefaultGoalTolerance);
  EXPECT_NE(doc.find("| `simulation.goal_tolerance` | 0.1 in every state |"), std::string::npos);
  EXPECT_NE(doc.find("| `simulation.angle_states` | none |"), std::string::npos);
  EXPECT_NE(doc.find("every state gets\n0.1 (`kDefaultGoalTolerance`"), std::string::npos);
  const Eigen::VectorXd d = DefaultGoalTolerance(3);
  ASSERT_EQ(d.size(), 3);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(d[j], 0.1);
  EXPECT_EQ(SimulationSpec().goal_tolerance.size(), 0) << "empty: the default";
  EXPECT_TRUE(SimulationSpec().angle_states.empty());
}

}  // namespace
}  // namespace dirtrel
