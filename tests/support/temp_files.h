// Test support: a temporary path of this test process, and a whole file read into a string (for
// the tests that write problem files and read what the tools wrote).
#ifndef DIRTREL_TESTS_SUPPORT_TEMP_FILES_H_
#define DIRTREL_TESTS_SUPPORT_TEMP_FILES_H_

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace dirtrel {
namespace testing {

// gtest's temporary directory / dirtrel_<suite>_<pid>_<name>: distinct per suite and process, so
// that tests running in parallel do not share files.
inline std::string TempPath(const std::string& suite, const std::string& name) {
  return ::testing::TempDir() + "dirtrel_" + suite + "_" + std::to_string(getpid()) + "_" + name;
}

// The whole file (empty if it cannot be read).
inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_TEMP_FILES_H_
