#include "solver/problem_defaults.h"

namespace dirtrel {
namespace {

void FillBounds(int n, Bounds* b) {
  if (b->lower.size() == 0) b->lower = Eigen::VectorXd::Constant(n, -kInfinity);
  if (b->upper.size() == 0) b->upper = Eigen::VectorXd::Constant(n, kInfinity);
}

}  // namespace

void ResolveKnotRanges(Problem* p) {
  for (CircleObstacle& o : p->obstacles) {
    for (int* knot : {&o.first_knot, &o.last_knot}) {
      const int resolved = ResolveKnotIndex(*knot, p->knots);
      if (resolved >= 0) *knot = resolved;
    }
  }
}

void FillRobotDefaults(const RobotModel& robot, Problem* p) {
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  if (p->robust.defined && p->robust.E1.size() == 0) p->robust.E1 = Eigen::MatrixXd::Zero(nx, nx);
  if (p->running.enabled && p->running.u_ref.size() == 0) p->running.u_ref = Eigen::VectorXd::Zero(nu);
  if (p->running.enabled && p->running.x_ref.size() == 0) p->running.x_ref = p->goal;
  if (p->terminal.enabled && p->terminal.x_ref.size() == 0) p->terminal.x_ref = p->goal;
  FillBounds(nu, &p->input_bounds);
  FillBounds(nx, &p->state_bounds);
  ResolveKnotRanges(p);
}

}  // namespace dirtrel
