// funnel.png: the funnel against sampled closed-loop runs (paper Fig. 2), one row per state.
//
//   +--------------------------------+--------------------------------+
//   | theta    ____/‾‾‾‾   nominal   | theta - nominal   ░░▒▒░░ band  |   left: the states;
//   |        ░░░░░░░░░░░   band      |      . . : . . .  samples      |   right: deviations
//   |        ~~~~~~~~~~~   samples   |                                |   at the knots
//   +--------------------------------+--------------------------------+
//
// The shaded band is x_ij +- sqrt(E_i,jj): the projection of the ellipsoid E_i onto state j
// (its shadow on that axis). The deviations panel shows what the left one cannot at the scale
// of a swing-up: each sample's knot states minus the nominal knots, against +- sqrt(E_i,jj).
//
// Never throws: returns false with a message when it cannot plot (gnuplot missing, no E).
#ifndef DIRTREL_SOLVER_SIMULATION_FUNNEL_PLOT_H_
#define DIRTREL_SOLVER_SIMULATION_FUNNEL_PLOT_H_

#include <string>
#include <vector>

#include "solver/io/gnuplot.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "solver/solution.h"

namespace dirtrel {

// The gnuplot script and the data files that PlotFunnel renders: what each panel plots, so
// that a test can check the data of every panel without reading the image.
struct FunnelPlotScript {
  std::string script;
  std::vector<GnuplotDataFile> files;  // funnel.dat, samples.dat, deviations.dat
};

// Builds the job; false (with `why`) when the plan has no funnel E.
bool FunnelPlotJob(const Solution& plan, const std::vector<ClosedLoopTrajectory>& samples,
                   const std::string& title, FunnelPlotScript* job, std::string* why);

bool PlotFunnel(const Solution& plan, const std::vector<ClosedLoopTrajectory>& samples,
                const std::string& title, const std::string& png_path, std::string* message);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_FUNNEL_PLOT_H_
