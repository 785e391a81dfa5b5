// Inputs that once gave a silently wrong result or an abrupt end, through the binaries: each
// must now be exit code 2 with a message that names the flag, file, field or knot
// (solver/input_limits.h, solver/tools/tool_main.h, solver/io/bounded_file.h,
// solver/io/solution_check.h).
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

using testing::RunResult;

RunResult RunTool(const std::string& tool, const std::string& args) {
  return testing::RunCommand(testing::Tool(tool) + " " + args + " 2>&1");
}

std::string Pendulum() { return std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml"; }

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "dirtrel_limits_" + std::to_string(getpid()) + "_" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteAll(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The pendulum problem file with `from` replaced by `to` (which must occur in it).
std::string PendulumWith(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadAll(Pendulum());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = TempPath(name + ".yaml");
  WriteAll(path, text);
  return path;
}

void ExpectBadInput(const RunResult& r, const std::string& phrase) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(phrase), std::string::npos) << "expected '" << phrase << "' in:\n"
                                                      << r.output;
}

// Before: 0 meant "not given", so --knots=0 etc. silently ran with the problem file's values,
// and --tolerance=nan was ignored.
TEST(InputLimits, FlagValuesThatAreNotCountsAreRejected) {
  const struct {
    const char* flag;
    const char* phrase;
  } cases[] = {{"--tolerance=0", "--tolerance=0"},
               {"--tolerance=nan", "--tolerance=nan"},
               {"--tolerance=-1e-6", "--tolerance=-"},
               {"--max_iterations=0", "--max_iterations=0"},
               {"--max_inner_iterations=0", "--max_inner_iterations=0"},
               {"--threads=0", "--threads=0"},
               {"--knots=0", "--knots=0"},
               {"--knots=1000000", "--knots=1000000"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.flag);
    ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + Pendulum() + " " + c.flag +
                                            " --noplot --out=" + TempPath("flags")),
                   c.phrase);
  }
}

// Before: gflags ended these with exit code 1, which the tools document as an internal error.
TEST(InputLimits, CommandLinesGflagsCannotParseAreBadInput) {
  for (const char* flag : {"--no_such_flag=1", "--knots=abc", "--knots=99999999999"}) {
    SCOPED_TRACE(flag);
    const RunResult r = RunTool("dirtrel_solve", "--problem=" + Pendulum() + " " + flag);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("ERROR"), std::string::npos) << r.output;
  }
  EXPECT_EQ(RunTool("dirtrel_simulate", "--no_such_flag").exit_code, 2);
  EXPECT_EQ(RunTool("dirtrel_benchmark", "--no_such_flag").exit_code, 2);
}

// Before: "-2 iterations" and "-1000.00 ms", exit 0.
TEST(InputLimits, BenchmarkRejectsNegativeCounts) {
  ExpectBadInput(RunTool("dirtrel_benchmark", "--mode=iteration --iterations=-1"),
                 "--iterations=-1");
  ExpectBadInput(RunTool("dirtrel_benchmark", "--mode=stride --repeats=0"), "--repeats=0");
}

// Before: the second document was silently ignored.
TEST(InputLimits, ASecondYamlDocumentIsAnError) {
  const std::string path = TempPath("two_documents.yaml");
  WriteAll(path, ReadAll(Pendulum()) + "---\nknots: 3\n");
  const RunResult r = RunTool("dirtrel_solve", "--problem=" + path + " --noplot --out=" +
                                               TempPath("two_documents"));
  ExpectBadInput(r, "a second YAML document");
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
}

// Before: exit 3 after a Ceres dump (x0, goal, time.max), or a wrong answer (a bound of
// 1e308 taken as a number); `-nan` for l_W with exit 0 (lqr.Q, robust.D).
TEST(InputLimits, HugeNumbersInTheProblemAreRejectedWithTheField) {
  const struct {
    const char* name;
    const char* from;
    const char* to;
    const char* field;
  } cases[] = {
      {"x0", "x0: [0, 0]", "x0: [1e308, 0]", "field 'x0'"},
      {"goal", "goal: [pi, 0]", "goal: [pi, 1e308]", "field 'goal'"},
      {"time_max", "max: 4.0}", "max: 1e308}", "field 'time.max'"},
      {"bound", "upper: [3]", "upper: [1e308]", "field 'constraints.input_bounds.upper'"},
      {"lqr_q", "Q: {diag: [10, 1]}", "Q: {diag: [1e308, 1]}", "field 'lqr.Q'"},
      {"robust_d", "D: [[0.04]]", "D: [[1e308]]", "field 'robust.D'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const RunResult r =
        RunTool("dirtrel_solve", "--problem=" + PendulumWith(c.name, c.from, c.to) +
                                 " --method=dirtrel --noplot --out=" + TempPath(c.name));
    ExpectBadInput(r, c.field);
    EXPECT_NE(r.output.find("1e+308"), std::string::npos) << r.output;
  }
}

// Before: a D eigenvalue of 1e-300 was accepted and the solve took 54 s.
TEST(InputLimits, DisturbanceSetsOutsideTheConditioningRuleAreRejected) {
  const RunResult tiny =
      RunTool("dirtrel_solve", "--problem=" + PendulumWith("d_tiny", "D: [[0.04]]", "D: [[1e-300]]") +
                               " --method=dirtrel --noplot --out=" + TempPath("d_tiny"));
  ExpectBadInput(tiny, "field 'robust.D': has the eigenvalue 1e-300, below the floor of 1e-12");
  // Each eigenvalue above the floor, but lambda_max / lambda_min = 1e13 > 1e12 (two channels).
  const std::string ill = TempPath("d_ill.yaml");
  WriteAll(ill,
           "robot: linear\n"
           "parameters: {nw: 2, \"G[1,1]\": 1}\n"
           "knots: 11\n"
           "time: {min: 0.5, max: 5.0}\n"
           "x0: [0, 0]\n"
           "goal: [1, 0]\n"
           "constraints: {input_bounds: {lower: [-1], upper: [1]}}\n"
           "costs: {minimum_time: 1.0}\n"
           "lqr: {Q: {diag: [1, 1]}, R: [[1]], QN: {diag: [1, 1]}}\n"
           "robust: {D: {diag: [1000, 1e-10]}}\n");
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + ill + " --method=dirtrel --noplot --out=" +
                                              TempPath("d_ill")),
                 "field 'robust.D': has eigenvalues from 1e-10 to 1000, a ratio of 1e+13 above the "
                 "limit of 1e+12");
}

// Before: "basic_filebuf::underflow" and exit 1 for a directory; /dev/zero grew memory
// without bound.
TEST(InputLimits, FilesThatAreNotRegularFilesAreRejected) {
  const std::string dir = TempPath("a_directory");
  mkdir(dir.c_str(), 0755);
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + Pendulum() + " --initial_guess=" + dir +
                                          " --noplot --out=" + TempPath("dir_guess")),
                 dir + ": is a directory, not a solution file");
  ExpectBadInput(RunTool("dirtrel_simulate", "--solution=" + dir + " --out=" + TempPath("dir_sim")),
                 dir + ": is a directory, not a solution file");
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=/dev/zero --noplot --out=" + TempPath("zero")),
                 "/dev/zero: is a character device, not a problem file");
  const std::string fifo = TempPath("fifo.yaml");
  unlink(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + fifo + " --noplot --out=" + TempPath("fifo")),
                 fifo + ": is a FIFO (named pipe), not a problem file");
}

// A problem file over the size limit is rejected before it is parsed (before: a 50 MB file
// took 95 s and 9.7 GB before its error).
TEST(InputLimits, OversizedProblemFileIsRejectedBeforeParsing) {
  const std::string path = TempPath("big.yaml");
  {
    std::ofstream out(path);
    out << ReadAll(Pendulum());
    const std::string comment(1023, '#');
    for (int i = 0; i < 1100; ++i) out << comment << "\n";  // > 1 MiB
  }
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + path + " --noplot --out=" + TempPath("big")),
                 "bytes a problem file may have");
}

// A solution.json with a null, NaN or huge x or K: before, dirtrel_simulate ran it and
// reported "FAILURE ... diverged" with exit 0; the warm start gave a Ceres dump.
class CorruptSolution : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Two augmented-Lagrangian iterations: DIRTRAN's default, the interior point, has its own
    // budget (--max_inner_iterations) and converges.
    const RunResult r =
        RunTool("dirtrel_solve", "--problem=" + Pendulum() +
                                     " --nlp_solver=augmented_lagrangian --max_iterations=2 "
                                     "--noplot --out=" +
                                     TempPath("corrupt_source"));
    ASSERT_EQ(r.exit_code, 3) << r.output;  // not converged in 2 iterations, still written
  }
  static Solution Source() { return ReadSolutionJson(TempPath("corrupt_source") + "/solution.json"); }
  static std::string Write(const std::string& name, const Solution& s) {
    const std::string path = TempPath(name + ".json");
    WriteSolutionJson(s, path);
    return path;
  }
};

TEST_F(CorruptSolution, NullStateIsRejectedByBothTools) {
  Solution s = Source();
  s.x(3, 1) = std::nan("");  // written as null
  const std::string path = Write("null_x", s);
  const std::string expected = path + ": field 'x' knot 3 entry 1 (thetadot) is null or NaN";
  ExpectBadInput(RunTool("dirtrel_simulate", "--solution=" + path + " --problem=" + Pendulum() +
                                             " --noplot --out=" + TempPath("null_x_sim")),
                 expected);
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + Pendulum() + " --initial_guess=" + path +
                                          " --noplot --out=" + TempPath("null_x_solve")),
                 expected);
}

TEST_F(CorruptSolution, HugeGainIsRejectedBySimulate) {
  Solution s = Source();
  s.K[7](0, 1) = 1e300;
  const std::string path = Write("huge_k", s);
  ExpectBadInput(RunTool("dirtrel_simulate", "--solution=" + path + " --problem=" + Pendulum() +
                                             " --noplot --out=" + TempPath("huge_k_sim")),
                 path + ": field 'K' knot 7 entry (0,1) is 1e+300");
}

TEST_F(CorruptSolution, HugeInputIsRejectedAsAnInitialGuess) {
  Solution s = Source();
  s.u(0, 0) = -1e308;
  const std::string path = Write("huge_u", s);
  ExpectBadInput(RunTool("dirtrel_solve", "--problem=" + Pendulum() + " --initial_guess=" + path +
                                          " --noplot --out=" + TempPath("huge_u_solve")),
                 path + ": field 'u' interval 0 entry 0 (torque) is -1e+308");
}

}  // namespace
}  // namespace dirtrel
