#include "solver/output_report.h"

#include <cmath>
#include <sstream>

#include "common/format_number.h"
#include "solver/dynamics/output_bridge.h"
#include "solver/residuals/output_obstacle_geometry.h"
#include "solver/transcription/output_transcription.h"

namespace dirtrel {
namespace {

std::string Vector(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (int i = 0; i < v.size(); ++i) out += (i ? ", " : "") + FormatNumber(v[i]);
  return out + "]";
}

const char* ShapeName(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::kSphere:
      return "sphere";
    case ObstacleShape::kBox:
      return "box";
    case ObstacleShape::kHalfSpace:
      return "half-space";
  }
  return "";
}

}  // namespace

std::vector<std::string> DescribeOutputTerms(const Problem& problem,
                                             const std::shared_ptr<const RobotOutputs>& outputs,
                                             const Eigen::MatrixXd& x) {
  std::vector<std::string> lines;
  const OutputTerms& t = problem.outputs;
  if (t.empty() || x.rows() == 0) return lines;
  const int N = static_cast<int>(x.rows()), nx = static_cast<int>(x.cols());
  // h(x_i), or an empty vector when it cannot be evaluated.
  const auto at = [&](const OutputFunction& h, int i) {
    const Eigen::VectorXd xi = x.row(i).transpose();
    Eigen::VectorXd y(h.size);
    if (!EvaluateOutput(h, xi.data(), y.data())) return Eigen::VectorXd();
    return y;
  };
  const auto resolve = [&](const std::string& name) { return ResolveOutput(outputs, nx, name); };
  for (const OutputEquality& e : t.terminal_equalities) {
    const Eigen::VectorXd y = at(resolve(e.output), N - 1);
    if (y.size() == 0) {
      lines.push_back("terminal " + e.output + ": cannot be evaluated");
      continue;
    }
    lines.push_back("terminal " + e.output + " = " + Vector(y) + " (required " + Vector(e.value) +
                    "; error " + FormatNumber((y - e.value).norm()) + ")");
  }
  for (const OutputCost& c : t.terminal_costs) {
    const Eigen::VectorXd y = at(resolve(c.output), N - 1);
    if (y.size() == 0) continue;
    const Eigen::VectorXd e = c.ref.size() > 0 ? Eigen::VectorXd(y - c.ref) : y;
    lines.push_back("terminal cost on " + c.output + ": y = " + Vector(y) +
                    ", 1/2 e'We = " + FormatNumber(0.5 * e.dot(c.W * e)));
  }
  for (size_t k = 0; k < t.obstacles.size(); ++k) {
    const OutputObstacle& o = t.obstacles[k];
    const OutputFunction h = resolve(o.output);
    const int last = o.last_knot < 0 ? N - 1 : std::min(o.last_knot, N - 1);
    double smallest = INFINITY;
    int where = -1;
    Eigen::VectorXd y_at;
    for (int i = o.first_knot; i <= last; ++i) {
      const Eigen::VectorXd y = at(h, i);
      if (y.size() == 0) continue;
      const double g = ObstacleValue(o, y.data());
      if (g < smallest) {
        smallest = g;
        where = i;
        y_at = y;
      }
    }
    std::string line = "output obstacle " + std::to_string(k) + " (" + o.output + ", " +
                       ShapeName(o.shape) + "): smallest g " + FormatNumber(smallest) +
                       " at knot " + std::to_string(where);
    if (o.shape == ObstacleShape::kSphere && where >= 0) {
      line += " (|y - c| - r = " + FormatNumber((y_at - o.center).norm() - o.radius) + ")";
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace dirtrel
