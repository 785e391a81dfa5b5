#include "solver/problem_defaults.h"

namespace dirtrel {
namespace {

void FillBounds(int n, Bounds* b) {
  if (b->lower.size() == 0) b->lower = Eigen::VectorXd::Constant(n, -kInfinity);
  if (b->upper.size() == 0) b->upper = Eigen::VectorXd::Constant(n, kInfinity);
}

template <typename Value>
void FillIfEmpty(const Value& value, Value* target) {
  if (target->size() == 0) *target = value;
}

}  // namespace

void ResolveKnotRanges(Problem* p) {
  const auto resolve = [p](int* first, int* last) {
    for (int* knot : {first, last}) {
      const int resolved = ResolveKnotIndex(*knot, p->knots);
      if (resolved >= 0) *knot = resolved;
    }
  };
  for (CircleObstacle& o : p->obstacles) resolve(&o.first_knot, &o.last_knot);
  for (OutputObstacle& o : p->outputs.obstacles) resolve(&o.first_knot, &o.last_knot);
}

void FillDefaults(const RobotModel& robot, Problem* p) {
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  if (p->running.enabled) {
    FillIfEmpty(p->goal, &p->running.x_ref);
    FillIfEmpty<Eigen::VectorXd>(Eigen::VectorXd::Zero(nu), &p->running.u_ref);
  }
  if (p->terminal.enabled) FillIfEmpty(p->goal, &p->terminal.x_ref);
  if (p->robust.defined) {
    FillIfEmpty<Eigen::MatrixXd>(Eigen::MatrixXd::Zero(nx, nx), &p->robust.E1);
    FillIfEmpty(p->lqr.Q, &p->robust.Ql);
    FillIfEmpty(p->lqr.R, &p->robust.Rl);
    FillIfEmpty(p->lqr.QN, &p->robust.QNl);
  }
  FillBounds(nu, &p->input_bounds);
  FillBounds(nx, &p->state_bounds);
  ResolveKnotRanges(p);
}

}  // namespace dirtrel
