// The projected LM's KKT system (projected_levenberg_marquardt.h) solved through its
// eliminated quasi-definite form. For the Jacobian [J; C] (free rows, then m constraint rows)
// and H = J'J + mu diag(d),
//     K = [ H + C'C   C' ]          K_delta = [ H + C'C   C'       ]
//         [ C         0  ]                    [ C         -delta I ]
// K_delta [x; v] = [a; b] is solved by eliminating v = (C x - b) / delta:
//     (H + (1 + 1/delta) C'C) x = a + C'b / delta,
// whose matrix (kkt_assembly.h, with mu d on its diagonal) CHOLMOD factors; it is positive
// definite when C has full row rank where H is singular (in DIRTREL: C_p is invertible).
// K_delta differs from K by O(delta); iterative refinement, x <- x + Solve(r - K x) with
// ExactProduct, removes that.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_KKT_SOLVER_H_
#define DIRTREL_SOLVER_CONSTRAINTS_KKT_SOLVER_H_

#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "solver/linalg/crs_view.h"

namespace dirtrel {

class KktSolver {
 public:
  using Jacobian = CrsMap;  // [J; C] as ceres::Problem::Evaluate returns it

  explicit KktSolver(double delta);
  ~KktSolver();
  KktSolver(const KktSolver&) = delete;
  KktSolver& operator=(const KktSolver&) = delete;

  // `eliminated`: the lower triangle of H + (1 + 1/delta) C'C. The pattern is analysed once,
  // on the first call; later calls must have the same pattern. False if CHOLMOD cannot factor
  // it: a zero pivot, or a non-positive one where CHOLMOD chooses a supernodal LL' (large
  // matrices). For small ones it chooses a simplicial LDL', which factors an indefinite
  // matrix too; the LM's step test rejects a step that does not decrease its model.
  bool Factor(const Eigen::SparseMatrix<double>& eliminated);

  // [x; v] = K_delta^-1 [a; b] from the last factorisation; `jacobian` = [J; C], C its last m
  // rows.
  Eigen::VectorXd Solve(const Jacobian& jacobian, Eigen::Index m, const Eigen::VectorXd& ab) const;

  // K [x; v] = [(J'J + mu diag(d) + C'C) x + C'v; C x], from the Jacobian itself: the
  // eliminated matrix holds C'C / delta, too large to subtract again.
  static Eigen::VectorXd ExactProduct(const Jacobian& jacobian, Eigen::Index m, double mu,
                                      const Eigen::VectorXd& d, const Eigen::VectorXd& xv);

 private:
  struct Factorisation;
  double delta_;
  bool analysed_ = false;
  std::unique_ptr<Factorisation> factorisation_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_KKT_SOLVER_H_
