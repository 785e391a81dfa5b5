// SIGINT, SIGTERM and SIGHUP stop a running dirtrel_solve alike (solver/interrupt.h): the first
// one at the next safe point, where the best iterate is written as one complete output set with
// "status": "interrupted" and exit code 3; a second one soon after only says that the stop is
// under way. Before: a second SIGINT 5 ms after the first gave exit 130 and no solution, and
// SIGHUP ended the run without writing anything.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "solver/io/output_directory.h"
#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_files.h"

namespace dirtrel {
namespace {

// Starts a DIRTREL solve that runs for many seconds (the pendulum at N = 301) into `out`, waits
// for its first progress line (the handler is installed before the solve starts), sends
// `signals` (shell commands on $pid) and waits for it. The result's output is the solver's.
testing::RunResult SolveAndSignal(const std::string& out, const std::string& signals) {
  const std::string log = out + ".log";
  const std::string command = "rm -rf '" + out + "'; " + testing::Tool("dirtrel_solve") +
                              " --problem=" + DIRTREL_SOURCE_DIR +
                              "/data/problems/pendulum.yaml --method=dirtrel --knots=301 --noplot" +
                              " --out='" + out + "' >'" + log + "' 2>&1 & pid=$!; i=0; " +
                              "while [ $i -lt 1200 ] && ! grep -q '^ *[0-9][0-9]*  ' '" + log +
                              "'; do sleep 0.05; " + "i=$((i + 1)); done; " + signals +
                              "; wait $pid; code=$?; cat '" + log + "'; exit $code";
  return testing::RunCommand(command);
}

// The stopped run's outputs: a complete set whose solution says it was interrupted.
void ExpectInterruptedAndWritten(const testing::RunResult& r, const std::string& out) {
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("summary: interrupted after"), std::string::npos) << r.output;
  EXPECT_EQ(CheckOutputSet(out), "") << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_EQ(s.status, "interrupted");
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.N, 301);
}

TEST(SignalStop, SigtermStopsAndWritesTheBestIterate) {
  const std::string out = testing::TempPath("signal", "term");
  ExpectInterruptedAndWritten(SolveAndSignal(out, "kill -s TERM $pid"), out);
}

TEST(SignalStop, SighupStopsAndWritesTheBestIterate) {
  const std::string out = testing::TempPath("signal", "hup");
  ExpectInterruptedAndWritten(SolveAndSignal(out, "kill -s HUP $pid"), out);
}

TEST(SignalStop, ASecondSigintDoesNotLoseTheWrite) {
  const std::string out = testing::TempPath("signal", "int_twice");
  const testing::RunResult r =
      SolveAndSignal(out, "kill -s INT $pid; sleep 0.005; kill -s INT $pid");
  ExpectInterruptedAndWritten(r, out);
  EXPECT_NE(r.output.find("dirtrel: already stopping; the best iterate is being written"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace dirtrel
