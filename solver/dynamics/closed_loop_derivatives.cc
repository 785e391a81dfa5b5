#include "solver/dynamics/closed_loop_derivatives.h"

#include "solver/dynamics/linearization_cache.h"
#include "solver/linalg/packed_symmetric.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

std::vector<std::pair<int, int>> PackedIndices(int n) {
  std::vector<std::pair<int, int>> out;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) out.push_back({r, c});
  }
  return out;
}

bool ClosedLoopDerivatives::Compute(const KnotLinearization& e, int nx, int nu, int nw,
                                    const double* packed_P, const Eigen::MatrixXd& R,
                                    bool derivatives) {
  const int nz = nx + nu + nw, ny = nx + nu + 1;
  key = e.y;
  key.insert(key.end(), packed_P, packed_P + PackedSize(nx));
  valid = false;
  has_derivatives = false;
  if (!e.valid || (derivatives && !e.has_derivatives)) return false;
  const Eigen::Map<const RowMajorMatrix> Z(e.Z.data(), nx, nz);
  A = Z.leftCols(nx);
  B = Z.middleCols(nx, nu);
  G = Z.rightCols(nw);
  P = UnpackSymmetric<double>(packed_P, nx);
  const Eigen::MatrixXd BtP = B.transpose() * P;
  const Eigen::LLT<Eigen::MatrixXd> M(R + BtP * B);
  if (M.info() != Eigen::Success) return false;
  K = M.solve(BtP * A);
  Acl = A - B * K;
  W = M.solve(B.transpose());
  valid = true;
  if (!derivatives) return true;
  dA.assign(ny, Eigen::MatrixXd(nx, nx));
  dB.assign(ny, Eigen::MatrixXd(nx, nu));
  dG.assign(ny, Eigen::MatrixXd(nx, nw));
  dK.resize(ny);
  dAcl.resize(ny);
  const Eigen::Map<const RowMajorMatrix> dZ(e.dZ.data(), nx * nz, ny);
  for (int m = 0; m < ny; ++m) {
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < nz; ++k) {
        const double v = dZ(i * nz + k, m);
        if (k < nx) {
          dA[m](i, k) = v;
        } else if (k < nx + nu) {
          dB[m](i, k - nx) = v;
        } else {
          dG[m](i, k - nx - nu) = v;
        }
      }
    }
    const Eigen::MatrixXd dAcl0 = dA[m] - dB[m] * K;
    dK[m] = M.solve(dB[m].transpose() * P * Acl + BtP * dAcl0);
    dAcl[m] = dAcl0 - B * dK[m];
  }
  has_derivatives = true;
  return true;
}

Eigen::MatrixXd ClosedLoopDerivatives::PackedDirectionGain(int a, int b) const {
  Eigen::MatrixXd d = W.col(a) * Acl.row(b);
  if (a != b) d += W.col(b) * Acl.row(a);
  return d;
}

}  // namespace dirtrel
