// WeightedHessian of a templated residual functor by nested forward mode:
//
//   y_j = (y0_j + e_l [j = q + l] t_l) + e_k [j = p + k] s_k,   r(y).v[k].v[l] = d^2 r / dy_{p+k}
//   dy_{q+l}
//
// with Jet<Jet<double, L>, L>: the outer lanes s_k seed the chunk of coordinates starting at p,
// the inner lanes t_l the chunk starting at q. One functor run per pair of chunks q >= p gives
// that block of H and, by symmetry, its mirror: ceil(n / L) (ceil(n / L) + 1) / 2 runs. The
// runs evaluate the same point, so the plugin's Hessian is computed once for all of them
// (dynamics_memo.h).
//
// Include it only where a functor's Hessian is made (dynamics_defect_hessian.cc): the nested
// Jets are large.
#ifndef DIRTREL_SOLVER_RESIDUALS_NESTED_JET_HESSIAN_H_
#define DIRTREL_SOLVER_RESIDUALS_NESTED_JET_HESSIAN_H_

#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include <ceres/jet.h>

#include "solver/dynamics/dynamics_memo.h"
#include "solver/residuals/weighted_hessian.h"

namespace dirtrel {

template <class Functor>
class NestedJetHessian : public WeightedHessian {
 public:
  static constexpr int kLanes = 8;
  using Jet1 = ceres::Jet<double, kLanes>;
  using Jet2 = ceres::Jet<Jet1, kLanes>;

  explicit NestedJetHessian(Functor functor) : functor_(std::move(functor)) {}

  bool Evaluate(double const* const* parameters, const double* w,
                Eigen::MatrixXd* hessian) const override {
    const std::vector<int> sizes = functor_.ParameterBlockSizes();
    const int n = std::accumulate(sizes.begin(), sizes.end(), 0);
    const int m = functor_.NumResiduals();
    std::vector<double> y0;
    y0.reserve(size_t(n));
    for (size_t b = 0; b < sizes.size(); ++b) {
      y0.insert(y0.end(), parameters[b], parameters[b] + sizes[b]);
    }
    std::vector<Jet2> y(static_cast<size_t>(n)), r(static_cast<size_t>(m));
    std::vector<const Jet2*> blocks(sizes.size());
    for (size_t b = 0, at = 0; b < sizes.size(); at += size_t(sizes[b]), ++b) {
      blocks[b] = y.data() + at;
    }
    hessian->setZero(n, n);
    const ScopedDynamicsMemo memo;
    for (int p = 0; p < n; p += kLanes) {
      for (int q = p; q < n; q += kLanes) {
        for (int j = 0; j < n; ++j) {
          Jet1 inner(y0[size_t(j)]);
          if (j >= q && j < q + kLanes) inner.v[j - q] = 1.0;
          y[size_t(j)] = Jet2(inner);
          if (j >= p && j < p + kLanes) y[size_t(j)].v[j - p] = Jet1(1.0);
        }
        if (!functor_(blocks.data(), r.data())) return false;
        for (int k = 0; k < kLanes && p + k < n; ++k) {
          for (int l = 0; l < kLanes && q + l < n; ++l) {
            double v = 0.0;
            for (int i = 0; i < m; ++i) v += w[i] * r[size_t(i)].v[k].v[l];
            if (!std::isfinite(v)) return false;
            (*hessian)(p + k, q + l) = v;
            (*hessian)(q + l, p + k) = v;
          }
        }
      }
    }
    return true;
  }

 private:
  Functor functor_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_NESTED_JET_HESSIAN_H_
