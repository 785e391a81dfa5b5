// Solves with costs and constraints on task-space outputs, end to end, on the pendulum plugin
// (whose SDK model exports bob.position and bob.velocity): the upright goal given only as
// terminal output equalities (the bob above the pivot, at rest) is reached; a sphere the bob
// must keep out of is kept out of at every knot; DIRTREL with the robust support rule keeps
// the first-order worst case of that sphere outside too (each knot's funnel ellipsoid, mapped
// through the output Jacobian).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plugins/loader.h"
#include "solver/io/problem_file.h"
#include "solver/output_report.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

const std::string kSource = std::string(DIRTREL_SOURCE_DIR) + "/data/problems/outputs_e2e.yaml";

// The paper's pendulum swing-up (pendulum.yaml) with the goal state replaced by outputs.
const std::string kPendulum = R"(robot: pendulum
knots: 31
time: {min: 1.0, max: 4.0}
x0: [0, 0]
goal: [pi, 0]          # the initial guess's end point only
constraints:
  terminal_state: false
  input_bounds: {lower: [-3], upper: [3]}
  terminal_outputs:
    - {output: bob.position, value: [0, 0.5]}
    - {output: bob.velocity, value: [0, 0]}
costs:
  minimum_time: 1.0
lqr: {Q: {diag: [10, 1]}, R: [[0.1]], QN: {diag: [100, 100]}}
robust: {D: [[0.01]], rule: support}   # +-0.1 kg (with the paper's 0.2 kg the sphere leaves no room)
)";

PreparedProblem Prepare(const std::string& text) {
  return PrepareProblem(ParseProblemYaml(text, kSource), {DIRTREL_PLUGIN_DIR});
}

// bob = lc (sin theta, -cos theta), lc = 0.5 (robots/pendulum/pendulum.cc).
Eigen::Vector2d Bob(double theta) { return {0.5 * std::sin(theta), -0.5 * std::cos(theta)}; }

TEST(OutputTermsEndToEndTest, TerminalOutputEqualitiesReachTheUprightState) {
  const PreparedProblem p = Prepare(kPendulum);
  const Solution s = Solve(p.problem, p.robot, {}, nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  const int N = s.N;
  const double theta = s.x(N - 1, 0), rate = s.x(N - 1, 1);
  // The bob at (0, 0.5) is theta = pi mod 2 pi; at rest. The equalities hold to the solver's
  // tolerance 1e-6 (in metres and m/s; lc = 0.5 turns that into 2e-6 rad): 1e-5.
  EXPECT_NEAR(std::remainder(theta - M_PI, 2 * M_PI), 0.0, 1e-5);
  EXPECT_NEAR(rate, 0.0, 1e-5);
  std::printf("outputs-only goal: T = %.4f s, theta_N = %.6f, %d outer iterations\n", (N - 1) * s.h,
              theta, s.outer_iterations);
}

// A sphere of radius 0.15 centred 0.51 m from the pivot, 101 degrees up from hanging on the
// positive side, cuts the bob's circle there: the swing must not pass it, so it swings up on
// the negative side. (Centred exactly on a knot of the straight initial guess, g's gradient
// would vanish there and the feasibility phase could not move; a sphere across the circle at
// 90 degrees leaves no way up within the input bound from that guess, which the solver reports
// as infeasible.)
std::string WithSphere() {
  std::string text = kPendulum;
  text.replace(text.find("costs:"), 6,
               "  output_obstacles:\n"
               "    - {output: bob.position, sphere: {center: [0.5, 0.1], radius: 0.15}}\n"
               "costs:");
  return text;
}

TEST(OutputTermsEndToEndTest, TheBobKeepsOutOfASphere) {
  const PreparedProblem p = Prepare(WithSphere());
  const Solution s = Solve(p.problem, p.robot, {}, nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  double clearance = INFINITY;
  for (int i = 0; i < s.N; ++i) {
    clearance = std::min(clearance, (Bob(s.x(i, 0)) - Eigen::Vector2d(0.5, 0.1)).norm() - 0.15);
  }
  // g = |y - c|^2 - r^2 >= -1e-6 (the solver's tolerance) means |y - c| - r >= -1e-6 / (2 r).
  EXPECT_GT(clearance, -1e-5);
  std::printf("sphere: smallest clearance %.3e m at the knots, T = %.4f s\n", clearance,
              (s.N - 1) * s.h);
  // dirtrel_solve's summary lines (solver/output_report.h): the two equalities, then the
  // sphere, with the clearance found above.
  const std::vector<std::string> lines =
      DescribeOutputTerms(p.problem, RobotOutputsOf(p.robot), s.x);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("terminal bob.position = [", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("(required [0, 0.5]; error "), std::string::npos) << lines[0];
  EXPECT_EQ(lines[2].rfind("output obstacle 0 (bob.position, sphere): smallest g ", 0), 0u)
      << lines[2];
  const size_t at = lines[2].find("|y - c| - r = ");
  ASSERT_NE(at, std::string::npos) << lines[2];
  // The same distance from the plugin's output and from Bob() here: a few roundings of
  // O(1) numbers, 1e-12 m (the line has 10 significant digits).
  EXPECT_NEAR(std::stod(lines[2].substr(at + 14)), clearance, 1e-12) << lines[2];
}

TEST(OutputTermsEndToEndTest, DirtrelKeepsTheFunnelOutOfTheSphere) {
  PreparedProblem p = Prepare(WithSphere());
  p.problem.method = Method::kDirtrel;
  const Solution s = Solve(p.problem, p.robot, {}, nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  ASSERT_EQ(static_cast<int>(s.E.size()), s.N);
  // The support rule at every knot: g(h(x)) - |S' a| >= 0 with a = J_h' grad g, here
  // a_theta = lc (cos theta, sin theta) . 2 (y - c) and a_thetadot = 0, |S' a| = sqrt(a' E a).
  double worst = INFINITY;
  for (int i = 0; i < s.N; ++i) {
    const double theta = s.x(i, 0);
    const Eigen::Vector2d d = Bob(theta) - Eigen::Vector2d(0.5, 0.1);
    const double a = 0.5 * Eigen::Vector2d(std::cos(theta), std::sin(theta)).dot(2 * d);
    const double support = d.squaredNorm() - 0.15 * 0.15 - std::sqrt(a * a * s.E[i](0, 0));
    worst = std::min(worst, support);
  }
  // The smoothed norm snorm(z) <= |z| + 0 and >= |z| - eps (eps = 1e-4), and the solver's
  // tolerance 1e-6: the exact support value is at least -1e-4 - 1e-6; -2e-4.
  EXPECT_GT(worst, -2e-4);
  std::printf("DIRTREL sphere: worst first-order support value %.3e, T = %.4f s\n", worst,
              (s.N - 1) * s.h);
}

}  // namespace
}  // namespace dirtrel
