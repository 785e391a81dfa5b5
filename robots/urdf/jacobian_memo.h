// The last few Jacobians one thread computed, keyed by the robot's state of parameters and the
// point: the solver's autodiff evaluates a residual block in passes of 16 derivative lanes
// (solver/residuals/autodiff.h), and every pass asks the robot for the whole Jacobian at the
// same points again (three passes for the iiwa's dynamics defect, each with the knot and, for
// the midpoint rule, the midpoint). The URDF robot's Jacobian is the expensive part of a
// defect, so the repeats are answered from memory and each point's Jacobian is computed once
// (docs/results.md, "KUKA iiwa" has what that saves).
//
// A key is (version, z) compared exactly: `version` must change whenever anything the result
// depends on changes (UrdfRobot draws a fresh one from a global counter at construction and in
// every SetParameter), so a hit returns exactly what the computation would. thread_local
// storage keeps it safe under Ceres' threads (robot_model.h, THREAD SAFETY).
#ifndef DIRTREL_ROBOTS_URDF_JACOBIAN_MEMO_H_
#define DIRTREL_ROBOTS_URDF_JACOBIAN_MEMO_H_

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

namespace dirtrel {
namespace urdf {

// A version no other robot state has had (never 0).
inline std::uint64_t NewModelVersion() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1);
}

class JacobianMemo {
 public:
  static constexpr int kEntries = 4;  // the knot and the midpoint, with room to spare

  // Copies the stored value and Jacobian for (version, z) into value (nf) and jacobian
  // (nf * nz); false when there is none.
  bool Find(std::uint64_t version, const std::vector<double>& z, double* value,
            double* jacobian) const {
    for (const Entry& e : entries_) {
      if (e.version != version || e.z != z) continue;
      std::copy(e.value.begin(), e.value.end(), value);
      std::copy(e.jacobian.begin(), e.jacobian.end(), jacobian);
      return true;
    }
    return false;
  }

  // Stores a result, replacing the oldest entry.
  void Store(std::uint64_t version, const std::vector<double>& z, const double* value, int nf,
             const double* jacobian) {
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % kEntries;
    e.version = version;
    e.z = z;
    e.value.assign(value, value + nf);
    e.jacobian.assign(jacobian, jacobian + static_cast<size_t>(nf) * z.size());
  }

  // This thread's memo.
  static JacobianMemo& ForThisThread() {
    thread_local JacobianMemo memo;
    return memo;
  }

 private:
  struct Entry {
    std::uint64_t version = 0;  // 0: empty
    std::vector<double> z, value, jacobian;
  };
  std::array<Entry, kEntries> entries_;
  int next_ = 0;
};

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_JACOBIAN_MEMO_H_
