// funnel.png's data (solver/simulation/funnel_plot.h): for every panel, the column that the
// script plots from each data file holds that panel's state. Before, the left panels read
// samples.dat at funnel.dat's column 2 + 3 j, so the second state's panel showed the fourth
// state's samples. The image itself is not read: the script and the data are.
#include "solver/simulation/funnel_plot.h"

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace dirtrel {
namespace {

constexpr int kN = 3, kNx = 4, kSubsteps = 2;

// State j of the plan at knot i is 10 j + i; a sample's state j at substep k is 10 j + 0.5 k
// + 0.25: every state has its own range, so a wrong column cannot match by chance.
Solution Plan() {
  Solution s;
  s.N = kN;
  s.h = 1.0;
  s.t = {0.0, 1.0, 2.0};
  s.x.resize(kN, kNx);
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kNx; ++j) s.x(i, j) = 10.0 * j + i;
  }
  for (int i = 0; i < kN; ++i) s.E.push_back(0.01 * Eigen::MatrixXd::Identity(kNx, kNx));
  s.state_names = {"a", "b", "c", "d"};
  return s;
}

ClosedLoopTrajectory Sample() {
  ClosedLoopTrajectory run;
  run.substeps = kSubsteps;
  const int m = (kN - 1) * kSubsteps + 1;
  run.x.resize(m, kNx);
  for (int k = 0; k < m; ++k) {
    run.t.push_back(0.5 * k);
    for (int j = 0; j < kNx; ++j) run.x(k, j) = 10.0 * j + 0.5 * k + 0.25;
  }
  return run;
}

// Column `column` (1-based) of every data row of `text` (comments and blank lines skipped).
std::vector<double> Column(const std::string& text, int column) {
  std::vector<double> values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v = 0.0;
    for (int c = 1; c <= column; ++c) fields >> v;
    values.push_back(v);
  }
  return values;
}

const std::string& File(const FunnelPlotScript& job, const std::string& name) {
  for (const GnuplotDataFile& f : job.files) {
    if (f.name == name) return f.contents;
  }
  ADD_FAILURE() << "no data file " << name;
  static const std::string kEmpty;
  return kEmpty;
}

// The `plot` commands of the script, in order: left and right panel of state 0, then 1, ...
std::vector<std::string> PlotCommands(const std::string& script) {
  std::vector<std::string> plots;
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("plot ", 0) == 0) plots.push_back(line);
  }
  return plots;
}

// The column that `command` plots from `file` with a plain "using 1:<column>", or -1.
int PlainColumn(const std::string& command, const std::string& file) {
  const std::regex pattern("'" + file + "' using 1:([0-9]+) ");
  std::smatch m;
  return std::regex_search(command, m, pattern) ? std::stoi(m[1]) : -1;
}

// PlainColumn, failing the test if `command` does not plot `file` that way.
int PlottedColumn(const std::string& command, const std::string& file) {
  const int column = PlainColumn(command, file);
  EXPECT_GT(column, 1) << "'" << file << "' not plotted with using 1:<column> in: " << command;
  return column;
}

TEST(FunnelPlot, EveryPanelPlotsItsOwnStatesData) {
  const Solution plan = Plan();
  const std::vector<ClosedLoopTrajectory> samples = {Sample()};
  FunnelPlotScript job;
  std::string why;
  ASSERT_TRUE(FunnelPlotJob(plan, samples, "test", &job, &why)) << why;
  const std::vector<std::string> plots = PlotCommands(job.script);
  ASSERT_EQ(plots.size(), 2u * kNx);
  for (int j = 0; j < kNx; ++j) {
    SCOPED_TRACE("state " + std::to_string(j));
    const std::string& left = plots[2 * j];
    const std::string& right = plots[2 * j + 1];
    // Left panel: the nominal from funnel.dat and the sampled runs from samples.dat.
    const std::vector<double> nominal = Column(File(job, "funnel.dat"), PlottedColumn(left, "funnel.dat"));
    ASSERT_EQ(nominal.size(), size_t{kN});
    for (int i = 0; i < kN; ++i) EXPECT_EQ(nominal[i], plan.x(i, j)) << "knot " << i;
    const std::vector<double> runs = Column(File(job, "samples.dat"), PlottedColumn(left, "samples.dat"));
    ASSERT_EQ(runs.size(), samples[0].t.size());
    for (size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(runs[k], samples[0].x(k, j)) << "sample " << k;
    // Right panel: each knot's deviation from the nominal (values chosen to be exact).
    const std::vector<double> deviations =
        Column(File(job, "deviations.dat"), PlottedColumn(right, "deviations.dat"));
    ASSERT_EQ(deviations.size(), size_t{kN});
    for (int i = 0; i < kN; ++i) {
      EXPECT_EQ(deviations[i], samples[0].x(i * kSubsteps, j) - plan.x(i, j)) << "knot " << i;
    }
  }
}

TEST(FunnelPlot, NoFunnelIsAnExplainedFailure) {
  Solution plan = Plan();
  plan.E.clear();
  FunnelPlotScript job;
  std::string why;
  EXPECT_FALSE(FunnelPlotJob(plan, {Sample()}, "test", &job, &why));
  EXPECT_NE(why.find("no funnel E"), std::string::npos) << why;
}

}  // namespace
}  // namespace dirtrel
