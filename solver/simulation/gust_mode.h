// dirtrel_simulate's gust Monte Carlo mode (--gusts): every solution's closed loop through the
// problem's obstacles under the same random gusts (gust_monte_carlo.h), counted per amplitude,
// as in the paper's Tables 1 and 2.
//
//   dirtrel_simulate --solution=A/solution.json,B/solution.json --labels=dirtran,dirtrel2
//       --problem=data/problems/quadrotor_forest.yaml --gusts=0.1,0.2,0.3,0.4,0.5
//       --gust_z=0.05 --trials=100 --threads=2 --seed=1 --out=DIR
//
// A trial collides when its path comes closer than -tolerance to an obstacle
// (obstacle_clearance.h), tolerance = --collision_tolerance, by default the problem's
// solver.tolerance (1e-6 m unless the file sets it).
//
// Outputs, each written atomically into DIR:
//   gusts.csv        amplitude,label,trials,collisions,diverged,min_clearance,median_clearance,
//                    mean_clearance (one row per amplitude and plan; clearances in m, over the
//                    trials' smallest clearances)
//   gusts.json       {"format": "dirtrel.gusts/1", "problem", "seed", "trials", "vertical",
//                    "substeps", "tolerance", "collision_rule", "amplitudes",
//                    "obstacles": [{"center", "radius"}],
//                    "plans": [{"label", "solution", "method", "converged", "status"}],
//                    "cells": [{"amplitude", "label", "trials", "collisions", "diverged",
//                               "min_clearance", "median_clearance", "mean_clearance",
//                               "collided", "diverged_trials", "clearance",
//                               "closest_obstacle"}]}
//   gust_paths.csv   with --gust_paths=K: amplitude,label,trial,t,<x state>,<y state> at every
//                    substep of trials 0 .. K-1 (the obstacles' two states)
// and one progress line per amplitude, then the table of collisions. Nothing in the outputs
// depends on --threads.
#ifndef DIRTREL_SOLVER_SIMULATION_GUST_MODE_H_
#define DIRTREL_SOLVER_SIMULATION_GUST_MODE_H_

#include <vector>

#include "solver/simulation/simulation_case.h"

namespace dirtrel {

// What the mode needs from the problem, checked before any run: a problem file with obstacles.
// @throws InputError naming the flag or the file, and what to give instead.
void CheckGustMode(const SimulationSettings& settings);

// Runs the study over every case and writes the outputs into options.out. @throws InputError
// for a robot without the 3 disturbance channels of a world-frame force.
void RunGustMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_GUST_MODE_H_
