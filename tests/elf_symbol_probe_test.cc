// The ELF probe (plugins/elf_symbol_probe.h) and its use by the loader: a foreign shared
// library on the plugin path is skipped with a warning naming it, without being loaded (before,
// dlopen ran its static initialisers: a copy of libgflags ended the process).
#include "plugins/elf_symbol_probe.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

const std::string kPluginDir = DIRTREL_PLUGIN_DIR;
const std::string kTestPluginDir = DIRTREL_TEST_PLUGIN_DIR;

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "dirtrel_elf_" + std::to_string(getpid()) + "_" + name;
}

void Copy(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(to, std::ios::binary);
  out << in.rdbuf();
}

TEST(ElfSymbolProbe, FindsTheFactoryInAPluginAndNotInOthers) {
  EXPECT_EQ(ProbeElfSymbol(kPluginDir + "/dirtrel_robot_pendulum.so", kCreateRobotSymbol),
            ElfProbe::kDefined);
  EXPECT_EQ(ProbeElfSymbol(kPluginDir + "/dirtrel_robot_pendulum.so", kAbiVersionSymbol),
            ElfProbe::kDefined);
  EXPECT_EQ(ProbeElfSymbol(kTestPluginDir + "/dirtrel_robot_no_factory.so", kCreateRobotSymbol),
            ElfProbe::kUndefined);
  // A prefix of a defined name is not the name.
  EXPECT_EQ(ProbeElfSymbol(kPluginDir + "/dirtrel_robot_pendulum.so", "dirtrel_create"),
            ElfProbe::kUndefined);
}

TEST(ElfSymbolProbe, NonElfAndTruncatedFilesAreNotLibraries) {
  std::string why;
  EXPECT_EQ(ProbeElfSymbol(std::string(DIRTREL_SOURCE_DIR) + "/tests/data/not_a_library.so",
                           kCreateRobotSymbol, &why),
            ElfProbe::kNotLibrary);
  EXPECT_EQ(why, "not an ELF file");
  // Every prefix of a real plugin (the headers cut anywhere) is a "no", never a crash.
  std::ifstream in(kPluginDir + "/dirtrel_robot_pendulum.so", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  const std::string cut = TempPath("cut.so");
  for (size_t length : {size_t{3}, size_t{40}, size_t{64}, size_t{2000}, bytes.size() / 2,
                        bytes.size() - 100}) {
    SCOPED_TRACE(length);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, length);
    EXPECT_NE(ProbeElfSymbol(cut, kCreateRobotSymbol), ElfProbe::kDefined);
  }
}

// A copy of libgflags (DIRTREL_FOREIGN_LIBRARY, found by CMake): loading it into a program
// that already has gflags registers every flag twice, and gflags ends the process.
std::string ForeignLibraryDir() {
  const std::string dir = TempPath("foreign");
  mkdir(dir.c_str(), 0755);
  Copy(DIRTREL_FOREIGN_LIBRARY, dir + "/libgflags_copy.so");
  return dir;
}

TEST(ElfSymbolProbe, AForeignLibraryOnThePathIsSkippedUnloaded) {
  const std::string dir = ForeignLibraryDir(), copy = dir + "/libgflags_copy.so";
  std::vector<std::string> problems;
  const std::vector<RobotListing> robots = ListRobots({dir, kPluginDir}, &problems);
  EXPECT_TRUE(std::any_of(robots.begin(), robots.end(),
                          [](const RobotListing& r) { return r.name == "pendulum"; }));
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find(copy), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("read without loading it"), std::string::npos) << problems[0];
  EXPECT_EQ(dlopen(copy.c_str(), RTLD_NOLOAD | RTLD_LAZY), nullptr) << "the copy was loaded";
}

// The same through dirtrel_solve, which links gflags itself (before: it ended while listing).
TEST(ElfSymbolProbe, ListRobotsWarnsAboutTheForeignLibraryAndGoesOn) {
  const std::string dir = ForeignLibraryDir();
  const testing::RunResult r = testing::RunCommand(testing::Tool("dirtrel_solve") +
                                                   " --list_robots --plugin_dir=" + dir + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: skipped: '" + dir + "/libgflags_copy.so' does not export "
                          "'dirtrel_create_robot'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pendulum (nx 2"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dirtrel
