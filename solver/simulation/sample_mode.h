// dirtrel_simulate's sample mode (the paper's Fig. 2): options.samples closed-loop runs per
// solution, each with its own disturbance seed and, with options.sample.parameter, a plant
// parameter drawn uniformly in [lo, hi] (the same draws for every solution). It writes
// DIR/funnel.png (funnel_<label>.png for several solutions) and DIR/funnel.json, and prints
// how many sampled knot states lie inside the plan's funnel ellipsoids (funnel_coverage.h).
//
//   funnel.json  {"format": "dirtrel.funnel_samples/1", "samples", "sample_parameter", "lo",
//                 "hi", "disturbance", "seed", "values", "null_space_tolerance",
//                 "results": [{"label", "solution", "success", "successes",
//                              "coverage": {...} or null (a plan without E),
//                              "inside_per_knot", "max_rank_E"}]}
#ifndef DIRTREL_SOLVER_SIMULATION_SAMPLE_MODE_H_
#define DIRTREL_SOLVER_SIMULATION_SAMPLE_MODE_H_

#include <string>
#include <vector>

#include "solver/simulation/simulate_options.h"
#include "solver/simulation/simulation_case.h"

namespace dirtrel {

// Runs the samples of every case and writes the outputs into options.out.
void RunSampleMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SAMPLE_MODE_H_
