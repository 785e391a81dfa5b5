// Every robot plugin, present and future, through the same derivative check
// (dirtrel/plugin_check.h): the plugins are found in DIRTREL_PLUGIN_DIR when the test
// runs, so a robot added to robots/ is checked without new test code. Also: the check catches
// the deliberately wrong test plugin and corrupted derivatives of each kind, and the linear
// plugin at quadrotor size (nx = 12, nu = 4, nw = 3) reports the matrices it was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/plugin_check.h"
#include "plugins/loader.h"
#include "tests/support/forwarding_robot.h"

namespace dirtrel {
namespace {

constexpr int kSamples = 25;
constexpr unsigned kSeed = 20240611;

// Every dirtrel_robot_*.so in `dir`, sorted.
std::vector<std::string> PluginFilesIn(const std::string& dir) {
  namespace fs = boost::filesystem;
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir), end; it != end; ++it) {
    const std::string name = it->path().filename().string();
    if (name.rfind("dirtrel_robot_", 0) == 0 && it->path().extension() == ".so") {
      files.push_back(it->path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(PluginDerivativesTest, FindsTheShippedRobots) {
  std::vector<std::string> names;
  for (const auto& file : PluginFilesIn(DIRTREL_PLUGIN_DIR)) {
    names.push_back(LoadRobotFromFile(file)->Name());
  }
  for (const char* robot : {"pendulum", "cartpole", "linear"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), robot), names.end())
        << "robot '" << robot << "' not found in " << DIRTREL_PLUGIN_DIR;
  }
}

// The test that every robot plugin must pass.
TEST(PluginDerivativesTest, EveryPluginPassesTheDerivativeCheck) {
  const std::vector<std::string> files = PluginFilesIn(DIRTREL_PLUGIN_DIR);
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    std::shared_ptr<RobotModel> robot;
    try {
      robot = LoadRobotFromFile(file);
    } catch (const PluginError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const auto outputs = RobotOutputsOf(robot);
    const PluginCheckReport report = CheckPluginDerivatives(*robot, outputs.get(), kSamples, kSeed);
    EXPECT_TRUE(report.ok()) << report.Summary();
    EXPECT_EQ(report.points, 2 * kSamples);
    EXPECT_EQ(report.outputs, outputs ? static_cast<int>(outputs->Outputs().size()) : 0);
  }
}

// Outputs are optional (dirtrel/robot_outputs.h): the SDK's pendulum and the urdf plugin export
// them; the linear plugin, written by hand with DIRTREL_EXPORT_ROBOT only as every plugin was
// before outputs existed, still loads and has none.
TEST(PluginDerivativesTest, OutputsAreOptional) {
  const std::string dir = DIRTREL_PLUGIN_DIR;
  const auto pendulum = RobotOutputsOf(LoadRobotFromFile(dir + "/dirtrel_robot_pendulum.so"));
  ASSERT_NE(pendulum, nullptr);
  ASSERT_EQ(pendulum->Outputs().size(), 2u);
  EXPECT_EQ(pendulum->Outputs()[0].name, "bob.position");
  // theta = pi/2 (horizontal), thetadot = 2: bob at (lc, 0), moving at lc * 2 straight up.
  const double x[2] = {std::acos(-1.0) / 2, 2.0};
  double y[2], v[2];
  ASSERT_TRUE(pendulum->Output(0, x, y));
  ASSERT_TRUE(pendulum->Output(1, x, v));
  // lc = 0.5; cos(pi/2) is 6e-17, not 0: 1e-15 absolute.
  EXPECT_NEAR(y[0], 0.5, 1e-15);
  EXPECT_NEAR(y[1], 0.0, 1e-15);
  EXPECT_NEAR(v[0], 0.0, 1e-15);
  EXPECT_NEAR(v[1], 1.0, 1e-15);
  EXPECT_FALSE(pendulum->Output(2, x, y)) << "no output 2";
  const auto linear = LoadRobotFromFile(dir + "/dirtrel_robot_linear.so");
  EXPECT_EQ(RobotOutputsOf(linear), nullptr);
  EXPECT_EQ(CheckPluginDerivatives(*linear, nullptr, 2, kSeed).outputs, 0);
}

TEST(PluginDerivativesTest, CatchesTheWrongOutputDerivativePlugin) {
  const auto robot = LoadRobotFromFile(std::string(DIRTREL_TEST_PLUGIN_DIR) +
                                       "/dirtrel_robot_wrong_output_derivative.so");
  const auto outputs = RobotOutputsOf(robot);
  ASSERT_NE(outputs, nullptr);
  const PluginCheckReport report = CheckPluginDerivatives(*robot, outputs.get(), kSamples, kSeed);
  EXPECT_FALSE(report.ok()) << "d tip[1] / d velocity is off by 0.5 and went unnoticed";
  EXPECT_FALSE(report.output_jacobian_ok());
  // The error is exactly 0.5 against a true derivative |position| <= 1.5: relative to
  // max(1, |position|), between 0.5 / 1.5 and 0.5 (plus rounding of the differences).
  EXPECT_GT(report.max_output_jacobian_error, 0.3);
  EXPECT_LT(report.max_output_jacobian_error, 0.51);
  // The added term is linear: the output Hessian and the dynamics are right.
  EXPECT_TRUE(report.output_hessian_ok()) << report.Summary();
  EXPECT_TRUE(report.jacobian_ok() && report.hessian_ok()) << report.Summary();
  EXPECT_NE(report.worst.find("d tip[1] / d x[velocity]: analytic"), std::string::npos)
      << report.worst;
  // Without the outputs the same plugin passes: the dynamics are right.
  EXPECT_TRUE(CheckPluginDerivatives(*robot, kSamples, kSeed).ok());
}

TEST(PluginDerivativesTest, CatchesTheWrongDerivativePlugin) {
  const auto robot = LoadRobotFromFile(std::string(DIRTREL_TEST_PLUGIN_DIR) +
                                       "/dirtrel_robot_wrong_derivative.so");
  ASSERT_EQ(robot->Name(), "wrong_derivative");
  const PluginCheckReport report = CheckPluginDerivatives(*robot, kSamples, kSeed);
  EXPECT_FALSE(report.ok()) << "d f_1 / d u is off by 0.5 and went unnoticed";
  EXPECT_FALSE(report.jacobian_ok());
  // The plugin's error is exactly 0.5 relative to max(1, |1 + position^2 / 10|) <= 1.225.
  EXPECT_GT(report.max_jacobian_error, 0.4);
  EXPECT_LT(report.max_jacobian_error, 0.51);
  // Only the Jacobian is wrong: its error is a constant offset, which differences cancel.
  EXPECT_TRUE(report.hessian_ok()) << report.Summary();
  EXPECT_TRUE(report.symmetry_ok()) << report.Summary();
  EXPECT_TRUE(report.consistency_ok()) << report.Summary();
  EXPECT_TRUE(report.problems.empty()) << report.Summary();
  EXPECT_NE(report.worst.find("d f[velocity] / d u[force]: analytic"), std::string::npos)
      << report.worst;
}

// Forwards to a robot and corrupts one thing: the checker must catch each kind of mistake.
class CorruptedRobot : public testing::ForwardingRobot {
 public:
  enum Kind {
    kNone,
    kJacobianEntry,   // d f_i / d z_j of Jacobian() (and of Hessian()) += delta
    kHessianEntry,    // H[i][j][k] and H[i][k][j] += delta (symmetric, but wrong)
    kAsymmetric,      // H[i][j][k] += delta only
    kJacobianValue,   // xdot of Jacobian() += delta
    kStateNames,      // one state name too few
    kConfigurations,  // NumConfigurations() = nx + 1
    kNotFinite,       // Hessian entry NaN
  };
  CorruptedRobot(std::shared_ptr<RobotModel> inner, Kind kind, int i, int j, int k, double delta)
      : ForwardingRobot(std::move(inner)), kind_(kind), i_(i), j_(j), k_(k), delta_(delta) {}

  int NumConfigurations() const override {
    return kind_ == kConfigurations ? NumStates() + 1 : ForwardingRobot::NumConfigurations();
  }
  std::vector<std::string> StateNames() const override {
    auto names = ForwardingRobot::StateNames();
    if (kind_ == kStateNames) names.pop_back();
    return names;
  }
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    if (!ForwardingRobot::Jacobian(x, u, w, xdot, jacobian)) return false;
    if (kind_ == kJacobianEntry) jacobian[i_ * Nz() + j_] += delta_;
    if (kind_ == kJacobianValue) xdot[i_] += delta_;
    return true;
  }
  bool Hessian(const double* x, const double* u, const double* w, double* xdot, double* jacobian,
               double* hessian) const override {
    if (!ForwardingRobot::Hessian(x, u, w, xdot, jacobian, hessian)) return false;
    const int nz = Nz();
    double& hjk = hessian[(i_ * nz + j_) * nz + k_];
    double& hkj = hessian[(i_ * nz + k_) * nz + j_];
    if (kind_ == kJacobianEntry) jacobian[i_ * nz + j_] += delta_;
    if (kind_ == kHessianEntry) {
      hjk += delta_;
      if (j_ != k_) hkj += delta_;
    }
    if (kind_ == kAsymmetric) hjk += delta_;
    if (kind_ == kNotFinite) hjk = std::nan("");
    return true;
  }

 private:
  int Nz() const { return NumStates() + NumInputs() + NumDisturbances(); }
  const Kind kind_;
  const int i_, j_, k_;
  const double delta_;
};

std::shared_ptr<RobotModel> Cartpole() {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_cartpole.so");
}

TEST(PluginDerivativesTest, UncorruptedWrapperPasses) {
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kNone, 0, 0, 0, 0.0);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 5, kSeed);
  EXPECT_TRUE(report.ok()) << report.Summary();
}

TEST(PluginDerivativesTest, CatchesASmallJacobianError) {
  // cartpole z = [x, theta, xdot, thetadot, force, cart_force]: d f[thetadot] / d x[theta].
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kJacobianEntry, 3, 1, 0, 1e-4);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 5, kSeed);
  EXPECT_FALSE(report.jacobian_ok()) << report.Summary();
  EXPECT_NE(report.worst.find("d f[thetadot] / d x[theta]"), std::string::npos) << report.worst;
}

TEST(PluginDerivativesTest, CatchesAHessianError) {
  // A symmetric error in d^2 f[xdot] / d x[theta] d u[force] (indices j = 1, k = 4).
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kHessianEntry, 2, 1, 4, 1e-3);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 5, kSeed);
  EXPECT_FALSE(report.hessian_ok()) << report.Summary();
  EXPECT_TRUE(report.jacobian_ok()) << report.Summary();
  EXPECT_TRUE(report.symmetry_ok()) << report.Summary();
  EXPECT_NE(report.worst.find("f[xdot]"), std::string::npos) << report.worst;
  EXPECT_NE(report.worst.find("x[theta]"), std::string::npos) << report.worst;
  EXPECT_NE(report.worst.find("u[force]"), std::string::npos) << report.worst;
}

TEST(PluginDerivativesTest, CatchesAnAsymmetricHessian) {
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kAsymmetric, 3, 0, 5, 1e-6);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 5, kSeed);
  EXPECT_FALSE(report.symmetry_ok()) << report.Summary();
  EXPECT_NE(report.worst.find("not symmetric"), std::string::npos) << report.worst;
  EXPECT_NE(report.worst.find("w[cart_force]"), std::string::npos) << report.worst;
}

TEST(PluginDerivativesTest, CatchesInconsistentValues) {
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kJacobianValue, 1, 0, 0, 1e-7);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 5, kSeed);
  EXPECT_FALSE(report.consistency_ok()) << report.Summary();
  EXPECT_NE(report.worst.find("xdot f[theta] of Jacobian() vs Dynamics()"), std::string::npos)
      << report.worst;
}

TEST(PluginDerivativesTest, CatchesStructuralMistakes) {
  const CorruptedRobot names(Cartpole(), CorruptedRobot::kStateNames, 0, 0, 0, 0.0);
  PluginCheckReport report = CheckPluginDerivatives(names, 2, kSeed);
  EXPECT_FALSE(report.ok());
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems[0].find("StateNames() has 3 entries but nx = 4"), std::string::npos)
      << report.problems[0];

  const CorruptedRobot nq(Cartpole(), CorruptedRobot::kConfigurations, 0, 0, 0, 0.0);
  report = CheckPluginDerivatives(nq, 2, kSeed);
  EXPECT_FALSE(report.ok());
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems[0].find("NumConfigurations() = 5"), std::string::npos)
      << report.problems[0];
}

TEST(PluginDerivativesTest, CatchesANonFiniteHessian) {
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kNotFinite, 0, 0, 0, 0.0);
  const PluginCheckReport report = CheckPluginDerivatives(robot, 2, kSeed);
  EXPECT_FALSE(report.ok());
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems[0].find("Hessian() returned a non-finite value"), std::string::npos)
      << report.problems[0];
}

TEST(PluginDerivativesTest, SameSeedSamePoints) {
  // A failure must be reproducible: the report (including the worst point) depends on the seed
  // only.
  const CorruptedRobot robot(Cartpole(), CorruptedRobot::kJacobianEntry, 3, 1, 0, 1e-4);
  EXPECT_EQ(CheckPluginDerivatives(robot, 3, 7).worst, CheckPluginDerivatives(robot, 3, 7).worst);
  EXPECT_NE(CheckPluginDerivatives(robot, 3, 7).worst, CheckPluginDerivatives(robot, 3, 8).worst);
}

// The linear plugin at the size of the quadrotor: x' = A x + B u + G w, nx = 12, nu = 4,
// nw = 3, with a few entries set. Its Jacobian must be exactly [A B G].
TEST(PluginDerivativesTest, LinearPluginAtQuadrotorSize) {
  const auto robot =
      LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_linear.so");
  const int nx = 12, nu = 4, nw = 3, nz = nx + nu + nw;
  std::string error;
  ASSERT_TRUE(robot->SetParameter("nx", nx, &error)) << error;
  ASSERT_TRUE(robot->SetParameter("nu", nu, &error)) << error;
  ASSERT_TRUE(robot->SetParameter("nw", nw, &error)) << error;
  ASSERT_EQ(robot->NumStates(), nx);
  ASSERT_EQ(robot->NumInputs(), nu);
  ASSERT_EQ(robot->NumDisturbances(), nw);

  // Expected [A B G]: resizing keeps the default double integrator's entries A[0,1] = 1,
  // B[1,0] = 1, G[1,0] = 1 (linear.cc), then the entries set below.
  std::vector<double> expected(static_cast<size_t>(nx) * nz, 0.0);
  expected[0 * nz + 1] = 1.0;
  expected[1 * nz + nx + 0] = 1.0;
  expected[1 * nz + nx + nu + 0] = 1.0;
  struct Entry {
    const char* name;
    int row, col;  // in [A B G]
    double value;
  };
  const Entry entries[] = {{"A[0,1]", 0, 1, 0.5},
                           {"A[3,9]", 3, 9, -2.25},
                           {"A[11,11]", 11, 11, -0.3},
                           {"A[6,0]", 6, 0, 9.81},
                           {"B[11,3]", 11, nx + 3, 0.75},
                           {"B[8,0]", 8, nx + 0, -1.5},
                           {"G[5,2]", 5, nx + nu + 2, 1.25},
                           {"G[0,0]", 0, nx + nu + 0, 3.0}};
  for (const Entry& e : entries) {
    ASSERT_TRUE(robot->SetParameter(e.name, e.value, &error)) << e.name << ": " << error;
    expected[static_cast<size_t>(e.row) * nz + e.col] = e.value;
  }

  const PluginCheckReport report = CheckPluginDerivatives(*robot, 10, kSeed);
  EXPECT_TRUE(report.ok()) << report.Summary();

  std::vector<double> z(nz), xdot(nx), jacobian(expected.size(), -1.0);
  for (int j = 0; j < nz; ++j) z[j] = 0.1 * j - 0.7;
  ASSERT_TRUE(
      robot->Jacobian(z.data(), z.data() + nx, z.data() + nx + nu, xdot.data(), jacobian.data()));
  for (int i = 0; i < nx; ++i) {
    double value = 0.0;
    for (int j = 0; j < nz; ++j) {
      // The plugin copies the entries: equal exactly.
      EXPECT_EQ(jacobian[static_cast<size_t>(i) * nz + j],
                expected[static_cast<size_t>(i) * nz + j])
          << "d f_" << i << " / d z_" << j;
      value += expected[static_cast<size_t>(i) * nz + j] * z[j];
    }
    // The same 19-term sum of terms below 10 in magnitude, maybe in another order: rounding.
    EXPECT_NEAR(xdot[i], value, 1e-12) << "f_" << i;
  }
}

}  // namespace
}  // namespace dirtrel
