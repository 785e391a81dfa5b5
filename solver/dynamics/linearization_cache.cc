#include "solver/dynamics/linearization_cache.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include <ceres/jet.h>

#include "solver/dynamics/dynamics_memo.h"
#include "solver/dynamics/integrator.h"

namespace dirtrel {
namespace {

constexpr int kLanes = 8;
using Jet1 = ceres::Jet<double, kLanes>;
using Jet2 = ceres::Jet<Jet1, kLanes>;

bool SamePoint(const KnotLinearization& e, const double* x, const double* u, double h, int nx,
               int nu) {
  if (e.y.size() != size_t(nx + nu + 1)) return false;
  for (int j = 0; j < nx; ++j) {
    if (e.y[j] != x[j]) return false;
  }
  for (int j = 0; j < nu; ++j) {
    if (e.y[nx + j] != u[j]) return false;
  }
  return e.y[nx + nu] == h;
}

// Was `c` computed from this linearisation point and P?
bool SameClosedLoop(const ClosedLoopDerivatives& c, const KnotLinearization& e,
                    const double* P_next, int nx) {
  const size_t ny = e.y.size(), np = size_t(nx) * (nx + 1) / 2;
  if (c.key.size() != ny + np) return false;
  for (size_t j = 0; j < ny; ++j) {
    if (c.key[j] != e.y[j]) return false;
  }
  for (size_t j = 0; j < np; ++j) {
    if (c.key[ny + j] != P_next[j]) return false;
  }
  return true;
}

std::atomic<unsigned long long> g_next_cache_id{1};

}  // namespace

LinearizationCache::LinearizationCache(std::shared_ptr<const RobotModel> robot,
                                       Integrator integrator, std::vector<KnotPointers> knots,
                                       int threads)
    : robot_(std::move(robot)),
      integrator_(integrator),
      nx_(robot_->NumStates()),
      nu_(robot_->NumInputs()),
      nw_(robot_->NumDisturbances()),
      knots_(std::move(knots)),
      entries_(knots_.size()),
      closed_entries_(knots_.size()),
      threads_(std::max(1, threads)),
      id_(g_next_cache_id.fetch_add(1)) {}

bool LinearizationCache::Compute(const RobotModel& robot, Integrator integrator,
                                 const double* x, const double* u, double h, bool derivatives,
                                 KnotLinearization* out) {
  const int nx = robot.NumStates(), nu = robot.NumInputs(), nw = robot.NumDisturbances();
  const int nz = nx + nu + nw, ny = nx + nu + 1;
  out->y.assign(x, x + nx);
  out->y.insert(out->y.end(), u, u + nu);
  out->y.push_back(h);
  out->Z.assign(size_t(nx) * nz, 0.0);
  out->valid = false;
  out->has_derivatives = false;
  // Every pass below evaluates the same integrator stages at the same values (only the lanes'
  // seeds differ): the plugin is called once per stage, not once per stage and pass.
  const ScopedDynamicsMemo memo;
  if (!derivatives) {
    // First-order Jets over z = (x, u, w).
    std::vector<Jet1> z(nz), next(nx);
    for (int start = 0; start < nz; start += kLanes) {
      for (int j = 0; j < nz; ++j) {
        z[j] = Jet1(j < nx ? x[j] : (j < nx + nu ? u[j - nx] : 0.0));
        if (j >= start && j < start + kLanes) z[j].v[j - start] = 1.0;
      }
      if (!IntegratorStep<Jet1>(integrator, robot, z.data(), z.data() + nx, z.data() + nx + nu,
                                Jet1(h), next.data())) {
        return false;
      }
      for (int i = 0; i < nx; ++i) {
        for (int j = start; j < std::min(nz, start + kLanes); ++j) {
          out->Z[size_t(i) * nz + j] = next[i].v[j - start];
        }
      }
    }
    out->dZ.clear();
    out->valid = true;
    return true;
  }
  // Nested Jets: outer lanes over z = (x, u, w) give Z, inner lanes over y = (x, u, h) give
  // the derivative of every entry of Z. x and u are shared by z and y: their values carry both
  // an outer and an inner seed.
  out->dZ.assign(size_t(nx) * nz * ny, 0.0);
  std::vector<Jet2> z(nz), next(nx);
  for (int zs = 0; zs < nz; zs += kLanes) {
    for (int ys = 0; ys < ny; ys += kLanes) {
      for (int j = 0; j < nz; ++j) {
        const double value = j < nx ? x[j] : (j < nx + nu ? u[j - nx] : 0.0);
        Jet1 inner(value);
        // z_j for j < nx + nu is also y_j.
        if (j < nx + nu && j >= ys && j < ys + kLanes) inner.v[j - ys] = 1.0;
        z[j] = Jet2(inner);
        if (j >= zs && j < zs + kLanes) z[j].v[j - zs] = Jet1(1.0);
      }
      Jet1 h_inner(h);
      if (ny - 1 >= ys && ny - 1 < ys + kLanes) h_inner.v[ny - 1 - ys] = 1.0;
      const Jet2 hj(h_inner);
      if (!IntegratorStep<Jet2>(integrator, robot, z.data(), z.data() + nx, z.data() + nx + nu,
                                hj, next.data())) {
        return false;
      }
      for (int i = 0; i < nx; ++i) {
        for (int k = zs; k < std::min(nz, zs + kLanes); ++k) {
          const Jet1& zk = next[i].v[k - zs];
          out->Z[size_t(i) * nz + k] = zk.a;
          double* row = out->dZ.data() + (size_t(i) * nz + k) * ny;
          for (int m = ys; m < std::min(ny, ys + kLanes); ++m) row[m] = zk.v[m - ys];
        }
      }
    }
  }
  out->valid = true;
  out->has_derivatives = true;
  return true;
}

void LinearizationCache::PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) {
  const int n = num_knots();
  auto work = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      KnotLinearization& e = entries_[i];
      const KnotPointers& k = knots_[i];
      const bool same = e.valid && SamePoint(e, k.x, k.u, *k.h, nx_, nu_);
      if (!same || (!e.has_derivatives && evaluate_jacobians)) {
        Compute(*robot_, integrator_, k.x, k.u, *k.h, evaluate_jacobians, &e);
      }
      if (closed_loop_ && k.P_next) {
        ClosedLoopDerivatives& c = closed_entries_[i];
        if (!SameClosedLoop(c, e, k.P_next, nx_) || (evaluate_jacobians && !c.has_derivatives)) {
          c.Compute(e, nx_, nu_, nw_, k.P_next, R_, evaluate_jacobians);
        }
      }
    }
  };
  (void)new_evaluation_point;  // SamePoint decides; Ceres may revisit an earlier point.
  if (threads_ <= 1 || n < 8) {
    work(0, n);
  } else {
    std::vector<std::thread> pool;
    const int chunk = (n + threads_ - 1) / threads_;
    for (int t = 1; t < threads_; ++t) {
      const int b = t * chunk, e = std::min(n, b + chunk);
      if (b < e) pool.emplace_back(work, b, e);
    }
    work(0, std::min(n, chunk));
    for (auto& th : pool) th.join();
  }
  prepared_ += n;
}

const KnotLinearization& LinearizationCache::Lookup(int i, const double* x, const double* u,
                                                    double h, bool need_derivatives) const {
  if (i >= 0 && i < num_knots()) {
    const KnotLinearization& e = entries_[i];
    if (e.valid && (e.has_derivatives || !need_derivatives) && SamePoint(e, x, u, h, nx_, nu_)) {
      return e;
    }
  }
  // Computed on the spot, and kept per thread: the four lifted blocks of an interval, evaluated
  // one after another outside Ceres' loop (e.g. the outer loop's violation check), share it.
  // (Keyed by the cache's id, not its address: a new cache may be built where an old one was.)
  thread_local KnotLinearization local;
  thread_local unsigned long long owner = 0;
  if (!(owner == id_ && local.valid && (local.has_derivatives || !need_derivatives) &&
        SamePoint(local, x, u, h, nx_, nu_))) {
    Compute(*robot_, integrator_, x, u, h, need_derivatives, &local);
    owner = id_;
  }
  return local;
}

const ClosedLoopDerivatives& LinearizationCache::LookupClosedLoop(int i, const double* x,
                                                                  const double* u, double h,
                                                                  const double* P_next,
                                                                  const Eigen::MatrixXd& R,
                                                                  bool need_derivatives) const {
  const KnotLinearization& e = Lookup(i, x, u, h, need_derivatives);
  if (closed_loop_ && i >= 0 && i < num_knots() && R.rows() == R_.rows() &&
      R.cols() == R_.cols() && R == R_) {
    const ClosedLoopDerivatives& c = closed_entries_[i];
    if (c.valid && (c.has_derivatives || !need_derivatives) && &e == &entries_[i] &&
        SameClosedLoop(c, e, P_next, nx_)) {
      return c;
    }
  }
  thread_local ClosedLoopDerivatives local;
  thread_local Eigen::MatrixXd local_R;
  thread_local unsigned long long owner = 0;
  if (!(owner == id_ && local.valid && (local.has_derivatives || !need_derivatives) &&
        local_R.rows() == R.rows() && local_R.cols() == R.cols() && local_R == R &&
        SameClosedLoop(local, e, P_next, nx_))) {
    local.Compute(e, nx_, nu_, nw_, P_next, R, need_derivatives);
    local_R = R;
    owner = id_;
  }
  return local;
}

}  // namespace dirtrel
