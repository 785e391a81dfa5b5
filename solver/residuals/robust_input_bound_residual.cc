#include "solver/residuals/robust_input_bound_residual.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "solver/residuals/analytic_jacobian.h"
#include "solver/dynamics/closed_loop_derivatives.h"

namespace dirtrel {

RobustInputBoundCostFunction::RobustInputBoundCostFunction(
    std::shared_ptr<const LinearizationCache> cache, int knot, Eigen::MatrixXd R,
    const Bounds& bounds, RobustRule rule, int columns, double eps)
    : RobustInputBoundResidual(std::move(cache), knot, std::move(R), bounds, rule, columns, eps) {
  *mutable_parameter_block_sizes() = ParameterBlockSizes();
  set_num_residuals(NumResiduals());
}

bool RobustInputBoundCostFunction::Evaluate(double const* const* p, double* residual,
                                            double** jac) const {
  const int nx = cache_->nx(), nu = cache_->nu(), ny = cache_->ny(), c = columns_;
  const int np = PackedSize(nx), rows = num_residuals();
  const bool want_y = WantsYJacobian(jac);
  const ClosedLoopDerivatives& cl = BlockClosedLoop(*cache_, knot_, p, R_, want_y);
  if (!cl.valid) return false;
  const Eigen::Map<const RowMajorMatrix> S(p[4], nx, c);
  const Eigen::MatrixXd F = cl.K * S;  // nu x c
  const double* u = p[1];
  const bool paper = rule_ == RobustRule::kPaper;

  // Value, and the map dF -> d g (one column of the Jacobian).
  Eigen::MatrixXd U, denom, V;
  Eigen::VectorXd norms;
  if (paper) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F * F.transpose());
    U = eig.eigenvectors();
    const Eigen::VectorXd s = (eig.eigenvalues().array().max(0.0) + eps_ * eps_).sqrt();
    V = U * (s.array() - eps_).matrix().asDiagonal() * U.transpose();
    denom.resize(nu, nu);
    for (int j = 0; j < nu; ++j) {
      for (int k = 0; k < nu; ++k) denom(j, k) = s[j] + s[k];
    }
  } else {
    norms = ((F.rowwise().squaredNorm().array() + eps_ * eps_).sqrt()).matrix();
  }
  int k = 0;
  for (const BoundTerm& t : terms_) {
    if (paper) {
      for (int col = 0; col < nu; ++col) {
        for (double sigma : {1.0, -1.0}) {
          residual[k++] = t.sign * (u[t.index] + sigma * V(t.index, col) - t.bound);
        }
      }
    } else {
      residual[k++] = t.sign * (u[t.index] - t.bound) - (norms[t.index] - eps_);
    }
  }
  if (!jac) return true;

  Eigen::VectorXd column(rows);
  // d g for a perturbation dF of F (u fixed).
  auto spread_column = [&](const Eigen::MatrixXd& dF) {
    int r = 0;
    if (paper) {
      const Eigen::MatrixXd dM = dF * F.transpose() + F * dF.transpose();
      const Eigen::MatrixXd dV = U * (U.transpose() * dM * U).cwiseQuotient(denom) * U.transpose();
      for (const BoundTerm& t : terms_) {
        for (int col = 0; col < nu; ++col) {
          for (double sigma : {1.0, -1.0}) column[r++] = t.sign * sigma * dV(t.index, col);
        }
      }
    } else {
      for (const BoundTerm& t : terms_) {
        column[r++] = -F.row(t.index).dot(dF.row(t.index)) / norms[t.index];
      }
    }
  };
  if (want_y) {
    for (int m = 0; m < ny; ++m) {
      const YDirection dir = YDirectionOf(m, nx, nu);
      if (!jac[dir.block]) continue;
      spread_column(cl.dK[m] * S);
      if (dir.block == 1) {  // u also enters g directly
        int r = 0;
        for (const BoundTerm& t : terms_) {
          const int reps = paper ? 2 * nu : 1;
          for (int q = 0; q < reps; ++q, ++r) {
            if (t.index == dir.column) column[r] += t.sign;
          }
        }
      }
      SetColumn(jac[dir.block], rows, dir.block == 0 ? nx : (dir.block == 1 ? nu : 1),
                dir.column, column);
    }
  }
  if (jac[3]) {
    const auto packed = PackedIndices(nx);
    for (int q = 0; q < np; ++q) {
      spread_column(cl.PackedDirectionGain(packed[q].first, packed[q].second) * S);
      SetColumn(jac[3], rows, np, q, column);
    }
  }
  if (jac[4]) {
    Eigen::MatrixXd dF = Eigen::MatrixXd::Zero(nu, c);
    for (int kk = 0; kk < nx; ++kk) {
      for (int col = 0; col < c; ++col) {
        dF.setZero();
        dF.col(col) = cl.K.col(kk);  // d(K S) / d S(kk, col)
        spread_column(dF);
        SetColumn(jac[4], rows, nx * c, kk * c + col, column);
      }
    }
  }
  return true;
}

}  // namespace dirtrel
