// dirtrel_simulate: the closed loop of a solved plan on the true nonlinear plant.
//
//   dirtrel_simulate --solution=out/pendulum_dirtrel/solution.json
//       --problem=data/problems/pendulum.yaml --set=m=1.2 --out=out/sim
//   dirtrel_simulate --solution=A/solution.json,B/solution.json --labels=dirtran,dirtrel
//       --problem=data/problems/cartpole.yaml --sweep=mu:0:0.5:0.001 --out=out/sweep
//   dirtrel_simulate --solution=out/pendulum_dirtrel/solution.json
//       --problem=data/problems/pendulum.yaml --samples=25 --sample_parameter=m:0.8:1.2
//       --out=out/funnel
//   dirtrel_simulate --solution=A/solution.json,B/solution.json --labels=dirtran,dirtrel2
//       --problem=data/problems/quadrotor_forest.yaml --gusts=0.1,0.2,0.3,0.4,0.5 --trials=100
//       --threads=2 --out=out/gusts
//
// A thin main: the flags become a SimulateOptions (ParseSimulateFlags, simulate_flags.h), and
// Simulate (solver/simulation/simulate.h) does the rest. Every run writes DIR/simulation.csv
// and DIR/simulation.json (simulation_<label>.* for several solutions) and prints a verdict
// line. --sweep adds sweep.csv, sweep.json, sweep.png and a printed table (sweep_mode.h);
// --samples adds funnel.png (funnel_<label>.png), funnel.json and the coverage fraction
// (sample_mode.h); --compare adds compare.png; --gusts adds gusts.csv, gusts.json and a printed
// table of collisions (gust_mode.h).
//
// Exit codes: 0 the simulations ran (a failed swing-up is a result, success = false, not an
// error); 2 bad input (unreadable solution or problem file, unknown parameter, malformed
// flag, a missing plugin).
#include <gflags/gflags.h>

#include "solver/simulation/simulate.h"
#include "solver/simulation/simulate_flags.h"
#include "solver/simulation/simulate_options.h"
#include "solver/tools/tool_main.h"

DEFINE_string(solution, "",
              "solution.json to simulate; a comma-separated list simulates several (e.g. DIRTRAN "
              "and DIRTREL) under identical conditions. Required.");
DEFINE_string(labels, "", "Names of the solutions in outputs, comma-separated (default: method).");
DEFINE_string(problem, "",
              "Problem file: the actuator limits U (constraints.input_bounds), the goal, and "
              "the robot's model file and options (robot: {plugin: urdf, file: ...}).");
DEFINE_string(u_lower, "", "Input lower bounds, comma-separated (overrides --problem; -inf ok).");
DEFINE_string(u_upper, "", "Input upper bounds, comma-separated (overrides --problem; inf ok).");
DEFINE_string(goal, "",
              "Goal state, comma-separated (overrides --problem; default: the plan's last knot).");
DEFINE_string(set, "",
              "True plant parameters, name=value[,name=value...] (e.g. m=1.2 or mu=0.1); the "
              "controller keeps the plan's K, u, x.");
DEFINE_string(disturbance, "none",
              "none | constant:w1,.. | ellipsoid (uniform in W) | ellipsoid:boundary | "
              "noise:a1,.. (band-limited, peak |w_j| = a_j).");
DEFINE_uint64(seed, dirtrel::SimulateFlags().seed,
              "Seed of the random disturbances and parameter samples.");
DEFINE_int32(substeps, dirtrel::SimulateFlags().substeps, "RK4 substeps per knot interval.");
DEFINE_string(sweep, "", "Parameter sweep name:start:stop:step, e.g. mu:0:0.5:0.001.");
DEFINE_int32(samples, 0, "Number of sampled closed-loop runs for the funnel plot (Fig. 2).");
DEFINE_string(sample_parameter, "",
              "Parameter drawn uniformly per sample, name:lo:hi (e.g. m:0.8:1.2).");
DEFINE_bool(compare, false, "Write compare.png: the plans (and their closed loops) overlaid.");
DEFINE_string(gusts, "",
              "Gust Monte Carlo: peak horizontal gust forces in N, comma-separated (e.g. "
              "0.1,0.2,0.3,0.4,0.5); each trial's gust is drawn once and flown by every "
              "solution; needs --problem with obstacles. Writes gusts.csv and gusts.json.");
DEFINE_double(gust_z, dirtrel::SimulateFlags().gust_z, "Gust Monte Carlo: peak vertical gust (N).");
DEFINE_int32(trials, dirtrel::SimulateFlags().trials, "Gust Monte Carlo: trials per amplitude.");
DEFINE_int32(threads, dirtrel::SimulateFlags().threads,
             "Gust Monte Carlo: threads (the results do not depend on it).");
DEFINE_int32(gust_paths, dirtrel::SimulateFlags().gust_paths,
             "Gust Monte Carlo: write the paths of the first K trials to gust_paths.csv.");
DEFINE_double(collision_tolerance, dirtrel::SimulateFlags().collision_tolerance,
              "Gust Monte Carlo: a trial collides when its path comes closer than "
              "-collision_tolerance (m) to an obstacle (default: the problem's solver.tolerance).");
DEFINE_string(out, "out/simulate", "Output directory.");
DEFINE_double(angle_tolerance, dirtrel::SimulateFlags().angle_tolerance,
              "Swing-up success: |wrap(angle(T) - goal)| <= this (rad). This flag or any of "
              "the next three replaces the default verdict (every state within the problem's "
              "simulation.goal_tolerance, default 0.1) by the swing-up criterion.");
DEFINE_double(rate_tolerance, dirtrel::SimulateFlags().rate_tolerance,
              "Swing-up success: |rate(T) - goal| <= this (rad/s).");
DEFINE_string(angle_state, "",
              "Swing-up: states judged as angles (modulo 2 pi), names or indices, "
              "comma-separated, or none (default: the state named theta).");
DEFINE_string(rate_state, "",
              "Swing-up: states judged as rates, names or indices, comma-separated, or none "
              "(default: the state named thetadot).");
DEFINE_string(plugin_dir, "",
              "Robot plugin directories, colon-separated, searched before $DIRTREL_ROBOT_PATH "
              "and the default directory next to this program (../lib/dirtrel/robots).");
DEFINE_string(robot_path, "", "Load the robot from this plugin file instead of by name.");
DEFINE_bool(plot, true, "Write the PNG plots (needs gnuplot).");

int main(int argc, char** argv) {
  return dirtrel::ToolMain(
      argc, argv,
      "simulates a solved plan and its TVLQR controller on the true nonlinear plant\n"
      "  dirtrel_simulate --solution=DIR/solution.json --problem=FILE [--set=m=1.2]\n"
      "                   [--disturbance=noise:2] [--sweep=mu:0:0.5:0.001]\n"
      "                   [--samples=25 --sample_parameter=m:0.8:1.2] [--out=DIR]\n"
      "                   [--gusts=0.1,0.2 --trials=100 --threads=2]\n"
      "exit codes: 0 simulated (a failed swing-up is success=false, still 0), 2 bad input,\n"
      "1 unexpected internal error",
      [] {
        // Every flag is checked before the first run.
        dirtrel::SimulateFlags f;
        f.solution = FLAGS_solution;
        f.labels = FLAGS_labels;
        f.problem = FLAGS_problem;
        f.u_lower = FLAGS_u_lower;
        f.u_upper = FLAGS_u_upper;
        f.goal = FLAGS_goal;
        f.set = FLAGS_set;
        f.disturbance = FLAGS_disturbance;
        f.seed = FLAGS_seed;
        f.substeps = FLAGS_substeps;
        f.sweep = FLAGS_sweep;
        f.samples = FLAGS_samples;
        f.sample_parameter = FLAGS_sample_parameter;
        f.compare = FLAGS_compare;
        f.gusts = FLAGS_gusts;
        f.gust_z = FLAGS_gust_z;
        f.trials = FLAGS_trials;
        f.threads = FLAGS_threads;
        f.gust_paths = FLAGS_gust_paths;
        f.collision_tolerance = FLAGS_collision_tolerance;
        f.collision_tolerance_given =
            !gflags::GetCommandLineFlagInfoOrDie("collision_tolerance").is_default;
        f.out = FLAGS_out;
        f.angle_tolerance = FLAGS_angle_tolerance;
        f.rate_tolerance = FLAGS_rate_tolerance;
        f.angle_tolerance_given =
            !gflags::GetCommandLineFlagInfoOrDie("angle_tolerance").is_default;
        f.rate_tolerance_given = !gflags::GetCommandLineFlagInfoOrDie("rate_tolerance").is_default;
        f.angle_state = FLAGS_angle_state;
        f.rate_state = FLAGS_rate_state;
        f.plugin_dir = FLAGS_plugin_dir;
        f.robot_path = FLAGS_robot_path;
        f.plot = FLAGS_plot;
        const dirtrel::SimulateOptions o = dirtrel::ParseSimulateFlags(f);
        dirtrel::Simulate(o);
        return 0;  // simulated; a failed run is a result, not an error
      });
}
