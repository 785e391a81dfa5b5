// dirtrel_benchmark --mode=nlp: DIRTRAN's NLP solvers side by side on the same transcription,
// each from the problem file's linear initial guess: the augmented-Lagrangian loop
// (constraints/augmented_lagrangian.h), the interior-point method (optimizer/interior_point.h)
// and, when built with IPOPT (ipopt_peer.h), IPOPT. For each case it prints T, the objective,
// iterations, time, convergence, and the time ratios against IPOPT (or against the augmented
// Lagrangian without it).
#ifndef DIRTREL_SOLVER_TOOLS_NLP_BENCHMARK_H_
#define DIRTREL_SOLVER_TOOLS_NLP_BENCHMARK_H_

#include <string>
#include <utility>
#include <vector>

namespace dirtrel {

// `cases`: (problem file, N). `max_iterations`: the interior-point methods' iteration budget.
int NlpMode(const std::vector<std::pair<std::string, int>>& cases, int max_iterations);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TOOLS_NLP_BENCHMARK_H_
