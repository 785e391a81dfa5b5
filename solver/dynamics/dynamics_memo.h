// A short-lived memo of a plugin's derivatives, for evaluations that call the plugin at the
// same point several times: a Jacobian of more columns than one pass of Jets holds (each pass
// runs the functor again, at the same values), and a Hessian taken in pairs of lane chunks
// (nested_jet_hessian.h). Inside a ScopedDynamicsMemo the Jet bridge (dynamics_bridge.h) keeps
// the last kMemoEntries plugin results of this thread, keyed by the robot and the exact point
// z = (x, u, w); a call at a kept point reuses them instead of calling the plugin. Outside a
// scope nothing is kept.
//
// Invariant: within one scope the robot's parameters do not change (a scope spans the
// evaluation of one residual block at one set of parameter values), so a kept result is the
// plugin's result at that point, bit for bit.
#ifndef DIRTREL_SOLVER_DYNAMICS_DYNAMICS_MEMO_H_
#define DIRTREL_SOLVER_DYNAMICS_DYNAMICS_MEMO_H_

#include <array>
#include <cstddef>
#include <cstring>
#include <vector>

#include "dirtrel/robot_model.h"

namespace dirtrel {

namespace bridge_detail {

// Two stages per step for the midpoint rule, four for RK4.
constexpr size_t kMemoEntries = 4;

struct MemoEntry {
  const RobotModel* robot = nullptr;  // null: empty
  int order = 0;                      // 1: f and its Jacobian; 2: also the Hessian
  std::vector<double> z, f, jacobian, hessian;
};

struct Memo {
  int depth = 0;  // open scopes on this thread
  std::array<MemoEntry, kMemoEntries> entries;
  size_t next = 0;  // the entry the next store overwrites
};

inline Memo& ThreadMemo() {
  thread_local Memo memo;
  return memo;
}

// f (nx), its Jacobian (nx x nz, row-major) and, for order 2, its Hessian (nx blocks of
// nz x nz, row-major) at z, from the memo when a scope is open and the point is kept, else
// from the plugin (kept if a scope is open). The pointers stay valid until the next call on
// this thread. False if the plugin reports failure.
inline bool PluginDerivatives(const RobotModel& robot, const std::vector<double>& z, int order,
                              const double** f, const double** jacobian, const double** hessian) {
  Memo& memo = ThreadMemo();
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  const size_t nz = z.size();
  if (memo.depth > 0) {
    for (const MemoEntry& e : memo.entries) {
      // Bit for bit: -0.0 and 0.0 compare equal, but a plugin may tell them apart (atan2).
      if (e.robot == &robot && e.order >= order && e.z.size() == nz &&
          std::memcmp(e.z.data(), z.data(), nz * sizeof(double)) == 0) {
        *f = e.f.data();
        *jacobian = e.jacobian.data();
        if (hessian) *hessian = e.hessian.data();
        return true;
      }
    }
  }
  // Computed into the next memo entry (inside a scope) or into this thread's own buffers.
  thread_local MemoEntry unkept;
  MemoEntry& e = memo.depth > 0 ? memo.entries[memo.next] : unkept;
  e.robot = nullptr;
  if (memo.depth > 0) e.z = z;  // the key
  e.f.resize(size_t(nx));
  e.jacobian.resize(size_t(nx) * nz);
  const double* x = z.data();
  bool ok = false;
  if (order >= 2) {
    e.hessian.resize(size_t(nx) * nz * nz);
    ok = robot.Hessian(x, x + nx, x + nx + nu, e.f.data(), e.jacobian.data(), e.hessian.data());
  } else {
    ok = robot.Jacobian(x, x + nx, x + nx + nu, e.f.data(), e.jacobian.data());
  }
  if (!ok) return false;
  if (memo.depth > 0) {
    e.robot = &robot;
    e.order = order;
    memo.next = (memo.next + 1) % kMemoEntries;
  }
  *f = e.f.data();
  *jacobian = e.jacobian.data();
  if (hessian) *hessian = e.hessian.data();
  return true;
}

}  // namespace bridge_detail

// Keeps the plugin's results on this thread while it lives (scopes nest; the memo empties
// when the outermost one ends).
class ScopedDynamicsMemo {
 public:
  ScopedDynamicsMemo() { ++bridge_detail::ThreadMemo().depth; }
  ~ScopedDynamicsMemo() {
    bridge_detail::Memo& memo = bridge_detail::ThreadMemo();
    if (--memo.depth == 0) {
      for (bridge_detail::MemoEntry& e : memo.entries) e.robot = nullptr;
    }
  }
  ScopedDynamicsMemo(const ScopedDynamicsMemo&) = delete;
  ScopedDynamicsMemo& operator=(const ScopedDynamicsMemo&) = delete;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_DYNAMICS_MEMO_H_
