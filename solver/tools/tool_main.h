// The main() of dirtrel_solve and dirtrel_simulate: usage text, gflags, and the mapping of
// failures to exit codes. Bad input (InputError, PluginError: a file, a field, a flag, a
// plugin) prints "error: <what to fix>" and exits 2; so does a command line that gflags cannot
// parse (an unknown flag, --knots=abc, an int32 flag out of range), which gflags itself would
// end with exit 1. Anything else that escapes (a bug, out of memory, an I/O failure no check
// foresaw) prints "error: unexpected: ..." and exits 1 instead of aborting.
#ifndef DIRTREL_SOLVER_TOOLS_TOOL_MAIN_H_
#define DIRTREL_SOLVER_TOOLS_TOOL_MAIN_H_

#include <cstdio>
#include <cstdlib>
#include <exception>

#include <gflags/gflags.h>

#include "plugins/loader.h"
#include "solver/error.h"

// gflags calls this on a command line it cannot parse (after printing "ERROR: ..."), and
// after --help. It is exported by libgflags but not declared in its header.
namespace GFLAGS_NAMESPACE {
extern void (*gflags_exitfunc)(int);
}  // namespace GFLAGS_NAMESPACE

namespace dirtrel {

constexpr int kExitUnexpected = 1;
constexpr int kExitBadInput = 2;

// gflags::ParseCommandLineFlags, except that a parse error exits with kExitBadInput: the
// flags are parsed with gflags' exit function replaced, then the help flags are handled with
// gflags' own (--help still exits as gflags documents).
inline void ParseToolFlags(int* argc, char*** argv) {
  void (*const gflags_exit)(int) = GFLAGS_NAMESPACE::gflags_exitfunc;
  GFLAGS_NAMESPACE::gflags_exitfunc = [](int) { std::exit(kExitBadInput); };
  gflags::ParseCommandLineNonHelpFlags(argc, argv, true);
  GFLAGS_NAMESPACE::gflags_exitfunc = gflags_exit;
  gflags::HandleCommandLineHelpFlags();
}

// Whether --`name` was given on the command line (even with the default's value, such as
// --knots=0). Use it, not a comparison with the default, to tell "not given" from a value.
inline bool FlagGiven(const char* name) {
  return !gflags::GetCommandLineFlagInfoOrDie(name).is_default;
}

template <class Run>
int ToolMain(int argc, char** argv, const char* usage, Run run) {
  gflags::SetUsageMessage(usage);
  ParseToolFlags(&argc, &argv);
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
