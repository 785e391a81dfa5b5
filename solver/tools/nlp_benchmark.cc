#include "solver/tools/nlp_benchmark.h"

#include <cstdio>
#include <functional>
#include <memory>

#include "plugins/loader.h"
#include "solver/constraints/augmented_lagrangian.h"
#include "solver/io/problem_file.h"
#include "solver/optimizer/interior_point.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"
#include "solver/transcription/initial_guess.h"
#include "solver/transcription/transcription.h"
#ifdef DIRTREL_HAVE_IPOPT
#include "solver/tools/ipopt_peer.h"
#endif

namespace dirtrel {
namespace {

struct Run {
  bool converged = false;
  int iterations = 0;
  double seconds = 0.0, T = 0.0, objective = 0.0;
};

// One solver on a fresh transcription of `problem` from its linear initial guess.
Run Measure(const PreparedProblem& p,
            const std::function<Run(PenalizedProblem*, const Problem&)>& solve) {
  TrajectoryVariables vars = LinearInitialGuess(p.problem, *p.robot);
  PenalizedProblem pp;
  AddDirtranTerms(p.problem, p.robot, &vars, &pp);
  Run r = solve(&pp, p.problem);
  r.T = vars.h() * (vars.N() - 1);
  r.objective = pp.Objective();
  return r;
}

std::string Cell(const Run& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%.6f | %.6g | %d | %.3f%s", r.T, r.objective, r.iterations,
                r.seconds, r.converged ? "" : " (not converged)");
  return buffer;
}

}  // namespace

int NlpMode(const std::vector<std::pair<std::string, int>>& cases, int max_iterations) {
#ifdef DIRTREL_HAVE_IPOPT
  const bool ipopt = true;
#else
  const bool ipopt = false;
#endif
  std::printf(
      "| problem | N | AL T | AL cost | AL LM iterations | AL s | IP T | IP cost | "
      "IP iterations | IP s |%s %s |\n",
      ipopt ? " IPOPT T | IPOPT cost | IPOPT iterations | IPOPT s | IP / IPOPT time |" : "",
      ipopt ? "AL / IPOPT time" : "IP / AL time");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|%s\n",
              ipopt ? "---|---|---|---|---|" : "");
  for (const auto& [file, knots] : cases) {
    // N before PrepareProblem, which resolves the obstacles' knot ranges against it.
    ProblemFile loaded = LoadProblemFile(file);
    loaded.problem.knots = knots;
    PreparedProblem p = PrepareProblem(std::move(loaded), RobotSearchPath(""));
    const Run al = Measure(p, [](PenalizedProblem* pp, const Problem& problem) {
      const AugmentedLagrangianResult r =
          SolveAugmentedLagrangian(pp, OuterLoopOptions(problem), nullptr);
      return Run{r.converged, r.inner_iterations, r.seconds};
    });
    const Run ip = Measure(p, [&](PenalizedProblem* pp, const Problem& problem) {
      InteriorPointOptions options;
      options.tolerance = problem.solver.tolerance;
      options.max_iterations = max_iterations;
      const AugmentedLagrangianResult r = SolveInteriorPoint(pp, options, nullptr);
      return Run{r.converged, r.outer_iterations, r.seconds};
    });
    std::printf("| %s | %d | %s | %s |", file.c_str(), knots, Cell(al).c_str(), Cell(ip).c_str());
#ifdef DIRTREL_HAVE_IPOPT
    const Run peer = Measure(p, [&](PenalizedProblem* pp, const Problem& problem) {
      const IpoptPeerResult r = SolveWithIpopt(pp, problem.solver.tolerance, max_iterations);
      return Run{r.converged, r.iterations, r.seconds};
    });
    std::printf(" %s | %.2f | %.2f |\n", Cell(peer).c_str(), ip.seconds / peer.seconds,
                al.seconds / peer.seconds);
#else
    std::printf(" %.2f |\n", ip.seconds / al.seconds);
#endif
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace dirtrel
