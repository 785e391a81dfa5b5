// The main() of dirtrel_solve and dirtrel_simulate: usage text, gflags, and the mapping of
// failures to exit codes. Bad input (InputError, PluginError: a file, a field, a flag, a
// plugin) prints "error: <what to fix>" and exits 2; anything else that escapes (a bug, out of
// memory, an I/O failure no check foresaw) prints "error: unexpected: ..." and exits 1 instead
// of aborting.
#ifndef DIRTREL_SOLVER_TOOLS_TOOL_MAIN_H_
#define DIRTREL_SOLVER_TOOLS_TOOL_MAIN_H_

#include <cstdio>
#include <exception>

#include <gflags/gflags.h>

#include "plugins/loader.h"
#include "solver/error.h"

namespace dirtrel {

constexpr int kExitUnexpected = 1;
constexpr int kExitBadInput = 2;

template <class Run>
int ToolMain(int argc, char** argv, const char* usage, Run run) {
  gflags::SetUsageMessage(usage);
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  try {
    return run();
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const PluginError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: unexpected: %s (please report it with the command line)\n",
                 e.what());
    return kExitUnexpected;
  }
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TOOLS_TOOL_MAIN_H_
