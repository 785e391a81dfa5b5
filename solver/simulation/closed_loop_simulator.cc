#include "solver/simulation/closed_loop_simulator.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "solver/error.h"
#include "solver/input_limits.h"

namespace dirtrel {
namespace {

bool Evaluate(const RobotModel& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
              const Eigen::VectorXd& w, Eigen::VectorXd* xdot) {
  xdot->resize(x.size());
  const double* w_data = w.size() > 0 ? w.data() : nullptr;
  static const double kNoInput = 0.0;
  const double* u_data = u.size() > 0 ? u.data() : &kNoInput;
  if (!plant.Dynamics(x.data(), u_data, w_data ? w_data : &kNoInput, xdot->data())) return false;
  return xdot->allFinite();
}

}  // namespace

Eigen::MatrixXd ClosedLoopTrajectory::KnotStates() const {
  const int knots = NumKnots();
  Eigen::MatrixXd out(knots, x.cols());
  for (int i = 0; i < knots; ++i) out.row(i) = x.row(i * substeps);
  return out;
}

bool Rk4Step(const RobotModel& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
             const DisturbanceSignal& w, double t, double dt, Eigen::VectorXd* next) {
  Eigen::VectorXd k1, k2, k3, k4;
  const Eigen::VectorXd w_mid = w.At(t + 0.5 * dt);
  if (!Evaluate(plant, x, u, w.At(t), &k1)) return false;
  if (!Evaluate(plant, x + 0.5 * dt * k1, u, w_mid, &k2)) return false;
  if (!Evaluate(plant, x + 0.5 * dt * k2, u, w_mid, &k3)) return false;
  if (!Evaluate(plant, x + dt * k3, u, w.At(t + dt), &k4)) return false;
  *next = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return next->allFinite();
}

ClosedLoopSimulator::ClosedLoopSimulator(const Solution& plan, ClosedLoopOptions options)
    : options_(std::move(options)) {
  const int N = static_cast<int>(plan.x.rows());
  const int nx = static_cast<int>(plan.x.cols());
  const int nu = static_cast<int>(plan.u.cols());
  if (N < 2) throw InputError("closed-loop simulation: the solution has fewer than 2 knots");
  if (plan.u.rows() != N - 1) {
    throw InputError("closed-loop simulation: the solution has " + std::to_string(N) +
                     " knots but " + std::to_string(plan.u.rows()) + " inputs (need N - 1)");
  }
  if (static_cast<int>(plan.K.size()) != N - 1) {
    throw InputError("closed-loop simulation: the solution has " + std::to_string(plan.K.size()) +
                     " TVLQR gains K, need N - 1 = " + std::to_string(N - 1) +
                     "; re-solve it with dirtrel_solve, which writes K");
  }
  for (int i = 0; i < N - 1; ++i) {
    if (plan.K[i].rows() != nu || plan.K[i].cols() != nx) {
      throw InputError("closed-loop simulation: K[" + std::to_string(i) + "] is not nu x nx");
    }
  }
  if (options_.substeps < 1) throw InputError("--substeps must be at least 1");
  const long long values = ((N - 1) * static_cast<long long>(options_.substeps) + 1) * nx;
  if (values > kMaxSimulationValues) {
    throw InputError("--substeps=" + std::to_string(options_.substeps) +
                     " with N = " + std::to_string(N) + " knots and nx = " + std::to_string(nx) +
                     " makes a path of " + std::to_string(values) + " state entries, more than " +
                     std::to_string(kMaxSimulationValues) +
                     " (docs/problem_files.md, \"Input limits\"); give fewer --substeps");
  }
  for (const Eigen::VectorXd* b : {&options_.u_lower, &options_.u_upper}) {
    if (b->size() != 0 && b->size() != nu) {
      throw InputError("closed-loop simulation: input bounds have " + std::to_string(b->size()) +
                       " entries, the robot has nu = " + std::to_string(nu));
    }
  }
  if ((options_.u_lower.size() == 0) != (options_.u_upper.size() == 0)) {
    // One side given: the other is unbounded.
    if (options_.u_lower.size() == 0) {
      options_.u_lower = Eigen::VectorXd::Constant(nu, -INFINITY);
    } else {
      options_.u_upper = Eigen::VectorXd::Constant(nu, INFINITY);
    }
  }
  for (int j = 0; j < options_.u_lower.size(); ++j) {
    if (!(options_.u_lower[j] <= options_.u_upper[j])) {
      throw InputError("closed-loop simulation: input " + std::to_string(j) +
                       " has lower bound above its upper bound");
    }
  }
  times_.resize(N);
  for (int i = 0; i < N; ++i) {
    times_[i] = static_cast<int>(plan.t.size()) == N ? plan.t[i] : i * plan.h;
  }
  for (int i = 0; i + 1 < N; ++i) {
    if (!(times_[i + 1] > times_[i])) {
      throw InputError("closed-loop simulation: the knot times must increase (t[" +
                       std::to_string(i + 1) + "] <= t[" + std::to_string(i) + "])");
    }
  }
  x_nominal_ = plan.x;
  u_nominal_ = plan.u;
  K_ = plan.K;
}

Eigen::VectorXd ClosedLoopSimulator::ControlInput(int i, const Eigen::VectorXd& x) const {
  Eigen::VectorXd u = u_nominal_.row(i).transpose() -
                      K_[i] * (x - x_nominal_.row(i).transpose());
  if (options_.u_lower.size() > 0) {
    u = u.cwiseMax(options_.u_lower).cwiseMin(options_.u_upper);
  }
  return u;
}

ClosedLoopTrajectory ClosedLoopSimulator::Simulate(const RobotModel& plant,
                                                   const DisturbanceSignal& w) const {
  return Simulate(plant, w, x_nominal_.row(0).transpose());
}

ClosedLoopTrajectory ClosedLoopSimulator::Simulate(const RobotModel& plant,
                                                   const DisturbanceSignal& w,
                                                   const Eigen::VectorXd& x0) const {
  const int N = NumKnots();
  const int nx = static_cast<int>(x_nominal_.cols());
  const int nu = static_cast<int>(u_nominal_.cols());
  if (plant.NumStates() != nx || plant.NumInputs() != nu) {
    throw InputError("closed-loop simulation: robot '" + plant.Name() + "' has nx = " +
                     std::to_string(plant.NumStates()) + ", nu = " +
                     std::to_string(plant.NumInputs()) + " but the solution has nx = " +
                     std::to_string(nx) + ", nu = " + std::to_string(nu));
  }
  if (w.size() != plant.NumDisturbances()) {
    throw InputError("closed-loop simulation: the disturbance has " + std::to_string(w.size()) +
                     " channels, robot '" + plant.Name() + "' has nw = " +
                     std::to_string(plant.NumDisturbances()));
  }
  if (x0.size() != nx) throw InputError("closed-loop simulation: x0 must have nx entries");

  const int substeps = options_.substeps;
  ClosedLoopTrajectory run;
  run.substeps = substeps;
  const int samples = (N - 1) * substeps + 1;
  run.t.reserve(samples);
  Eigen::MatrixXd x(samples, nx);
  run.u = Eigen::MatrixXd::Constant(N - 1, nu, NAN);
  Eigen::VectorXd state = x0, next;
  x.row(0) = state.transpose();
  run.t.push_back(times_[0]);
  int written = 1;
  for (int i = 0; i + 1 < N && !run.diverged; ++i) {
    const Eigen::VectorXd u = ControlInput(i, state);
    run.u.row(i) = u.transpose();
    const double dt = (times_[i + 1] - times_[i]) / substeps;
    for (int s = 0; s < substeps; ++s) {
      const double t = times_[i] + s * dt;
      if (!Rk4Step(plant, state, u, w, t, dt, &next)) {
        std::ostringstream message;
        message << "the plant's dynamics were not finite in the RK4 step from t = " << t
                << " s (interval " << i << ")";
        run.diverged = true;
        run.message = message.str();
        break;
      }
      state = next;
      x.row(written++) = state.transpose();
      // The last substep lands on the knot time exactly, not on t_i + substeps dt.
      run.t.push_back(s + 1 == substeps ? times_[i + 1] : times_[i] + (s + 1) * dt);
    }
  }
  run.x = x.topRows(written);
  return run;
}

}  // namespace dirtrel
