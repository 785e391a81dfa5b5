// OutputDirectory (solver/io/output_directory.h): one run owns --out while it writes; the
// result files form one set that readers check; a killed run's temporaries are removed.
// Before: two runs into one --out, or a kill between renames, left one run's solution.json
// beside another's trajectory.csv, and every tool read them without a word.
#include "solver/io/output_directory.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/error.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

std::string FreshDir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "dirtrel_outdir_" + std::to_string(getpid()) + "_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool Exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// A run's whole publication, as dirtrel_solve does it.
void Publish(const OutputDirectory& out, const std::string& tag) {
  out.BeginPublish();
  Write(out.Path("solution.json"), "{\"run\": \"" + tag + "\"}\n");
  Write(out.Path("trajectory.csv"), "t,x\n0," + tag + "\n");
  out.EndPublish({"solution.json", "trajectory.csv"});
}

TEST(OutputDirectory, ASecondWriterIsRefusedWhileTheFirstHoldsIt) {
  const std::string dir = FreshDir("lock");
  const OutputDirectory first = OutputDirectory::Open(dir);
  try {
    OutputDirectory::Open(dir);
    FAIL() << "the second Open took the lock";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another dirtrel run is writing this output directory"),
              std::string::npos)
        << e.what();
  }
}

TEST(OutputDirectory, TheLockIsReleasedWithTheObject) {
  const std::string dir = FreshDir("release");
  { const OutputDirectory first = OutputDirectory::Open(dir); }
  EXPECT_NO_THROW(OutputDirectory::Open(dir));
}

TEST(OutputDirectory, StaleTemporariesOfAKilledRunAreRemoved) {
  const std::string dir = FreshDir("stale");
  ::mkdir(dir.c_str(), 0755);
  Write(dir + "/solution.json.tmp.4242", "half a file");
  Write(dir + "/notes.txt", "the user's own file");
  const OutputDirectory out = OutputDirectory::Open(dir);
  EXPECT_FALSE(Exists(dir + "/solution.json.tmp.4242"));
  EXPECT_TRUE(Exists(dir + "/notes.txt"));
  ASSERT_EQ(out.removed_temporaries().size(), 1u);
  EXPECT_EQ(out.removed_temporaries()[0], "solution.json.tmp.4242");
}

TEST(OutputDirectory, ACompleteSetChecksAndAMixedOneDoesNot) {
  const std::string dir = FreshDir("set");
  const OutputDirectory out = OutputDirectory::Open(dir);
  Publish(out, "1");
  EXPECT_EQ(CheckOutputSet(dir), "");
  // Another run's CSV in its place: named.
  Write(dir + "/trajectory.csv", "t,x\n0,2\n");
  const std::string mixed = CheckOutputSet(dir);
  EXPECT_NE(mixed.find(dir + "/trajectory.csv does not belong to run " + out.run_id()),
            std::string::npos)
      << mixed;
  // A run killed between its renames: the manifest is gone until the set is whole.
  out.BeginPublish();
  Write(dir + "/solution.json", "{\"run\": \"3\"}\n");
  const std::string killed = CheckOutputSet(dir);
  EXPECT_NE(killed.find("not a complete set"), std::string::npos) << killed;
  EXPECT_THROW(RequireCompleteOutputSet(dir + "/solution.json"), InputError);
  // A copy of solution.json elsewhere (no lock file there) is not a result directory.
  const std::string elsewhere = FreshDir("elsewhere");
  ::mkdir(elsewhere.c_str(), 0755);
  Write(elsewhere + "/solution.json", "{}\n");
  EXPECT_NO_THROW(RequireCompleteOutputSet(elsewhere + "/solution.json"));
}

// A damaged manifest: a message naming it. Before, a fingerprint that was not a string escaped
// as a YAML exception (exit 1, "unexpected").
TEST(OutputDirectory, ADamagedManifestIsNamed) {
  const std::string dir = FreshDir("damaged");
  const OutputDirectory out = OutputDirectory::Open(dir);
  Publish(out, "1");
  for (const std::string& manifest :
       std::vector<std::string>{"{\"run_id\": \"r\", \"files\": {\"solution.json\": [1, 2]}}",
                                "{\"files\": {}}", "[", std::string(100000, ' ')}) {
    SCOPED_TRACE(manifest.substr(0, 40));
    Write(dir + "/outputs.json", manifest);
    const std::string problem = CheckOutputSet(dir);
    EXPECT_EQ(problem.rfind(dir + "/outputs.json", 0), 0u) << problem;
  }
}

TEST(OutputDirectory, DirtrelSolveRefusesAnOutputDirectoryInUseBeforeSolving) {
  const std::string dir = FreshDir("cli");
  const OutputDirectory held = OutputDirectory::Open(dir);
  const testing::RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/data/problems/pendulum.yaml --noplot --out=" + dir + " 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another dirtrel run is writing this output directory"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("outer  phase"), std::string::npos) << "it solved first:\n" << r.output;
}

// An --out that cannot be written (here below a regular file, which holds for root too) is
// exit code 2 before the solve (before: checked only after it).
TEST(OutputDirectory, DirtrelSolveRefusesAnUnwritableOutputDirectoryBeforeSolving) {
  const std::string file = FreshDir("plain_file");
  Write(file, "not a directory");
  const testing::RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/data/problems/pendulum.yaml --method=dirtrel --noplot --out=" + file + "/out 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file + "/out: cannot create directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("outer  phase"), std::string::npos) << "it solved first:\n" << r.output;
}

TEST(OutputDirectory, DirtrelSolveWritesAConsistentSetThatSimulateAccepts) {
  const std::string dir = FreshDir("cli_set");
  const std::string pendulum = std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml";
  const testing::RunResult solve = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + pendulum + " --noplot --out=" + dir +
      " 2>&1");
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  EXPECT_EQ(CheckOutputSet(dir), "");
  const std::string simulate = testing::Tool("dirtrel_simulate") + " --solution=" + dir +
                               "/solution.json --problem=" + pendulum + " --noplot --out=" +
                               dir + "_sim 2>&1";
  EXPECT_EQ(testing::RunCommand(simulate).exit_code, 0);
  Write(dir + "/trajectory.csv", "t,theta,thetadot,torque\n");  // another run's table
  const testing::RunResult mixed = testing::RunCommand(simulate);
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("trajectory.csv does not belong to run"), std::string::npos)
      << mixed.output;
}

}  // namespace
}  // namespace dirtrel
