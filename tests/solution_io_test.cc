// Tests of the result writers: solution.json (round trip, key contract, error messages), the
// atomic file write, trajectory.csv and the gnuplot plot.
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/gnuplot.h"
#include "solver/io/json_writer.h"
#include "solver/io/plot.h"
#include "solver/io/solution_json.h"
#include "solver/io/trajectory_csv.h"
#include "solver/solution.h"
#include "tests/support/input_error.h"

namespace dirtrel {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Equal bit for bit, or both NaN (any NaN: JSON null carries no payload).
bool Same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  std::uint64_t ba, bb;
  std::memcpy(&ba, &a, sizeof(a));
  std::memcpy(&bb, &b, sizeof(b));
  return ba == bb;
}

#define EXPECT_SAME(a, b) EXPECT_PRED2(Same, a, b)

void ExpectSameMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      EXPECT_PRED2(Same, a(r, c), b(r, c)) << "at (" << r << ", " << c << ")";
    }
  }
}

void ExpectSameMatrices(const std::vector<Eigen::MatrixXd>& a,
                        const std::vector<Eigen::MatrixXd>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ExpectSameMatrix(a[i], b[i], what + "[" + std::to_string(i) + "]");
  }
}

// nx = 2, nu = 1, nw = 1, N = 3, with values that do not survive a sloppy number format.
Solution MakeSolution() {
  Solution s;
  s.robot = "pendulum";
  s.method = "dirtrel";
  s.integrator = "rk4";
  s.N = 3;
  s.nx = 2;
  s.nu = 1;
  s.nw = 1;
  s.h = 0.1;
  s.t = {0.0, 0.1, 0.2};
  s.x.resize(3, 2);
  s.x << 0.0, 1.0 / 3.0, 1e-300, -2.5e17, 3.141592653589793, -0.0;
  s.u.resize(2, 1);
  s.u << 2.0 / 3.0, -1e-17;
  for (int i = 0; i < 2; ++i) {
    Eigen::MatrixXd k(1, 2);
    k << 1.5 + i, -0.7 / (i + 3);
    s.K.push_back(k);
  }
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd p(2, 2);
    p << 10.0 + i / 7.0, 0.2, 0.2, 5.0e-5 * (i + 1);
    s.P.push_back(p);
    s.E.push_back(p * 1e-3 + Eigen::MatrixXd::Identity(2, 2) * std::sqrt(2.0) * i);
  }
  s.cost_total = 12.345678901234567;
  s.cost_nominal = 11.1;
  s.cost_robust = kNaN;
  s.cost_robust_algorithm1 = 1.2345e-10;
  s.max_defect = 3.3e-9;
  s.max_violation = 4.4e-8;
  s.converged = true;
  s.status = "converged";
  s.outer_iterations = 7;
  s.inner_iterations = 123;
  s.solve_seconds = 0.5678;
  s.dirtrel_seconds = 0.25;
  s.warm_start_outer_iterations = 6;
  s.warm_start_inner_iterations = 77;
  s.warm_start_seconds = 1.0 / 7.0;
  s.warm_start_converged = true;
  s.parameters = {{"m", 1.0}, {"l", 0.5}, {"b", 0.1}, {"g", 9.81}};  // not alphabetical
  s.state_names = {"theta", "theta_dot"};
  s.input_names = {"tau"};
  s.disturbance_names = {"d \"quoted\" \\ and\ttab"};
  s.D = Eigen::MatrixXd::Constant(1, 1, 0.04);
  s.E1 = Eigen::MatrixXd::Zero(2, 2);
  s.Q = Eigen::MatrixXd::Identity(2, 2) * 10.0;
  s.R = Eigen::MatrixXd::Constant(1, 1, 0.1);
  s.QN = Eigen::MatrixXd::Identity(2, 2) * 100.0;
  s.Ql = s.Q;
  s.Rl = s.R;
  // QNl left empty: written as [].
  s.robust_rule = "support";
  s.inner_solver = "auto";
  s.inner_solver_stages = {"ceres", "projected"};
  s.formulation = "reduced";
  s.formulation_requested = "auto";
  s.nlp_solver = "interior_point";
  s.nlp_solver_stages = {"interior_point", "augmented_lagrangian"};
  for (int i = 0; i < 2; ++i) {
    OuterIterationRecord r;
    r.iteration = i;
    r.phase = i == 0 ? "feasibility" : "optimality";
    r.cost = 100.0 / (i + 3);
    r.max_violation = i == 0 ? 0.5 : 1e-7;
    r.rho = 10.0 * (i + 1);
    r.inner_iterations = 20 + i;
    r.step_norm = 0.1 * (i + 1);
    r.seconds = 0.01 * (i + 1);
    r.worst = "dynamics defect, interval " + std::to_string(3 + i);
    s.history.push_back(r);
  }
  return s;
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteAll(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A fresh directory per test, removed afterwards.
class SolutionIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "dirtrel-io-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << std::strerror(errno);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string File(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(SolutionIoTest, RoundTripKeepsEveryFieldExactly) {
  const Solution s = MakeSolution();
  const std::string path = File("solution.json");
  WriteSolutionJson(s, path);
  const Solution r = ReadSolutionJson(path);

  EXPECT_EQ(r.robot, s.robot);
  EXPECT_EQ(r.method, s.method);
  EXPECT_EQ(r.integrator, s.integrator);
  EXPECT_EQ(r.N, s.N);
  EXPECT_EQ(r.nx, s.nx);
  EXPECT_EQ(r.nu, s.nu);
  EXPECT_EQ(r.nw, s.nw);
  EXPECT_SAME(r.h, s.h);
  ASSERT_EQ(r.t.size(), s.t.size());
  for (size_t i = 0; i < s.t.size(); ++i) EXPECT_SAME(r.t[i], s.t[i]);
  ExpectSameMatrix(r.x, s.x, "x");
  EXPECT_TRUE(std::signbit(r.x(2, 1))) << "-0.0 must stay negative zero";
  ExpectSameMatrix(r.u, s.u, "u");
  ExpectSameMatrices(r.K, s.K, "K");
  ExpectSameMatrices(r.P, s.P, "P");
  ExpectSameMatrices(r.E, s.E, "E");
  EXPECT_SAME(r.cost_total, s.cost_total);
  EXPECT_SAME(r.cost_nominal, s.cost_nominal);
  EXPECT_TRUE(std::isnan(r.cost_robust));
  EXPECT_SAME(r.cost_robust_algorithm1, s.cost_robust_algorithm1);
  EXPECT_SAME(r.max_defect, s.max_defect);
  EXPECT_SAME(r.max_violation, s.max_violation);
  EXPECT_EQ(r.converged, s.converged);
  EXPECT_EQ(r.status, s.status);
  EXPECT_EQ(r.outer_iterations, s.outer_iterations);
  EXPECT_EQ(r.inner_iterations, s.inner_iterations);
  EXPECT_SAME(r.solve_seconds, s.solve_seconds);
  EXPECT_SAME(r.dirtrel_seconds, s.dirtrel_seconds);
  EXPECT_EQ(r.warm_start_outer_iterations, s.warm_start_outer_iterations);
  EXPECT_EQ(r.warm_start_inner_iterations, s.warm_start_inner_iterations);
  EXPECT_SAME(r.warm_start_seconds, s.warm_start_seconds);
  EXPECT_EQ(r.warm_start_converged, s.warm_start_converged);
  ASSERT_EQ(r.parameters.size(), s.parameters.size());
  for (size_t i = 0; i < s.parameters.size(); ++i) {
    EXPECT_EQ(r.parameters[i].first, s.parameters[i].first) << "order must be kept";
    EXPECT_SAME(r.parameters[i].second, s.parameters[i].second);
  }
  EXPECT_EQ(r.state_names, s.state_names);
  EXPECT_EQ(r.input_names, s.input_names);
  EXPECT_EQ(r.disturbance_names, s.disturbance_names);
  ExpectSameMatrix(r.D, s.D, "D");
  ExpectSameMatrix(r.E1, s.E1, "E1");
  ExpectSameMatrix(r.Q, s.Q, "Q");
  ExpectSameMatrix(r.R, s.R, "R");
  ExpectSameMatrix(r.QN, s.QN, "QN");
  ExpectSameMatrix(r.Ql, s.Ql, "Ql");
  ExpectSameMatrix(r.Rl, s.Rl, "Rl");
  ExpectSameMatrix(r.QNl, s.QNl, "QNl");
  EXPECT_EQ(r.robust_rule, s.robust_rule);
  EXPECT_EQ(r.inner_solver, s.inner_solver);
  EXPECT_EQ(r.inner_solver_stages, s.inner_solver_stages);
  EXPECT_EQ(r.formulation, s.formulation);
  EXPECT_EQ(r.formulation_requested, s.formulation_requested);
  EXPECT_EQ(r.nlp_solver, s.nlp_solver);
  EXPECT_EQ(r.nlp_solver_stages, s.nlp_solver_stages);
  ASSERT_EQ(r.history.size(), s.history.size());
  for (size_t i = 0; i < s.history.size(); ++i) {
    SCOPED_TRACE("history[" + std::to_string(i) + "]");
    EXPECT_EQ(r.history[i].iteration, s.history[i].iteration);
    EXPECT_EQ(r.history[i].phase, s.history[i].phase);
    EXPECT_SAME(r.history[i].cost, s.history[i].cost);
    EXPECT_SAME(r.history[i].max_violation, s.history[i].max_violation);
    EXPECT_SAME(r.history[i].rho, s.history[i].rho);
    EXPECT_EQ(r.history[i].inner_iterations, s.history[i].inner_iterations);
    EXPECT_SAME(r.history[i].step_norm, s.history[i].step_norm);
    EXPECT_SAME(r.history[i].seconds, s.history[i].seconds);
    EXPECT_EQ(r.history[i].worst, s.history[i].worst);
  }
}

TEST_F(SolutionIoTest, ExtremeNumbersRoundTrip) {
  Solution s = MakeSolution();
  s.x << std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
      std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::epsilon(), 0.1 + 0.2,
      -123456789.123456789;
  s.cost_total = std::numeric_limits<double>::infinity();  // JSON has no inf: null -> NaN
  const std::string path = File("solution.json");
  WriteSolutionJson(s, path);
  const Solution r = ReadSolutionJson(path);
  ExpectSameMatrix(r.x, s.x, "x");
  EXPECT_TRUE(std::isnan(r.cost_total));
}

TEST_F(SolutionIoTest, JsonHasExactlyTheContractKeys) {
  const Solution s = MakeSolution();
  const std::string json = SolutionToJson(s);
  EXPECT_EQ(json.rfind("{\n  \"format\": \"dirtrel.solution/1\",", 0), 0u)
      << "format must come first:\n"
      << json.substr(0, 80);

  const YAML::Node root = YAML::Load(json);
  ASSERT_TRUE(root.IsMap());
  std::set<std::string> keys;
  for (const auto& entry : root) keys.insert(entry.first.as<std::string>());
  const std::set<std::string> expected = {"format",
                                          "robot",
                                          "method",
                                          "integrator",
                                          "N",
                                          "nx",
                                          "nu",
                                          "nw",
                                          "h",
                                          "t",
                                          "x",
                                          "u",
                                          "K",
                                          "P",
                                          "E",
                                          "cost",
                                          "max_defect",
                                          "max_violation",
                                          "converged",
                                          "status",
                                          "outer_iterations",
                                          "inner_iterations",
                                          "solve_seconds",
                                          "dirtrel_seconds",
                                          "warm_start",
                                          "parameters",
                                          "state_names",
                                          "input_names",
                                          "disturbance_names",
                                          "D",
                                          "E1",
                                          "Q",
                                          "R",
                                          "QN",
                                          "Ql",
                                          "Rl",
                                          "QNl",
                                          "robust_rule",
                                          "inner_solver",
                                          "inner_solver_stages",
                                          "formulation",
                                          "nlp_solver",
                                          "nlp_solver_stages",
                                          "formulation_requested",
                                          "kkt",
                                          "failed_evaluations",
                                          "history"};
  EXPECT_EQ(keys, expected);

  std::set<std::string> cost_keys;
  for (const auto& entry : root["cost"]) cost_keys.insert(entry.first.as<std::string>());
  EXPECT_EQ(cost_keys, (std::set<std::string>{"total", "nominal", "robust", "robust_algorithm1"}));
  EXPECT_TRUE(root["cost"]["robust"].IsNull()) << "NaN is written as null";

  std::set<std::string> history_keys;
  for (const auto& entry : root["history"][0]) {
    history_keys.insert(entry.first.as<std::string>());
  }
  EXPECT_EQ(history_keys,
            (std::set<std::string>{"iteration", "phase", "cost", "max_violation", "rho",
                                   "inner_iterations", "step_norm", "seconds",
                                   "worst_constraint", "failed_evaluations", "stationarity"}));

  // Shapes as documented: K is (N-1) x nu x nx, P is N x nx x nx; an empty matrix is [].
  EXPECT_EQ(root["K"].size(), 2u);
  EXPECT_EQ(root["K"][0].size(), 1u);
  EXPECT_EQ(root["K"][0][0].size(), 2u);
  EXPECT_EQ(root["P"].size(), 3u);
  EXPECT_EQ(root["x"][1][0].as<double>(), 1e-300);
  EXPECT_TRUE(root["QNl"].IsSequence());
  EXPECT_EQ(root["QNl"].size(), 0u);
}

TEST_F(SolutionIoTest, EIsWrittenOnlyWhenPresent) {
  Solution s = MakeSolution();
  s.E.clear();
  const YAML::Node root = YAML::Load(SolutionToJson(s));
  EXPECT_FALSE(root["E"].IsDefined());
  const std::string path = File("solution.json");
  WriteSolutionJson(s, path);
  EXPECT_TRUE(ReadSolutionJson(path).E.empty());
}

TEST_F(SolutionIoTest, MissingFieldIsNamed) {
  std::string json = SolutionToJson(MakeSolution());
  const std::string line = "\n  \"max_defect\": ";
  const size_t begin = json.find(line);
  ASSERT_NE(begin, std::string::npos);
  json.erase(begin, json.find('\n', begin + 1) - begin);  // drop the whole line
  const std::string path = File("missing.json");
  WriteAll(path, json);
  try {
    ReadSolutionJson(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": field 'max_defect': missing"), std::string::npos)
        << e.what();
  }
}

TEST_F(SolutionIoTest, IllShapedFieldIsNamed) {
  Solution s = MakeSolution();
  s.P.pop_back();  // N - 1 matrices instead of N
  const std::string path = File("shape.json");
  WriteSolutionJson(s, path);
  try {
    ReadSolutionJson(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'P': expected 3 matrices (N), found 2"),
              std::string::npos)
        << e.what();
  }

  s = MakeSolution();
  s.history[1].rho = 1.0;
  std::string json = SolutionToJson(s);
  const size_t rho = json.rfind("\"rho\": 1");
  ASSERT_NE(rho, std::string::npos);
  json.replace(rho, 8, "\"rho\": \"fast\"");
  WriteAll(path, json);
  try {
    ReadSolutionJson(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'history[1].rho': expected a number"),
              std::string::npos)
        << e.what();
  }
}

// The message of the InputError that parsing `json` throws ("" and a failure if none).
std::string ParseErrorOf(const std::string& json) {
  return testing_support::InputErrorOf([&] { ParseSolutionJson(json, "s.json"); });
}

// `json` with the first `from` replaced by `to`.
std::string Replaced(std::string json, const std::string& from, const std::string& to) {
  const size_t at = json.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) json.replace(at, from.size(), to);
  return json;
}

TEST_F(SolutionIoTest, DerivativeCheckRoundTripsAndIsWrittenOnlyAfterAStall) {
  Solution s = MakeSolution();
  EXPECT_EQ(SolutionToJson(s).find("derivative_check"), std::string::npos);
  s.derivative_check.ran = true;
  s.derivative_check.knots = {0, 5, 19};
  s.derivative_check.agree = false;
  s.derivative_check.worst_knot = 5;
  s.derivative_check.worst = "d f[velocity] / d u[force]: analytic -1 vs numeric 1 at x = [0, 0]";
  s.derivative_check.worst_ratio = 2e6;
  const Solution r = ParseSolutionJson(SolutionToJson(s), "s.json");
  EXPECT_TRUE(r.derivative_check.ran);
  EXPECT_EQ(r.derivative_check.knots, s.derivative_check.knots);
  EXPECT_FALSE(r.derivative_check.agree);
  EXPECT_EQ(r.derivative_check.worst_knot, 5);
  EXPECT_EQ(r.derivative_check.worst, s.derivative_check.worst);
  EXPECT_SAME(r.derivative_check.worst_ratio, s.derivative_check.worst_ratio);
}

// yaml-cpp reads the JSON, and an alias would stand for a whole matrix in a few bytes
// ("P": [*p, *p, ...]), so the 64 MiB file limit would no longer bound what is built. JSON has
// no anchors, aliases or tags; outside a string each is refused. Inside a string it is text.
TEST_F(SolutionIoTest, YamlAnchorsAliasesAndTagsAreNotJson) {
  const std::string json = SolutionToJson(MakeSolution());
  const std::string anchored = Replaced(json, "\"P\": [", "\"P\": &p [");
  EXPECT_EQ(ParseErrorOf(anchored).rfind("s.json: not valid JSON: '&' at byte ", 0), 0u)
      << ParseErrorOf(anchored);
  EXPECT_NE(ParseErrorOf(Replaced(json, "\"E\": [", "\"E\": *p, \"E2\": [")).find("'*'"),
            std::string::npos);
  EXPECT_NE(ParseErrorOf(Replaced(json, "\"h\": ", "\"h\": !!float ")).find("'!'"),
            std::string::npos);
  Solution s = MakeSolution();
  s.status = "a *b &c !d \\\" *e";  // escaped quote and backslash inside the string
  EXPECT_EQ(ParseSolutionJson(SolutionToJson(s), "s.json").status, s.status);
}

TEST_F(SolutionIoTest, SizesBeyondTheInputLimitsAreRefusedBeforeReading) {
  const std::string json = SolutionToJson(MakeSolution());
  EXPECT_NE(ParseErrorOf(Replaced(json, "\"N\": 3", "\"N\": 10001"))
                .find("field 'N': 10001 is more than the 10000 knots a solution may have"),
            std::string::npos);
  EXPECT_NE(ParseErrorOf(Replaced(json, "\"nx\": 2", "\"nx\": 201"))
                .find("field 'nx': 201 is more than the 200 states"),
            std::string::npos);
}

TEST_F(SolutionIoTest, TruncatedFileIsNotValidJson) {
  const std::string json = SolutionToJson(MakeSolution());
  const std::string path = File("truncated.json");
  WriteAll(path, json.substr(0, json.size() / 2));
  try {
    ReadSolutionJson(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not valid JSON"), std::string::npos) << e.what();
  }
}

TEST_F(SolutionIoTest, MissingFileSaysCannotRead) {
  const std::string path = File("nope.json");
  try {
    ReadSolutionJson(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot read"), std::string::npos) << e.what();
  }
}

TEST_F(SolutionIoTest, AtomicWriteReplacesAndLeavesNoTemporaries) {
  const std::string path = File("out.txt");
  WriteAll(path, "old contents that are longer than the new ones\n");
  WriteFileAtomically(path, "new\n");
  EXPECT_EQ(ReadAll(path), "new\n");
  WriteFileAtomically(path, "");
  EXPECT_EQ(ReadAll(path), "");
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
        << "left behind: " << entry.path();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(SolutionIoTest, AtomicWriteIntoMissingDirectoryNamesThePath) {
  const std::string path = File("no/such/dir/solution.json");
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_THROW(WriteSolutionJson(MakeSolution(), path), InputError);
}

TEST_F(SolutionIoTest, EnsureDirectoryCreatesParentsAndRejectsFiles) {
  const std::string nested = File("a/b/c");
  EnsureDirectory(nested);
  EXPECT_TRUE(fs::is_directory(nested));
  EnsureDirectory(nested);  // idempotent
  const std::string file = File("plain");
  WriteAll(file, "x");
  try {
    EnsureDirectory(file + "/sub");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file + "/sub"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EnsureDirectory(file), InputError);
}

TEST(JsonWriterTest, EscapesAndNests) {
  EXPECT_EQ(JsonWriter::Quote("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  EXPECT_EQ(JsonWriter::FormatNumber(0.1), "0.10000000000000001");
  EXPECT_EQ(JsonWriter::FormatNumber(-2.5e17), "-2.5e+17");
  EXPECT_EQ(JsonWriter::FormatNumber(kNaN), "null");
  JsonWriter w;
  w.BeginObject();
  w.Key("a").BeginArray(JsonWriter::Layout::kInline).Int(1).Bool(false).Null().EndArray();
  w.Key("b").BeginObject().EndObject();
  w.EndObject();
  EXPECT_EQ(w.str(), "{\n  \"a\": [1, false, null],\n  \"b\": {}\n}\n");
  const YAML::Node back = YAML::Load(w.str());
  EXPECT_EQ(back["a"][0].as<int>(), 1);
  EXPECT_TRUE(back["a"][2].IsNull());

  JsonWriter bad;
  bad.BeginObject();
  EXPECT_THROW(bad.Int(1), std::logic_error);  // a value without a key
  EXPECT_THROW(bad.str(), std::logic_error);   // still open
}

TEST_F(SolutionIoTest, CsvHasHeaderOneRowPerKnotAndEmptyLastInputs) {
  const Solution s = MakeSolution();
  const std::string path = File("trajectory.csv");
  WriteTrajectoryCsv(s, path);
  const std::vector<std::string> lines = Lines(ReadAll(path));
  ASSERT_EQ(lines.size(), 1u + s.N);
  EXPECT_EQ(lines[0], "t,theta,theta_dot,tau");
  EXPECT_EQ(lines[1], "0,0,0.3333333333,0.6666666667");
  EXPECT_EQ(lines[2], "0.1,1e-300,-2.5e+17,-1e-17");
  EXPECT_EQ(lines[3], "0.2,3.141592654,-0,");  // the last knot has no input
}

TEST_F(SolutionIoTest, PlotWritesAPng) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  Solution s = MakeSolution();
  s.x << 0.0, 0.0, 1.0, 2.0, 3.0, 0.5;
  PlotOptions options;
  options.u_lower = Eigen::VectorXd::Constant(1, -3.0);
  options.u_upper = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  const std::string path = File("trajectory.png");
  std::string message;
  ASSERT_TRUE(PlotTrajectory(s, path, &message, options)) << message;
  const std::string png = ReadAll(path);
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "only the PNG, no temporaries";
}

TEST_F(SolutionIoTest, PlotWithoutGnuplotFailsGently) {
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path != nullptr ? old_path : "";
  ::setenv("PATH", dir_.c_str(), 1);  // an empty directory: no gnuplot on the PATH
  std::string message;
  const bool ok = PlotTrajectory(MakeSolution(), File("trajectory.png"), &message);
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("install gnuplot-nox (scripts/setup.sh) to get plots"), std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(File("trajectory.png")));
}

TEST_F(SolutionIoTest, GnuplotScriptErrorIsReported) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  std::string message;
  EXPECT_FALSE(RenderGnuplotPng("this is not gnuplot\n", {}, File("bad.png"), &message));
  EXPECT_NE(message.find("gnuplot failed"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(File("bad.png")));
}

}  // namespace
}  // namespace dirtrel
