#include "solver/simulation/obstacle_clearance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/error.h"

namespace dirtrel {
namespace {

// The parameter s in [0, 1] of the point of [a, b] closest to c (0 for a point segment).
double ClosestParameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp((c - a).dot(d) / length2, 0.0, 1.0);
}

}  // namespace

double SegmentClearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const CircleObstacle& obstacle) {
  const Eigen::Vector2d c(obstacle.cx, obstacle.cy);
  const Eigen::Vector2d q = a + ClosestParameter(a, b, c) * (b - a);
  return std::hypot(q.x() - c.x(), q.y() - c.y()) - obstacle.radius;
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
    const Eigen::Vector2d c(ob.cx, ob.cy);
    Eigen::Vector2d a(run.x(0, ob.ix), run.x(0, ob.iy));
    // One segment per pair of consecutive samples; a lone sample is the segment [a, a].
    for (int k = std::min(1, samples - 1); k < samples; ++k) {
      const Eigen::Vector2d b(run.x(k, ob.ix), run.x(k, ob.iy));
      const double s = ClosestParameter(a, b, c);
      const Eigen::Vector2d q = a + s * (b - a);
      const double clearance = std::hypot(q.x() - c.x(), q.y() - c.y()) - ob.radius;
      if (result.obstacle < 0 || clearance < result.clearance || std::isnan(clearance)) {
        result.clearance = clearance;
        result.obstacle = static_cast<int>(o);
        const double ta = run.t[std::max(0, k - 1)];
        result.time = ta + s * (run.t[k] - ta);
        if (std::isnan(clearance)) break;
      }
      a = b;
    }
    if (std::isnan(result.clearance)) break;
  }
  result.collides = !(result.clearance >= -tolerance);
  return result;
}

}  // namespace dirtrel
