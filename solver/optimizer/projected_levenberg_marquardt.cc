#include "solver/optimizer/projected_levenberg_marquardt.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <Eigen/SparseLU>
#include <Eigen/SparseCore>
#include <ceres/cost_function.h>
#include <ceres/crs_matrix.h>

#include "solver/constraints/parameter_snapshot.h"
#include "solver/linalg/crs_view.h"
#include "solver/optimizer/kkt_assembly.h"
#include "solver/optimizer/kkt_solver.h"
#include "solver/optimizer/parameter_order.h"

namespace dirtrel {
namespace {

// Ceres' LevenbergMarquardtStrategy constants.
constexpr double kMinDiagonal = 1e-6, kMaxDiagonal = 1e32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr double kMinMu = 1e-16, kMaxMu = 1e32;
// The KKT solve's quasi-definite regularisation and its refinement steps.
constexpr double kQuasiDefiniteDelta = 1e-10;
constexpr int kRefinementSteps = 2;
// More refinement steps, only while the model predicts no decrease for the step (impossible in
// exact arithmetic: the step minimises the model). At rho >= 1e6 two steps can leave dy
// dominated by rounding; a step that then predicts an increase is rejected at every mu, and
// the solve stops moving above the tolerance (docs/design.md: dirtrel).
constexpr int kMaxExtraRefinementSteps = 20;
// Re-solves per iteration that take newly crossed inequality rows into the model (step 4).
constexpr int kMaxWorkingSetPasses = 10;

// F, r = [r_free; c] and J = [J; C] at the current parameter values (columns: the variable
// blocks; rows: the free residual blocks, then the projected ones). With penalised
// inequalities (step 4), `linear` and `slopes` hold their rows before the max(0, .), and
// `model` and `jacobian` the rows the Gauss-Newton model uses.
struct Evaluation {
  double cost = 0.0;
  std::vector<double> residuals;  // r, with max(0, .) taken on the inequality rows
  std::vector<double> model;      // r, except the working set's rows: their linear values
  std::vector<double> linear;     // r before max(0, .)
  ceres::CRSMatrix jacobian;      // J, with the inactive inequality rows outside it zeroed
  std::vector<double> slopes;     // J's values before that
  CrsMap Jacobian() const { return CrsView(jacobian); }
  CrsMap Slopes() const { return CrsView(jacobian, slopes); }
};

// `inequality_row` marks the rows whose max(0, .) is taken here (empty: none).
bool Evaluate(ceres::Problem* problem, const ceres::Problem::EvaluateOptions& options,
              const std::vector<char>& inequality_row, Evaluation* out) {
  if (!problem->Evaluate(options, &out->cost, &out->residuals, nullptr, &out->jacobian)) {
    return false;
  }
  if (!inequality_row.empty()) {
    out->linear = out->residuals;
    out->slopes = out->jacobian.values;
    for (size_t i = 0; i < inequality_row.size(); ++i) {
      if (inequality_row[i]) out->residuals[i] = std::max(0.0, out->residuals[i]);
    }
  }
  // F summed here, in a fixed order.
  out->cost = 0.5 * Eigen::Map<const Eigen::VectorXd>(out->residuals.data(),
                                                      Eigen::Index(out->residuals.size()))
                        .squaredNorm();
  return std::isfinite(out->cost);
}

}  // namespace

ProjectedLmSummary SolveProjectedLm(ceres::Problem* problem, const std::function<bool()>& project,
                                    const ProjectedLmOptions& options) {
  ProjectedLmSummary summary;
  ceres::Problem::EvaluateOptions eval;
  // Columns in residual order, not address order (parameter_order.h): repeatable runs.
  eval.parameter_blocks = VariableBlocksInResidualOrder(*problem);
  // One thread. F is summed here from the residuals (Ceres' threaded cost sum depends on the
  // scheduling), so more threads would give the same iterates; evaluation is a small part of
  // an iteration here, the KKT assembly and factorisation dominate.
  eval.num_threads = 1;
  // Rows: the free residual blocks, then the projected ones.
  int free_rows = 0, constraint_rows = 0;
  {
    std::vector<ceres::ResidualBlockId> all;
    problem->GetResidualBlocks(&all);
    const auto& c = options.projected_residuals;
    const std::unordered_set<ceres::ResidualBlockId> projected(c.begin(), c.end());
    for (ceres::ResidualBlockId id : all) {
      if (projected.count(id) > 0) continue;
      eval.residual_blocks.push_back(id);
      free_rows += problem->GetCostFunctionForResidualBlock(id)->num_residuals();
    }
    for (ceres::ResidualBlockId id : c) {
      eval.residual_blocks.push_back(id);
      constraint_rows += problem->GetCostFunctionForResidualBlock(id)->num_residuals();
    }
  }
  // Step 4: the free rows that are penalised inequalities, and the working set: the inactive
  // ones that the model holds with their linear values.
  std::vector<char> inequality_row, in_model;
  {
    const std::unordered_set<ceres::ResidualBlockId> inequalities(
        options.inequality_residuals.begin(), options.inequality_residuals.end());
    std::vector<char> rows_of(size_t(free_rows), 0);
    int row = 0;
    for (size_t k = 0; k < eval.residual_blocks.size() && row < free_rows; ++k) {
      const ceres::ResidualBlockId id = eval.residual_blocks[k];
      const int rows = problem->GetCostFunctionForResidualBlock(id)->num_residuals();
      if (inequalities.count(id) > 0) std::fill_n(rows_of.begin() + row, rows, 1);
      row += rows;
    }
    if (!inequalities.empty()) {
      inequality_row = std::move(rows_of);
      in_model.assign(size_t(free_rows), 0);
    }
  }
  const bool piecewise = !inequality_row.empty();
  auto inactive = [&](const Evaluation& e, size_t i) {
    return inequality_row[i] && e.linear[i] <= 0.0;
  };
  // The model's rows: an inactive inequality row enters with its linear value and slope if it
  // is in the working set, and not at all (zero) otherwise.
  auto mask = [&](Evaluation* e) {
    if (!piecewise) return;
    e->model = e->residuals;
    e->jacobian.values = e->slopes;
    for (size_t i = 0; i < size_t(free_rows); ++i) {
      if (!inactive(*e, i)) continue;
      if (in_model[i]) {
        e->model[i] = e->linear[i];
      } else {
        for (int k = e->jacobian.rows[i]; k < e->jacobian.rows[i + 1]; ++k) {
          e->jacobian.values[size_t(k)] = 0.0;
        }
      }
    }
  };
  // The variable part of z, in the Jacobian's column order; 1 marks a free (damped) column.
  std::vector<int> sizes;
  std::vector<double> free_column;
  int dependent_columns = 0;
  const std::unordered_set<const double*> dependent_blocks(options.projected_blocks.begin(),
                                                           options.projected_blocks.end());
  for (double* b : eval.parameter_blocks) {
    const int size = problem->ParameterBlockSize(b);
    const bool dependent = dependent_blocks.count(b) > 0;
    sizes.push_back(size);
    free_column.insert(free_column.end(), size_t(size), dependent ? 0.0 : 1.0);
    if (dependent) dependent_columns += size;
  }
  if (dependent_columns != constraint_rows) {
    summary.failed = true;
    summary.message = "the projected residuals (" + std::to_string(constraint_rows) +
                      " rows) do not match the projected parameters (" +
                      std::to_string(dependent_columns) + " values)";
    return summary;
  }
  const Eigen::Map<const Eigen::VectorXd> is_free(free_column.data(),
                                                 Eigen::Index(free_column.size()));
  const Eigen::Index n = is_free.size(), m = constraint_rows;
  auto add_step = [&](const Eigen::VectorXd& dz) {
    Eigen::Index at = 0;
    for (size_t k = 0; k < sizes.size(); ++k) {
      for (int j = 0; j < sizes[k]; ++j) eval.parameter_blocks[k][j] += dz[at++];
    }
  };
  auto free_norm = [&] {
    double s = 0.0;
    Eigen::Index at = 0;
    for (size_t k = 0; k < sizes.size(); ++k) {
      for (int j = 0; j < sizes[k]; ++j, ++at) {
        s += is_free[at] * eval.parameter_blocks[k][j] * eval.parameter_blocks[k][j];
      }
    }
    return std::sqrt(s);
  };

  Evaluation current, trial;
  if (!project() || !Evaluate(problem, eval, inequality_row, &current)) {
    summary.failed = true;
    summary.message = "cannot evaluate the starting point";
    return summary;
  }
  mask(&current);
  summary.initial_cost = summary.final_cost = current.cost;
  std::vector<double> saved = Snapshot(*problem);

  // The KKT system with -delta I in the constraint block, a quasi-definite approximation, with
  // that block eliminated: KktAssembly assembles J'J + (1 + 1/delta) C'C, KktSolver factors it
  // with mu D on its diagonal, and iterative refinement against the exact KKT matrix
  // (delta = 0) removes the O(delta) error (kkt_solver.h). The damping mu D is written into
  // the diagonal in place for each trial.
  KktAssembly assembly = [&] {
    std::unordered_map<const double*, int> offset;
    int at = 0;
    for (size_t k = 0; k < sizes.size(); ++k) {
      offset[eval.parameter_blocks[k]] = at;
      at += sizes[k];
    }
    std::vector<KktAssembly::Block> blocks;
    std::vector<double*> used;
    int row = 0;
    for (ceres::ResidualBlockId id : eval.residual_blocks) {
      KktAssembly::Block b;
      b.first_row = row;
      b.rows = problem->GetCostFunctionForResidualBlock(id)->num_residuals();
      problem->GetParameterBlocksForResidualBlock(id, &used);
      for (double* u : used) {
        const auto it = offset.find(u);
        if (it == offset.end()) continue;  // constant
        for (int j = 0; j < problem->ParameterBlockSize(u); ++j) {
          b.columns.push_back(it->second + j);
        }
      }
      row += b.rows;
      blocks.push_back(std::move(b));
    }
    return KktAssembly(int(n), free_rows, int(m), std::move(blocks), kQuasiDefiniteDelta);
  }();
  Eigen::SparseMatrix<double>& matrix = assembly.matrix();
  KktSolver kkt_solver(assembly.delta());
  // C = [C_y C_p] split by column (C_p is square and invertible), and LU of C_p.
  std::vector<Eigen::Index> free_index, dependent_index, column_position(static_cast<size_t>(n), 0);
  for (Eigen::Index j = 0; j < n; ++j) {
    auto& list = is_free[j] > 0.0 ? free_index : dependent_index;
    column_position[size_t(j)] = Eigen::Index(list.size());
    list.push_back(j);
  }
  Eigen::SparseMatrix<double> C_y;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> dependent_lu;
  bool analysed_C_p = false;
  // dz with its dependent part replaced by the linearised projection's response to dy.
  auto consistent_step = [&](const Eigen::VectorXd& dz) {
    if (m == 0) return dz;  // no dependent variables
    Eigen::VectorXd dy(Eigen::Index(free_index.size()));
    for (size_t k = 0; k < free_index.size(); ++k) dy[Eigen::Index(k)] = dz[free_index[k]];
    const Eigen::VectorXd dp = dependent_lu.solve(-(C_y * dy));
    Eigen::VectorXd out = dz;
    for (size_t k = 0; k < dependent_index.size(); ++k) {
      out[dependent_index[k]] = dp[Eigen::Index(k)];
    }
    return out;
  };
  Eigen::VectorXd rhs(n + m), g, jtj_diagonal, undamped_diagonal(n), damping(n);
  // H + C'C: adding C'C changes no solution (C dz = 0 there, so it only shifts nu) but makes
  // the leading block positive definite on the dependent columns too (C_p is invertible), so
  // that with -delta I below the matrix is quasi-definite.
  auto fill_model = [&] {
    assembly.Fill(current.jacobian, (piecewise ? current.model : current.residuals).data(), &g,
                  &jtj_diagonal);
    rhs.head(n) = -g;
    for (Eigen::Index j = 0; j < n; ++j) {
      // In a compressed lower triangle the diagonal is each column's first entry.
      undamped_diagonal[j] = matrix.valuePtr()[matrix.outerIndexPtr()[j]];
      damping[j] = is_free[j] > 0.0 ? std::clamp(jtj_diagonal[j], kMinDiagonal, kMaxDiagonal)
                                    : 0.0;
    }
  };
  // After a change of the working set: the model's rows, the matrix and the gradient again.
  auto refill_model = [&] {
    mask(&current);
    fill_model();
  };
  auto form_model = [&] {
    fill_model();
    // The linearised constraint is C dz = 0, not -c: the projection defines p, and whatever c
    // it leaves (rounding, or a linearisation that differs from the defect's in the last
    // digits) is not something a step can remove. With -c, dp = -C_p^-1 c survives as dy -> 0
    // and the model predicts a decrease J_p'r . dp that the projection never delivers, so at
    // large penalties every small step is rejected.
    rhs.tail(m).setZero();
    if (m > 0) {
      std::vector<Eigen::Triplet<double>> cy, cp;
      const ceres::CRSMatrix& jac = current.jacobian;
      for (int i = 0; i < int(m); ++i) {
        const size_t row = size_t(free_rows + i);
        for (int k = jac.rows[row]; k < jac.rows[row + 1]; ++k) {
          const Eigen::Index j = jac.cols[size_t(k)];
          (is_free[j] > 0.0 ? cy : cp)
              .emplace_back(i, column_position[size_t(j)], jac.values[size_t(k)]);
        }
      }
      C_y.resize(m, Eigen::Index(free_index.size()));
      C_y.setFromTriplets(cy.begin(), cy.end());
      Eigen::SparseMatrix<double> C_p(m, m);
      C_p.setFromTriplets(cp.begin(), cp.end());
      if (!analysed_C_p) {
        dependent_lu.analyzePattern(C_p);
        analysed_C_p = true;
      }
      dependent_lu.factorize(C_p);
    }
  };
  form_model();
  double mu = std::max(kMinMu, options.initial_mu), decrease_factor = 2.0;
  // After a failed step: mu grows (faster each time, as in Ceres); false once it is too large.
  auto increase_damping = [&] {
    ++summary.unsuccessful_steps;
    mu *= decrease_factor;
    decrease_factor *= 2.0;
    return mu <= kMaxMu;
  };
  // Set after a step whose working set made the piecewise model predict no decrease: the next
  // step, with the same mu, is solved without one.
  bool plain_step = false;
  while (summary.iterations() < options.max_iterations) {
    if (options.stop_requested && options.stop_requested()) {
      summary.message = "interrupted";
      break;
    }
    Eigen::VectorXd dz, sol;
    auto refine = [&](const Eigen::VectorXd& b, Eigen::VectorXd* x) {
      const auto jacobian = current.Jacobian();
      *x += kkt_solver.Solve(jacobian, m,
                             b - KktSolver::ExactProduct(jacobian, m, mu, damping, *x));
    };
    auto compute_step = [&] {
      for (Eigen::Index j = 0; j < n; ++j) {
        matrix.valuePtr()[matrix.outerIndexPtr()[j]] = undamped_diagonal[j] + mu * damping[j];
      }
      if (!kkt_solver.Factor(matrix)) return false;
      sol = kkt_solver.Solve(current.Jacobian(), m, rhs);
      for (int k = 0; k < kRefinementSteps; ++k) refine(rhs, &sol);
      // The refined solution's error is relative to |rhs| = |J'r|, which the penalties make
      // large; in dp it is what the model gets wrong against p's true response (the
      // projection). So dp is recomputed from dy alone: C_p dp = -C_y dy.
      dz = consistent_step(sol.head(n));
      return true;
    };
    bool factored = compute_step();
    // Step 4: inactive inequality rows that the step crosses (linearised) join the model, and
    // the step is solved again.
    for (int pass = 0; piecewise && !plain_step && factored && dz.allFinite() &&
                       pass < kMaxWorkingSetPasses;
         ++pass) {
      const Eigen::VectorXd change = current.Slopes().topRows(free_rows) * dz;
      int added = 0;
      for (size_t i = 0; i < size_t(free_rows); ++i) {
        if (inactive(current, i) && !in_model[i] &&
            current.linear[i] + change[Eigen::Index(i)] > 0.0) {
          in_model[i] = 1;
          ++added;
        }
      }
      if (added == 0) break;
      summary.working_set_rows += added;
      refill_model();
      factored = compute_step();
    }
    if (!factored || !dz.allFinite()) {
      if (!increase_damping()) {
        summary.failed = true;
        summary.message = "the damped KKT system cannot be factored";
        break;
      }
      continue;
    }
    if (dz.cwiseProduct(is_free).norm() <=
        options.parameter_tolerance * (free_norm() + options.parameter_tolerance)) {
      summary.converged = true;
      summary.message = "parameter tolerance";
      break;
    }
    auto model_decrease = [&] {
      const Eigen::VectorXd Jdz = current.Jacobian().topRows(free_rows) * dz;
      return -(g.dot(dz) + 0.5 * Jdz.squaredNorm());
    };
    double predicted = model_decrease();
    for (int k = 0; k < kMaxExtraRefinementSteps && !(predicted > 0.0); ++k) {
      refine(rhs, &sol);
      dz = consistent_step(sol.head(n));
      predicted = model_decrease();
    }

    // The ratio's prediction: the quadratic model, or with inequalities the piecewise one,
    // max(0, .) taken on every inequality row's linearisation.
    double expected = predicted;
    if (piecewise && predicted > 0.0) {
      const Eigen::VectorXd change = current.Slopes().topRows(free_rows) * dz;
      double model_cost = 0.0;
      for (size_t i = 0; i < size_t(free_rows); ++i) {
        double t = (inequality_row[i] ? current.linear[i] : current.residuals[i]) +
                   change[Eigen::Index(i)];
        if (inequality_row[i]) t = std::max(0.0, t);
        model_cost += t * t;
      }
      expected = current.cost - 0.5 * model_cost;
    }

    add_step(dz);
    // The trial point is masked only if it is accepted, with a new (empty) working set.
    const bool evaluated = predicted > 0.0 && expected > 0.0 && project() &&
                           Evaluate(problem, eval, inequality_row, &trial);
    const double ratio = evaluated ? (current.cost - trial.cost) / expected : -1.0;
    if (evaluated && ratio > kMinRelativeDecrease) {
      ++summary.successful_steps;
      plain_step = false;
      const double change = current.cost - trial.cost;
      std::swap(current, trial);
      std::fill(in_model.begin(), in_model.end(), 0);
      mask(&current);
      saved = Snapshot(*problem);
      summary.final_cost = current.cost;
      mu = std::max(kMinMu, mu * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3)));
      decrease_factor = 2.0;
      if (std::abs(change) <= options.function_tolerance * current.cost) {
        summary.converged = true;
        summary.message = "function tolerance";
        break;
      }
      form_model();
    } else {
      Restore(*problem, saved);
      if (piecewise && !(expected > 0.0) && predicted > 0.0 &&
          std::count(in_model.begin(), in_model.end(), 1) > 0) {
        // The working set, kept from earlier steps, pulls this one towards bounds it no longer
        // crosses: the same mu again, without it.
        ++summary.unsuccessful_steps;
        std::fill(in_model.begin(), in_model.end(), 0);
        refill_model();
        plain_step = true;
        continue;
      }
      plain_step = false;
      if (!increase_damping()) {
        // Ceres reports its minimum trust region radius as convergence: no step decreases F.
        summary.converged = true;
        summary.message = "minimum trust region radius";
        break;
      }
    }
  }
  if (summary.message.empty()) summary.message = "maximum iterations";
  Restore(*problem, saved);
  return summary;
}

}  // namespace dirtrel
