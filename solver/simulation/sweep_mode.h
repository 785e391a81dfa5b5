// dirtrel_simulate's sweep mode: every solution's closed loop at each value of one parameter
// (parameter_sweep.h), written to DIR/sweep.csv, DIR/sweep.json and DIR/sweep.png, with a
// printed table of the boundaries.
//
//   sweep.csv    <parameter>,<label>_success,<label>_angle_error,<label>_rate_error,...
//   sweep.json   {"format": "dirtrel.sweep/1", "parameter", "start", "stop", "step",
//                 "disturbance", "seed", "substeps", "criterion", "values",
//                 "curves": [{"label", "solution", "method", "boundary", "first_failure",
//                             "successes", "runs", "success", "angle_error", "rate_error"}]}
#ifndef DIRTREL_SOLVER_SIMULATION_SWEEP_MODE_H_
#define DIRTREL_SOLVER_SIMULATION_SWEEP_MODE_H_

#include <vector>

#include "solver/simulation/simulation_case.h"

namespace dirtrel {

// Sweeps settings.options.sweep over every case and writes the outputs into options.out.
void RunSweepMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SWEEP_MODE_H_
