#include "solver/simulation/obstacle_clearance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/error.h"

namespace dirtrel {
namespace {

// The point of [a, b] closest to the obstacle's centre: its parameter s in [0, 1] (0 for a
// point segment) and its clearance |q - c| - r.
struct ClosestPoint {
  double s = 0.0;
  double clearance = 0.0;
};
ClosestPoint Closest(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const CircleObstacle& obstacle) {
  const Eigen::Vector2d c(obstacle.cx, obstacle.cy);
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  ClosestPoint p;
  if (length2 > 0.0) p.s = std::clamp((c - a).dot(d) / length2, 0.0, 1.0);
  const Eigen::Vector2d q = a + p.s * d;
  p.clearance = std::hypot(q.x() - c.x(), q.y() - c.y()) - obstacle.radius;
  return p;
}

}  // namespace

double SegmentClearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const CircleObstacle& obstacle) {
  return Closest(a, b, obstacle).clearance;
}

ObstacleClearance PathClearance(const std::vector<CircleObstacle>& obstacles,
                                const ClosedLoopTrajectory& run, double tolerance) {
  ObstacleClearance result;
  const int samples = run.NumSamples();
  if (samples == 0 || obstacles.empty()) return result;
  for (size_t o = 0; o < obstacles.size(); ++o) {
    const CircleObstacle& ob = obstacles[o];
    if (ob.ix < 0 || ob.iy < 0 || ob.ix >= run.x.cols() || ob.iy >= run.x.cols()) {
      throw InputError("obstacle " + std::to_string(o) + " is on states " + std::to_string(ob.ix) +
                       ", " + std::to_string(ob.iy) + " but the run has " +
                       std::to_string(run.x.cols()) + " states; check the problem's obstacles");
    }
    Eigen::Vector2d a(run.x(0, ob.ix), run.x(0, ob.iy));
    // One segment per pair of consecutive samples; a lone sample is the segment [a, a].
    for (int k = std::min(1, samples - 1); k < samples; ++k) {
      const Eigen::Vector2d b(run.x(k, ob.ix), run.x(k, ob.iy));
      const ClosestPoint p = Closest(a, b, ob);
      if (result.obstacle < 0 || p.clearance < result.clearance || std::isnan(p.clearance)) {
        result.clearance = p.clearance;
        result.obstacle = static_cast<int>(o);
        const double ta = run.t[std::max(0, k - 1)];
        result.time = ta + p.s * (run.t[k] - ta);
        if (std::isnan(p.clearance)) break;
      }
      a = b;
    }
    if (std::isnan(result.clearance)) break;
  }
  result.collides = !(result.clearance >= -tolerance);
  return result;
}

}  // namespace dirtrel
