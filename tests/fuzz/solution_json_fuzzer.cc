// Fuzz target: a solution.json's text through both tools that read one.
//
//   text -> ParseSolutionJson (ReadSolutionJson after its bounded read)
//        -> CheckSolutionNumbers(kInitialGuess) -> GuessFromSolution   (dirtrel_solve
//           --initial_guess, against data/problems/pendulum.yaml)
//        -> CheckSolutionNumbers(kSimulation) -> ClosedLoopSimulator  (dirtrel_simulate)
//
// and the writer against the reader: whatever was read must be written, read back without an
// error and written again to the same text (SolutionToJson is a fixed point after one round).
// A rejected input is an InputError (or the loader's PluginError), caught here; a round trip
// that fails or differs, and everything else, is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/problem_file.h"
#include "solver/io/solution_check.h"
#include "solver/io/solution_json.h"
#include "solver/prepare_problem.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "solver/transcription/initial_guess.h"

namespace {

// The problem an --initial_guess warm-starts.
const dirtrel::PreparedProblem& Pendulum() {
  static const dirtrel::PreparedProblem prepared = dirtrel::PrepareProblem(
      dirtrel::LoadProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml"),
      {DIRTREL_PLUGIN_DIR});
  return prepared;
}

void UseAsInitialGuess(const dirtrel::Solution& s) {
  try {
    dirtrel::CheckSolutionNumbers(s, "fuzz.json", dirtrel::SolutionUse::kInitialGuess);
    dirtrel::GuessFromSolution(Pendulum().problem, *Pendulum().robot, s, "fuzz.json");
  } catch (const dirtrel::InputError&) {
  }
}

void UseAsPlan(const dirtrel::Solution& s) {
  try {
    dirtrel::CheckSolutionNumbers(s, "fuzz.json", dirtrel::SolutionUse::kSimulation);
    dirtrel::ClosedLoopSimulator simulator(s, dirtrel::ClosedLoopOptions());
  } catch (const dirtrel::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Pendulum();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > dirtrel::kMaxSolutionFileBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  dirtrel::Solution s;
  try {
    s = dirtrel::ParseSolutionJson(text, "fuzz.json");
  } catch (const dirtrel::InputError&) {
    return 0;
  }
  UseAsInitialGuess(s);
  UseAsPlan(s);
  // Outside every catch: an error here is the writer's output that its reader refuses.
  const std::string written = dirtrel::SolutionToJson(s);
  const std::string again = dirtrel::SolutionToJson(dirtrel::ParseSolutionJson(written, "again"));
  if (again != written) std::abort();
  return 0;
}
