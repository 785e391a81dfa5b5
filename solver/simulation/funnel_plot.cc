#include "solver/simulation/funnel_plot.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "solver/io/gnuplot.h"
#include "solver/simulation/gnuplot_datum.h"

namespace dirtrel {

bool FunnelPlotJob(const Solution& plan, const std::vector<ClosedLoopTrajectory>& samples,
                   const std::string& title, FunnelPlotScript* job, std::string* why) {
  const int N = static_cast<int>(plan.x.rows());
  const int nx = static_cast<int>(plan.x.cols());
  if (N == 0 || static_cast<int>(plan.E.size()) != N) {
    if (why != nullptr) *why = "the solution has no funnel E (solve with robust.D)";
    return false;
  }
  // funnel.dat: t, then per state: nominal, lower, upper.
  std::string funnel = "# t (x lo hi)...\n";
  for (int i = 0; i < N; ++i) {
    funnel += GnuplotDatum(static_cast<int>(plan.t.size()) == N ? plan.t[i] : i * plan.h);
    for (int j = 0; j < nx; ++j) {
      const double r = std::sqrt(std::max(0.0, plan.E[i](j, j)));
      funnel += " " + GnuplotDatum(plan.x(i, j)) + " " + GnuplotDatum(plan.x(i, j) - r) + " " +
                GnuplotDatum(plan.x(i, j) + r);
    }
    funnel += "\n";
  }
  // samples.dat: every run, one block each (a blank line breaks the line between runs);
  // deviations.dat: each run's knot states minus the nominal, one block per run.
  std::string runs = "# t x...\n", deviations = "# t dx...\n";
  for (const ClosedLoopTrajectory& run : samples) {
    for (int k = 0; k < run.NumSamples(); ++k) {
      runs += GnuplotDatum(run.t[k]);
      for (int j = 0; j < nx; ++j) runs += " " + GnuplotDatum(run.x(k, j));
      runs += "\n";
      if (run.substeps > 0 && k % run.substeps == 0 && k / run.substeps < N) {
        const int i = k / run.substeps;
        deviations += GnuplotDatum(run.t[k]);
        for (int j = 0; j < nx; ++j) deviations += " " + GnuplotDatum(run.x(k, j) - plan.x(i, j));
        deviations += "\n";
      }
    }
    runs += "\n";
    deviations += "\n";
  }
  const int height = std::max(600, 300 * nx);
  std::string s;
  s += "set terminal pngcairo size 1400," + std::to_string(height) +
       " noenhanced font 'Sans,10'\n";
  s += "set output " + GnuplotQuote(kGnuplotPngName) + "\n";
  s += "set datafile missing '?'\nset grid\nset autoscale xfix\n";
  s += "set offsets 0, 0, graph 0.05, graph 0.05\n";
  s += "set multiplot layout " + std::to_string(nx) + ",2 rowsfirst title " +
       GnuplotQuote(title) + "\n";
  for (int j = 0; j < nx; ++j) {
    const std::string name =
        j < static_cast<int>(plan.state_names.size()) ? plan.state_names[j] : "x" + std::to_string(j);
    s += j + 1 == nx ? "set xlabel 'time (s)'\n" : "unset xlabel\n";
    s += j == 0 ? "set key top left\n" : "set key off\n";
    // funnel.dat holds 3 columns per state after t; samples.dat and deviations.dat hold one.
    const std::string c = std::to_string(2 + 3 * j);
    const std::string lo = std::to_string(3 + 3 * j), hi = std::to_string(4 + 3 * j);
    const std::string sample_column = std::to_string(2 + j);
    // Left: the states themselves.
    s += "set ylabel " + GnuplotQuote(name) + "\n";
    s += "plot 'funnel.dat' using 1:" + lo + ":" + hi +
         " with filledcurves fs transparent solid 0.3 noborder lc rgb '#1f77b4' title "
         "'nominal +- sqrt(E_jj)'";
    s += ", 'funnel.dat' using 1:" + c + " with lines lw 2 lc rgb '#1f77b4' title 'nominal'";
    s += ", 'samples.dat' using 1:" + sample_column +
         " with lines lw 1 lc rgb '#b0d62728' title 'closed-loop samples'\n";
    // Right: deviations from the nominal at the knots, against the band +- sqrt(E_jj).
    s += "set ylabel " + GnuplotQuote(name + " - nominal (at the knots)") + "\n";
    s += "plot 'funnel.dat' using 1:($" + lo + "-$" + c + "):($" + hi + "-$" + c +
         ") with filledcurves fs transparent solid 0.3 noborder lc rgb '#1f77b4' title "
         "'+- sqrt(E_jj)'";
    s += ", 'deviations.dat' using 1:" + sample_column +
         " with linespoints lw 1 pt 7 ps 0.4 lc rgb '#b0d62728' title 'samples'\n";
  }
  s += "unset multiplot\nunset output\n";
  job->script = std::move(s);
  job->files = {{"funnel.dat", funnel}, {"samples.dat", runs}, {"deviations.dat", deviations}};
  return true;
}

bool PlotFunnel(const Solution& plan, const std::vector<ClosedLoopTrajectory>& samples,
                const std::string& title, const std::string& png_path, std::string* message) {
  FunnelPlotScript job;
  std::string why;
  if (!FunnelPlotJob(plan, samples, title, &job, &why)) {
    if (message != nullptr) *message = png_path + ": no plot: " + why;
    return false;
  }
  return RenderGnuplotPng(job.script, job.files, png_path, message);
}

}  // namespace dirtrel
