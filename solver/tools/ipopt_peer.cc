#include "solver/tools/ipopt_peer.h"

#include <chrono>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "solver/optimizer/lagrangian_hessian.h"
#include "solver/optimizer/nlp_blocks.h"
#include "solver/optimizer/symmetric_block_assembly.h"

namespace dirtrel {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Kind = NlpBlocks::Kind;

// min f(z) s.t. c(z) = 0 (rows 0..me-1), g(z) >= 0 (rows me..): IPOPT's Lagrangian is
// sigma f + lambda' [c; g], so its Hessian is assembled from the blocks with w = sigma r
// (plus sigma J'J) for the costs and w = lambda_b for the constraints.
class BlocksNlp : public Ipopt::TNLP {
 public:
  explicit BlocksNlp(PenalizedProblem* problem) : nlp_(problem) {
    std::vector<std::vector<int>> sets;
    for (const NlpBlocks::Block& b : nlp_.blocks()) sets.push_back(b.columns);
    assembly_ = std::make_unique<SymmetricBlockAssembly>(nlp_.num_variables(), sets);
    start_ = nlp_.Gather();
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = nlp_.num_equalities() + nlp_.num_inequalities();
    nnz_jac_g = 0;
    for (const NlpBlocks::Block& b : nlp_.blocks()) {
      if (b.kind != Kind::kCost) nnz_jac_g += b.rows * Index(b.columns.size());
    }
    nnz_h_lag = Index(assembly_->matrix().nonZeros());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = -2e19;
      x_u[j] = 2e19;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = 0.0;
      g_u[i] = i < nlp_.num_equalities() ? 0.0 : 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda || !init_x) return false;
    for (Index j = 0; j < n; ++j) x[j] = start_[j];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
    if (!At(n, x, new_x)) return false;
    obj_value = nlp_.Objective();
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    if (!At(n, x, new_x)) return false;
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = nlp_.Gradient();
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!At(n, x, new_x)) return false;
    Eigen::Map<Eigen::VectorXd> out(g, m);
    out.head(nlp_.num_equalities()) = nlp_.Equalities();
    out.tail(nlp_.num_inequalities()) = nlp_.Inequalities();
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values && !At(n, x, new_x)) return false;
    Index k = 0;
    for (const NlpBlocks::Block& b : nlp_.blocks()) {
      if (b.kind == Kind::kCost) continue;
      const Index row0 = (b.kind == Kind::kEquality ? 0 : nlp_.num_equalities()) + b.first_row;
      for (int i = 0; i < b.rows; ++i) {
        for (size_t j = 0; j < b.columns.size(); ++j, ++k) {
          if (values) {
            values[k] = b.jacobian(i, Eigen::Index(j));
          } else {
            iRow[k] = row0 + i;
            jCol[k] = b.columns[j];
          }
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* iRow, Index* jCol, Number* values) override {
    const Eigen::SparseMatrix<double>& h = assembly_->matrix();
    if (!values) {
      Index k = 0;
      for (int col = 0; col < h.outerSize(); ++col) {
        for (int p = h.outerIndexPtr()[col]; p < h.outerIndexPtr()[col + 1]; ++p, ++k) {
          iRow[k] = h.innerIndexPtr()[p];
          jCol[k] = col;
        }
      }
      return true;
    }
    if (!At(n, x, new_x)) return false;
    const Index me = nlp_.num_equalities();
    const Eigen::Map<const Eigen::VectorXd> lambda_c(lambda, me);
    const Eigen::Map<const Eigen::VectorXd> lambda_g(lambda + me, nlp_.num_inequalities());
    if (!AssembleLagrangianHessian(nlp_, obj_factor, lambda_c, lambda_g, nullptr,
                                   assembly_.get())) {
      return false;
    }
    Eigen::Map<Eigen::VectorXd>(values, h.nonZeros()) =
        Eigen::Map<const Eigen::VectorXd>(h.valuePtr(), h.nonZeros());
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    nlp_.Scatter(Eigen::Map<const Eigen::VectorXd>(x, n));
    objective_ = obj_value;
  }

  double objective() const { return objective_; }

 private:
  // Evaluates every block at x when it is new.
  bool At(Index n, const Number* x, bool new_x) {
    if (new_x || !evaluated_) {
      nlp_.Scatter(Eigen::Map<const Eigen::VectorXd>(x, n));
      ok_ = nlp_.Evaluate(true, nullptr);
      evaluated_ = true;
    }
    return ok_;
  }

  NlpBlocks nlp_;
  std::unique_ptr<SymmetricBlockAssembly> assembly_;
  Eigen::VectorXd start_;
  bool evaluated_ = false, ok_ = false;
  double objective_ = 0.0;
};

}  // namespace

IpoptPeerResult SolveWithIpopt(PenalizedProblem* problem, double tolerance, int max_iterations) {
  const auto start = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<BlocksNlp> nlp = new BlocksNlp(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", tolerance);
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetStringValue("hessian_approximation", "exact");
  IpoptPeerResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = "IPOPT did not initialise";
    return result;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.converged = status == Ipopt::Solve_Succeeded;
  result.status = std::to_string(int(status)) + (result.converged ? " (solved)" : " (not solved)");
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  result.objective = nlp->objective();
  return result;
}

}  // namespace dirtrel
