// Fuzz target: a problem file's text through what dirtrel_solve does with it before solving.
//
//   text -> ParseProblemYaml (LoadProblemFile after its bounded read) -> PrepareProblem (the
//   robot loaded by name from the fuzz build's plugin directory, its parameters applied, the
//   defaults filled, ValidateProblem) -> LinearInitialGuess (the first thing Solve builds)
//
// A rejected input is an InputError or a PluginError, caught here; everything else is a
// finding. Inputs above the 1 MiB limit are skipped: LoadProblemFile refuses them unread.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/problem_file.h"
#include "solver/prepare_problem.h"
#include "solver/transcription/initial_guess.h"

namespace {

const std::vector<std::string>& SearchPath() {
  static const std::vector<std::string> path = {DIRTREL_PLUGIN_DIR};
  return path;
}

}  // namespace

// Loads every plugin once and keeps it: a later load of the same file then only takes a
// reference to the library instead of mapping it again and running its initialisers.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static std::vector<std::shared_ptr<dirtrel::RobotModel>> kept;
  for (const dirtrel::RobotListing& listing : dirtrel::ListRobots(SearchPath())) {
    kept.push_back(dirtrel::LoadRobotFromFile(listing.path));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > dirtrel::kMaxProblemFileBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const dirtrel::PreparedProblem prepared =
        dirtrel::PrepareProblem(dirtrel::ParseProblemYaml(text, "fuzz.yaml"), SearchPath());
    dirtrel::LinearInitialGuess(prepared.problem, *prepared.robot);
  } catch (const dirtrel::InputError&) {
  } catch (const dirtrel::PluginError&) {
  }
  return 0;
}
