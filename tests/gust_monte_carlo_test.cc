// RunGustMonteCarlo (solver/simulation/gust_monte_carlo.h) on a planar double integrator (the
// linear plugin: x = [px, py, vx, vy], u = acceleration, w = a world-frame force on a 0.5 kg
// body, w_z unused) flying along y past a tree placed so that some gusts push it in and others
// do not. Checked: the counts are the same for a seed on 1, 2 and 3 threads, bit for bit; trial
// k is GustGenerator's trial k, flown by every plan (recomputed here by hand); another seed
// gives other trials; bad inputs are refused.
#include "solver/simulation/gust_monte_carlo.h"

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/simulation/obstacle_clearance.h"
#include "solver/simulation/plant_parameters.h"

namespace dirtrel {
namespace {

constexpr double kMass = 0.5, kSpeed = 12.5 / 3.0;
constexpr int kKnots = 31;

// x' = [vx, vy, ux + wx / m, uy + wy / m].
std::shared_ptr<RobotModel> PlanarBody() {
  auto robot = LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_linear.so");
  ParameterAssignments p = {{"nx", 4}, {"nu", 2}, {"nw", 3}, {"nq", 2}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      p.emplace_back("A[" + std::to_string(i) + "," + std::to_string(j) + "]",
                     j == i + 2 ? 1.0 : 0.0);
    }
    for (int j = 0; j < 2; ++j) {
      p.emplace_back("B[" + std::to_string(i) + "," + std::to_string(j) + "]",
                     i == j + 2 ? 1.0 : 0.0);
    }
    for (int j = 0; j < 3; ++j) {
      p.emplace_back("G[" + std::to_string(i) + "," + std::to_string(j) + "]",
                     i == j + 2 ? 1.0 / kMass : 0.0);
    }
  }
  ApplyParameters(robot.get(), p, "test");
  return robot;
}

// Straight along x = 0 from y = -1.5 at constant speed over 3 s, with a PD tracking gain.
Solution StraightPlan() {
  Solution s;
  s.robot = "linear";
  s.N = kKnots;
  s.nx = 4;
  s.nu = 2;
  s.nw = 3;
  s.h = 3.0 / (kKnots - 1);
  s.x = Eigen::MatrixXd::Zero(kKnots, 4);
  for (int i = 0; i < kKnots; ++i) {
    s.t.push_back(i * s.h);
    s.x(i, 1) = -1.5 + kSpeed * s.t.back();
    s.x(i, 3) = kSpeed;
  }
  s.u = Eigen::MatrixXd::Zero(kKnots - 1, 2);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 4);
  K << 4, 0, 4, 0,  //
      0, 4, 0, 4;
  s.K.assign(kKnots - 1, K);
  return s;
}

// A tree 0.05 m to the +x side of the path at y = 4.75: a gust towards +x of a few tenths of a
// newton pushes the body in, one towards -x does not.
std::vector<CircleObstacle> Tree() {
  CircleObstacle o;
  o.cx = 0.55;
  o.cy = 4.75;
  o.radius = 0.5;
  return {o};
}

struct Fixture {
  std::shared_ptr<RobotModel> plant = PlanarBody();
  ClosedLoopSimulator simulator{StraightPlan(), ClosedLoopOptions()};
  std::vector<GustMonteCarloPlan> Plans(int copies = 1) const {
    std::vector<GustMonteCarloPlan> plans;
    for (int k = 0; k < copies; ++k) {
      plans.push_back({"plan" + std::to_string(k), &simulator, plant.get()});
    }
    return plans;
  }
};

GustMonteCarloSpec Spec(int threads, std::uint64_t seed = 7) {
  GustMonteCarloSpec spec;
  spec.amplitudes = {0.2, 0.6};
  spec.trials = 40;
  spec.threads = threads;
  spec.seed = seed;
  spec.kept_paths = 2;
  return spec;
}

TEST(GustMonteCarlo, CountsDoNotDependOnTheThreadCount) {
  const Fixture f;
  const GustMonteCarloResult one = RunGustMonteCarlo(f.Plans(), Tree(), Spec(1));
  ASSERT_EQ(one.cells.size(), 2u);
  // The case must be able to tell: at 0.6 N some trials collide and some do not.
  const GustMonteCarloCell& strong = one.Cell(1, 0);
  EXPECT_GT(strong.collisions, 0) << strong.MinClearance() << " " << strong.MedianClearance();
  EXPECT_LT(strong.collisions, 40);
  // Stronger gusts of the same shapes: at least as many collisions, smaller clearances.
  EXPECT_LE(one.Cell(0, 0).collisions, strong.collisions);
  EXPECT_GT(one.Cell(0, 0).MinClearance(), strong.MinClearance());
  for (int threads : {2, 3}) {
    const GustMonteCarloResult many = RunGustMonteCarlo(f.Plans(), Tree(), Spec(threads));
    ASSERT_EQ(many.cells.size(), one.cells.size());
    for (size_t c = 0; c < one.cells.size(); ++c) {
      EXPECT_EQ(many.cells[c].collisions, one.cells[c].collisions) << threads << " threads";
      EXPECT_EQ(many.cells[c].collided, one.cells[c].collided);
      // Bit for bit: every trial is the same computation on whichever thread runs it.
      EXPECT_EQ(many.cells[c].clearance, one.cells[c].clearance);
      ASSERT_EQ(many.cells[c].paths.size(), 2u);
      EXPECT_EQ(many.cells[c].paths[1].x, one.cells[c].paths[1].x);
    }
  }
}

TEST(GustMonteCarlo, TrialKIsTheGeneratorsTrialKForEveryPlan) {
  const Fixture f;
  const GustMonteCarloSpec spec = Spec(2);
  const GustMonteCarloResult r = RunGustMonteCarlo(f.Plans(2), Tree(), spec);
  const GustGenerator gusts(spec.seed, spec.gusts);
  for (int k : {0, 13, 39}) {
    const ClosedLoopTrajectory run =
        f.simulator.Simulate(*f.plant, gusts.Trial(k, QuadrotorGustAmplitudes(0.6, 0.05)));
    const ObstacleClearance c = PathClearance(Tree(), run, spec.tolerance);
    EXPECT_EQ(r.Cell(1, 0).clearance[k], c.clearance) << "trial " << k;
    EXPECT_EQ(r.Cell(1, 0).collided[k], c.collides);
    // The second plan (the same plan under another label) flew the same gust.
    EXPECT_EQ(r.Cell(1, 1).clearance[k], c.clearance);
  }
  // A 0.6 N gust on 0.5 kg moves the body by centimetres: the clearances are not all the
  // nominal 0.05 m.
  EXPECT_NE(r.Cell(1, 0).MinClearance(), r.Cell(1, 0).MedianClearance());
}

TEST(GustMonteCarlo, TheSameSeedRepeatsAndAnotherSeedDrawsOtherGusts) {
  const Fixture f;
  const GustMonteCarloResult a = RunGustMonteCarlo(f.Plans(), Tree(), Spec(2, 7));
  const GustMonteCarloResult b = RunGustMonteCarlo(f.Plans(), Tree(), Spec(1, 7));
  const GustMonteCarloResult c = RunGustMonteCarlo(f.Plans(), Tree(), Spec(2, 8));
  EXPECT_EQ(a.Cell(1, 0).clearance, b.Cell(1, 0).clearance);
  EXPECT_NE(a.Cell(1, 0).clearance, c.Cell(1, 0).clearance);
}

TEST(GustMonteCarlo, StatisticsOfTheClearances) {
  GustMonteCarloCell cell;
  cell.clearance = {0.3, -0.1, 0.2, 0.5};
  EXPECT_DOUBLE_EQ(cell.MinClearance(), -0.1);
  EXPECT_DOUBLE_EQ(cell.MedianClearance(), 0.25);  // mean of the middle two, 0.2 and 0.3
  EXPECT_DOUBLE_EQ(cell.MeanClearance(), 0.225);
  cell.clearance.push_back(1.0);
  EXPECT_DOUBLE_EQ(cell.MedianClearance(), 0.3);
}

TEST(GustMonteCarlo, BadInputsAreRefused) {
  const Fixture f;
  EXPECT_THROW(RunGustMonteCarlo(f.Plans(), {}, Spec(1)), InputError);  // no obstacles
  EXPECT_THROW(RunGustMonteCarlo({}, Tree(), Spec(1)), InputError);     // no plans
  for (double a : {0.0, -0.1}) {
    GustMonteCarloSpec spec = Spec(1);
    spec.amplitudes = {0.1, a};
    EXPECT_THROW(RunGustMonteCarlo(f.Plans(), Tree(), spec), InputError) << a;
  }
  GustMonteCarloSpec spec = Spec(1);
  spec.trials = 0;
  EXPECT_THROW(RunGustMonteCarlo(f.Plans(), Tree(), spec), InputError);
  // A robot whose disturbance is not a 3-channel force.
  auto pendulum = LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so");
  std::vector<GustMonteCarloPlan> plans = f.Plans();
  plans[0].plant = pendulum.get();
  try {
    RunGustMonteCarlo(plans, Tree(), Spec(1));
    ADD_FAILURE() << "no error for a robot with nw = 1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 channels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dirtrel
