#include "solver/simulation/path_constraints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dirtrel {
namespace {

std::string Name(const std::vector<std::string>& names, int j, const char* kind) {
  return j < static_cast<int>(names.size()) ? std::string(kind) + " '" + names[j] + "'"
                                            : std::string(kind) + " " + std::to_string(j);
}

std::string At(double t) {
  char text[48];
  std::snprintf(text, sizeof text, " at t = %.4g s", t);
  return text;
}

// The largest bound excess of `v` and its index (-1 if none is bounded). An empty side is
// unbounded (a problem file's one-sided bound, before FillDefaults).
double Excess(const Bounds& b, const Eigen::VectorXd& v, int* index) {
  double worst = 0.0;
  *index = -1;
  const Eigen::Index n = std::max(b.lower.size(), b.upper.size());
  for (int j = 0; j < n && j < v.size(); ++j) {
    const double lower = j < b.lower.size() ? b.lower[j] : -kInfinity;
    const double upper = j < b.upper.size() ? b.upper[j] : kInfinity;
    if (!std::isfinite(lower) && !std::isfinite(upper)) continue;
    const double e = std::max({lower - v[j], v[j] - upper, 0.0});
    if (*index < 0 || e > worst || std::isnan(e)) {
      worst = std::isnan(v[j]) ? std::numeric_limits<double>::infinity() : e;
      *index = j;
    }
  }
  return worst;
}

}  // namespace

PathConstraints PathConstraintsOf(const Problem& problem) {
  PathConstraints c;
  c.state_bounds = problem.state_bounds;
  c.input_bounds = problem.input_bounds;
  c.obstacles = problem.obstacles;
  c.knots = problem.knots;
  c.tolerance = problem.solver.tolerance;
  return c;
}

PathReport CheckPath(const PathConstraints& c, const ClosedLoopTrajectory& run,
                     const std::vector<std::string>& state_names,
                     const std::vector<std::string>& input_names) {
  PathReport r;
  const int substeps = std::max(1, run.substeps);
  auto bound = [&](double excess, const std::string& where) {
    r.checked_anything = true;
    if (r.worst_bound_where.empty() || excess > r.worst_bound_excess) {
      r.worst_bound_excess = excess;
      r.worst_bound_where = where;
    }
  };
  for (int k = 0; k < run.NumSamples(); ++k) {
    const Eigen::VectorXd x = run.x.row(k).transpose();
    int j = -1;
    const double excess = Excess(c.state_bounds, x, &j);
    if (j >= 0) bound(excess, Name(state_names, j, "state") + At(run.t[k]));
    const int interval = k / substeps;  // the sample lies on [t_interval, t_interval+1]
    const bool at_knot = k % substeps == 0;
    for (size_t o = 0; o < c.obstacles.size(); ++o) {
      const CircleObstacle& ob = c.obstacles[o];
      const int first = ResolveKnotIndex(ob.first_knot, c.knots);
      const int last = ResolveKnotIndex(ob.last_knot, c.knots);
      const bool in_range = at_knot ? interval >= first && interval <= last
                                    : interval >= first && interval + 1 <= last;
      if (!in_range) continue;
      r.checked_anything = true;
      const double clearance = std::hypot(x[ob.ix] - ob.cx, x[ob.iy] - ob.cy) - ob.radius;
      if (r.clearance_where.empty() || clearance < r.min_obstacle_clearance ||
          std::isnan(clearance)) {
        r.min_obstacle_clearance = clearance;
        r.clearance_where = "obstacle " + std::to_string(o) + At(run.t[k]);
      }
    }
  }
  for (int i = 0; i < run.u.rows(); ++i) {
    int j = -1;
    const double excess = Excess(c.input_bounds, run.u.row(i).transpose(), &j);
    if (run.t.empty()) break;
    const double t = i * substeps < run.NumSamples() ? run.t[i * substeps] : run.t.back();
    if (j >= 0) bound(excess, Name(input_names, j, "input") + At(t));
  }
  char text[160];
  if (!(r.worst_bound_excess <= c.tolerance)) {
    std::snprintf(text, sizeof text, "a bound is exceeded by %.3g (%s)", r.worst_bound_excess,
                  r.worst_bound_where.c_str());
    r.ok = false;
    r.reason = text;
  } else if (!(r.min_obstacle_clearance >= -c.tolerance)) {
    std::snprintf(text, sizeof text, "the path enters an obstacle: clearance %.3g (%s)",
                  r.min_obstacle_clearance, r.clearance_where.c_str());
    r.ok = false;
    r.reason = text;
  }
  return r;
}

}  // namespace dirtrel
