#include "solver/optimizer/lagrangian_hessian.h"

namespace dirtrel {

bool AssembleLagrangianHessian(const NlpBlocks& nlp, double sigma, const Eigen::VectorXd& lambda_c,
                               const Eigen::VectorXd& lambda_g, const BlockMatrixTerm& extra,
                               SymmetricBlockAssembly* assembly) {
  using Kind = NlpBlocks::Kind;
  assembly->SetZero();
  for (size_t k = 0; k < nlp.blocks().size(); ++k) {
    const NlpBlocks::Block& b = nlp.blocks()[k];
    if (b.columns.empty()) continue;
    const Eigen::Index n = Eigen::Index(b.columns.size());
    Eigen::MatrixXd block;
    Eigen::VectorXd w;
    if (b.kind == Kind::kCost) {
      w = sigma * b.value;
      block = sigma * b.jacobian.transpose() * b.jacobian;
    } else {
      w = (b.kind == Kind::kEquality ? lambda_c : lambda_g).segment(b.first_row, b.rows);
      block = Eigen::MatrixXd::Zero(n, n);
    }
    if (w.lpNorm<Eigen::Infinity>() > 0.0) {
      Eigen::MatrixXd second;
      if (!nlp.BlockHessian(int(k), w, &second)) return false;
      block += second;
    }
    if (extra) extra(b, &block);
    assembly->Add(int(k), block);
  }
  return true;
}

}  // namespace dirtrel
