// Simulate: the closed loop of solved plans on the true nonlinear plant, the library behind
// dirtrel_simulate.
//
// The controller is the plan's u = clamp(u_i - K_i (x(t_i) - x_i), U), held on each interval;
// the plant is the robot's continuous dynamics (RK4 substeps) with the parameters of
// options.set (and of a sweep or a sample) and options.disturbance.
//
// Every call writes DIR/simulation.csv and DIR/simulation.json (simulation_<label>.* for
// several solutions, closed_loop_output.h) and prints a verdict line per solution; then
//   options.compare          DIR/compare.png: the plans and their closed loops overlaid
//   options.sweep.parameter  the sweep mode (sweep_mode.h)
//   options.samples > 0      the sample mode (sample_mode.h)
// with DIR = options.out.
#ifndef DIRTREL_SOLVER_SIMULATION_SIMULATE_H_
#define DIRTREL_SOLVER_SIMULATION_SIMULATE_H_

#include "solver/simulation/simulate_options.h"

namespace dirtrel {

// @throws InputError or PluginError for bad input (an unreadable solution or problem file, an
//         unknown parameter, a missing plugin) before the first run.
void Simulate(const SimulateOptions& options);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SIMULATE_H_
