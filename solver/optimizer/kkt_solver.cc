#include "solver/optimizer/kkt_solver.h"

#include <Eigen/CholmodSupport>

namespace dirtrel {

struct KktSolver::Factorisation {
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
};

KktSolver::KktSolver(double delta)
    : delta_(delta), factorisation_(std::make_unique<Factorisation>()) {}

KktSolver::~KktSolver() = default;

bool KktSolver::Factor(const Eigen::SparseMatrix<double>& eliminated) {
  if (!analysed_) {
    factorisation_->cholesky.analyzePattern(eliminated);
    analysed_ = true;
  }
  factorisation_->cholesky.factorize(eliminated);
  return factorisation_->cholesky.info() == Eigen::Success;
}

Eigen::VectorXd KktSolver::Solve(const Jacobian& jacobian, Eigen::Index m,
                                 const Eigen::VectorXd& ab) const {
  const auto C = jacobian.bottomRows(m);
  const Eigen::Index n = jacobian.cols();
  Eigen::VectorXd xv(n + m);
  xv.head(n) = factorisation_->cholesky.solve(ab.head(n) + (C.transpose() * ab.tail(m)) / delta_);
  xv.tail(m) = (C * xv.head(n) - ab.tail(m)) / delta_;
  return xv;
}

Eigen::VectorXd KktSolver::ExactProduct(const Jacobian& jacobian, Eigen::Index m, double mu,
                                        const Eigen::VectorXd& d, const Eigen::VectorXd& xv) {
  const Eigen::Index n = jacobian.cols();
  const Eigen::VectorXd jx = jacobian * xv.head(n);
  Eigen::VectorXd out(n + m);
  out.head(n) = jacobian.transpose() * jx + mu * d.cwiseProduct(xv.head(n)) +
                jacobian.bottomRows(m).transpose() * xv.tail(m);
  out.tail(m) = jx.tail(m);
  return out;
}

}  // namespace dirtrel
