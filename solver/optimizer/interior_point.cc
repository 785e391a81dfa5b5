#include "solver/optimizer/interior_point.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <ceres/solver.h>

#include "solver/interrupt.h"
#include "solver/optimizer/barrier_oracle.h"
#include "solver/optimizer/fraction_to_boundary.h"
#include "solver/optimizer/lagrangian_hessian.h"
#include "solver/optimizer/nlp_blocks.h"
#include "solver/optimizer/symmetric_block_assembly.h"

namespace dirtrel {
namespace {

using Kind = NlpBlocks::Kind;
using Eigen::VectorXd;

// The constraint violation max(|c|_inf, max(0, -g)) at the last evaluation, and the label of
// the block that has it.
double Violation(const NlpBlocks& nlp, std::string* worst) {
  double v = 0.0;
  for (const NlpBlocks::Block& b : nlp.blocks()) {
    double here = 0.0;
    if (b.kind == Kind::kEquality) here = b.value.lpNorm<Eigen::Infinity>();
    if (b.kind == Kind::kInequality) here = std::max(0.0, -b.value.minCoeff());
    if (here > v) {
      v = here;
      if (worst) *worst = b.label;
    }
  }
  return v;
}

// The barrier objective phi = f - mu sum log s and the infeasibility theta = |c|_1 +
// |g - s|_1, at the last evaluation.
double BarrierObjective(const NlpBlocks& nlp, const VectorXd& s, double mu) {
  return nlp.Objective() - mu * s.array().log().sum();
}
double Infeasibility(const NlpBlocks& nlp, const VectorXd& s) {
  return nlp.Equalities().lpNorm<1>() + (nlp.Inequalities() - s).lpNorm<1>();
}

// The equality rows' regularisation delta_c_i = delta (1 + |grad c_i|^2): relative to the
// scale of each row's J_c' J_c, so that the eliminated matrix's condition, and with it the
// accuracy of the step on the constraints' null space, does not grow with the rows' scale
// (the defects' 1/h grows with N).
VectorXd EqualityRegularisation(const NlpBlocks& nlp, double delta) {
  VectorXd d(nlp.num_equalities());
  for (const NlpBlocks::Block& b : nlp.blocks()) {
    if (b.kind != Kind::kEquality) continue;
    for (int i = 0; i < b.rows; ++i) {
      d[b.first_row + i] = delta * (1.0 + b.jacobian.row(i).squaredNorm());
    }
  }
  return d;
}

// Slacks for the constraint values g, pushed inside (IPOPT's kappa_1 = 1e-2).
VectorXd PushedInside(const VectorXd& g) {
  return g.unaryExpr([](double v) { return std::max(v, 1e-2 * std::max(1.0, std::abs(v))); });
}

// Levenberg-Marquardt on the problem's penalised constraints alone (cost_scale 0, the PHR
// penalty on the inequalities), from its parameter values, in place; the penalty state is
// restored afterwards.
void Restore(PenalizedProblem* problem, int iterations) {
  PenaltyState& state = problem->state();
  const PenaltyState saved = state;
  state.cost_scale = 0.0;
  state.inequality_mode = InequalityMode::kPenalty;
  state.inequality_shift = 0.0;
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = iterations;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem->problem(), &summary);
  state = saved;
}

struct KktError {
  double stationarity = 0.0, feasibility = 0.0, complementarity = 0.0;  // the last at mu
  double scale = 1.0;
  double max() const { return std::max({stationarity, feasibility, complementarity}); }
};

// IPOPT's scaled error of the barrier problem with parameter mu (mu = 0: the NLP's), at the
// last evaluation; grad_f = nlp.Gradient() there.
KktError Error(const NlpBlocks& nlp, const VectorXd& grad_f, const VectorXd& s,
               const VectorXd& lambda, const VectorXd& y, double mu) {
  constexpr double kSmax = 100.0;
  const VectorXd grad =
      grad_f + nlp.EqualityTransposeTimes(lambda) - nlp.InequalityTransposeTimes(y);
  KktError e;
  const double m = double(lambda.size() + y.size());
  const double multipliers = lambda.lpNorm<1>() + y.lpNorm<1>();
  e.scale = m > 0 ? std::max(kSmax, multipliers / m) / kSmax : 1.0;
  const double slack_scale =
      y.size() > 0 ? std::max(kSmax, y.lpNorm<1>() / double(y.size())) / kSmax : 1.0;
  e.stationarity = grad.size() ? grad.lpNorm<Eigen::Infinity>() / e.scale : 0.0;
  const VectorXd c = nlp.Equalities(), r = nlp.Inequalities() - s;
  e.feasibility = std::max(c.size() ? c.lpNorm<Eigen::Infinity>() : 0.0,
                           r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0);
  e.complementarity =
      y.size() ? (s.cwiseProduct(y).array() - mu).abs().maxCoeff() / slack_scale : 0.0;
  return e;
}

}  // namespace

AugmentedLagrangianResult SolveInteriorPoint(PenalizedProblem* problem,
                                             const InteriorPointOptions& options,
                                             const OuterIterationCallback& on_iteration) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  AugmentedLagrangianResult result;
  NlpBlocks nlp(problem);
  const int n = nlp.num_variables(), me = nlp.num_equalities();

  std::string failed;
  if (!nlp.Evaluate(true, &failed)) {
    result.status = OuterLoopStatus::kFailed;
    result.failure = "could not evaluate " + failed + " at the initial guess";
    result.violation = problem->Violation();
    return result;
  }

  std::vector<std::vector<int>> sets;
  for (const NlpBlocks::Block& b : nlp.blocks()) sets.push_back(b.columns);
  SymmetricBlockAssembly assembly(n, sets);
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  bool analysed = false;

  double mu = options.mu_initial;
  VectorXd z = nlp.Gather();
  VectorXd g = nlp.Inequalities();
  // Slacks pushed inside (IPOPT's kappa_1 = 1e-2), duals on the central path.
  VectorXd s = PushedInside(g);
  VectorXd y = mu * s.cwiseInverse();
  VectorXd lambda = VectorXd::Zero(me);
  // The filter of (theta, phi) pairs of the current barrier problem, and theta's bounds.
  std::vector<std::pair<double, double>> filter;
  double filter_mu = -1.0, theta_max = -1.0, theta_min = 0.0;
  double delta_w_last = 0.0;
  // The barrier starts monotone; `adaptive` is set once the fraction to the boundary has cut
  // the step short options.short_steps_before_adaptive times in a row. Adaptive, free mode
  // goes on while each iterate is acceptable to the progress filter of (f, theta) pairs.
  bool adaptive = false, free_mode = false;
  int short_steps = 0;
  std::vector<std::pair<double, double>> progress_filter;
  const double mu_max = 1e3 * options.mu_initial;
  const double mu_min = std::min(options.tolerance, options.optimality_tolerance) / 10.0;

  VectorXd best_z = z, best_s = s, best_lambda = lambda, best_y = y;
  double best_violation = std::numeric_limits<double>::infinity();
  double best_objective = best_violation;
  int failed_searches = 0, restorations = 0;
  double last_restored_violation = std::numeric_limits<double>::infinity();
  // One progress record at the current iterate (after nlp.Evaluate there), into the history
  // and to on_iteration.
  auto report = [&](int iteration, const std::string& phase, int trials, double step_norm) {
    OuterIterationRecord rec;
    rec.iteration = iteration;
    rec.phase = phase;
    rec.cost = nlp.Objective();
    rec.max_violation = Violation(nlp, &rec.worst);
    rec.rho = mu;
    rec.inner_iterations = trials;
    rec.step_norm = step_norm;
    rec.seconds = elapsed();
    rec.stationarity = Error(nlp, nlp.Gradient(), s, lambda, y, 0.0).stationarity;
    result.history.push_back(rec);
    if (on_iteration) on_iteration(rec);
    return rec;
  };

  for (int iteration = 1;; ++iteration) {
    std::string worst;
    const double violation = Violation(nlp, &worst);
    const double objective = nlp.Objective();
    if (AtLeastAsGood(violation, objective, best_violation, best_objective, options.tolerance)) {
      best_violation = violation;
      best_objective = objective;
      best_z = z;
      best_s = s;
      best_lambda = lambda;
      best_y = y;
    }
    const VectorXd grad_f = nlp.Gradient();
    const KktError e0 = Error(nlp, grad_f, s, lambda, y, 0.0);
    if (violation <= options.tolerance &&
        std::max(e0.stationarity, e0.complementarity) <= options.optimality_tolerance) {
      result.converged = true;
      result.status = OuterLoopStatus::kConverged;
      break;
    }
    if (iteration > options.max_iterations) {
      result.status = OuterLoopStatus::kMaxIterations;
      break;
    }
    if (StopRequested()) {
      result.status = OuterLoopStatus::kInterrupted;
      break;
    }
    // The barrier parameter. Once adaptive: chosen after the factorisation by the oracle while
    // the iterates keep making progress (free mode), else monotone from 0.8 avg(s y) until they
    // do.
    bool oracle = false;
    if (options.adaptive_barrier && !adaptive &&
        short_steps >= options.short_steps_before_adaptive) {
      adaptive = free_mode = true;
    }
    if (adaptive && y.size() > 0) {
      const double theta_now = Infeasibility(nlp, s);
      const double margin = 1e-5 * std::min(1.0, e0.max());
      const bool progress = std::all_of(
          progress_filter.begin(), progress_filter.end(),
          [&](const auto& p) { return objective < p.first || theta_now < p.second; });
      if (progress) {
        free_mode = true;
        progress_filter.emplace_back(objective - margin, theta_now - margin);
      } else if (free_mode) {
        free_mode = false;
        mu = std::clamp(0.8 * s.dot(y) / double(y.size()), mu_min, mu_max);
      }
      oracle = free_mode;
    }
    // Monotone: the barrier parameter falls while its problem is solved to 10 mu (several
    // times in one iteration if the error allows).
    while (!oracle && mu > mu_min && Error(nlp, grad_f, s, lambda, y, mu).max() <= 10.0 * mu) {
      mu = std::max(mu_min, std::min(0.2 * mu, std::pow(mu, 1.5)));
    }

    // The eliminated Newton matrix: the Lagrangian's Hessian (the inequality multipliers are
    // -y in L = f + lambda' c - y' g), plus J_c' Delta_c^-1 J_c and J_g' Sigma J_g.
    const VectorXd sigma = y.cwiseQuotient(s);
    const VectorXd delta_c = EqualityRegularisation(nlp, options.delta_c);
    const bool hessian_ok = AssembleLagrangianHessian(
        nlp, 1.0, lambda, -y,
        [&](const NlpBlocks::Block& b, Eigen::MatrixXd* block) {
          if (b.kind == Kind::kEquality) {
            *block += b.jacobian.transpose() *
                      delta_c.segment(b.first_row, b.rows).cwiseInverse().asDiagonal() *
                      b.jacobian;
          } else if (b.kind == Kind::kInequality) {
            *block += b.jacobian.transpose() * sigma.segment(b.first_row, b.rows).asDiagonal() *
                      b.jacobian;
          }
        },
        &assembly);
    if (!hessian_ok) {
      result.status = OuterLoopStatus::kFailed;
      result.failure = "could not evaluate the Hessian of a block near the current iterate";
      break;
    }
    const VectorXd c = nlp.Equalities();
    g = nlp.Inequalities();
    const VectorXd rhs =
        -grad_f - nlp.InequalityTransposeTimes(sigma.cwiseProduct(g - s) - mu * s.cwiseInverse()) -
        nlp.EqualityTransposeTimes(lambda + c.cwiseQuotient(delta_c));
    // Inertia correction: the smallest delta_w (0, else from a third of the last one up by
    // factors of 8) for which the matrix is positive definite.
    double delta_w = 0.0;
    bool factored = false;
    Eigen::SparseMatrix<double> matrix;
    for (int attempt = 0; attempt < 60; ++attempt) {
      matrix = assembly.matrix();
      if (delta_w > 0.0) {
        for (int j = 0; j < n; ++j) matrix.coeffRef(j, j) += delta_w;
      }
      if (!analysed) {
        cholesky.analyzePattern(matrix);
        analysed = true;
      }
      cholesky.factorize(matrix);
      ++result.inner_iterations;
      if (cholesky.info() == Eigen::Success) {
        factored = true;
        break;
      }
      delta_w = delta_w == 0.0 ? (delta_w_last == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last / 3))
                               : 8.0 * delta_w;
    }
    if (!factored) {
      result.status = OuterLoopStatus::kFailed;
      result.failure = "the Newton matrix stayed indefinite after inertia correction";
      break;
    }
    if (delta_w > 0.0) delta_w_last = delta_w;
    // The fraction to the boundary: from the barrier parameter in monotone mode, from the KKT
    // error in free mode (it does not wait for mu to fall).
    double tau = std::max(0.99, 1.0 - mu);
    VectorXd dz;
    if (oracle) {
      // The step is affine in mu: d = d_aff + sigma d_cen with mu = sigma avg(s y)
      // (barrier_oracle.h).
      const double average = s.dot(y) / double(y.size());
      const VectorXd dz_aff =
          cholesky.solve(rhs - nlp.InequalityTransposeTimes(mu * s.cwiseInverse()));
      const VectorXd dz_cen =
          cholesky.solve(nlp.InequalityTransposeTimes(average * s.cwiseInverse()));
      tau = std::max(0.99, 1.0 - e0.max());
      BarrierOracleInput in;
      in.s = s;
      in.y = y;
      in.ds_aff = nlp.InequalityTimes(dz_aff) + g - s;
      in.ds_cen = nlp.InequalityTimes(dz_cen);
      in.dy_aff = -y - sigma.cwiseProduct(in.ds_aff);
      in.dy_cen = average * s.cwiseInverse() - sigma.cwiseProduct(in.ds_cen);
      in.dual_squared =
          (grad_f + nlp.EqualityTransposeTimes(lambda) - nlp.InequalityTransposeTimes(y))
              .squaredNorm();
      in.primal_squared = c.squaredNorm() + (g - s).squaredNorm();
      in.num_variables = n;
      in.num_constraints = int(me + y.size());
      in.tau = tau;
      const double centring = ChooseCentring(in, std::max(1e-6, mu_min / average),
                                             std::min(options.sigma_max, mu_max / average));
      mu = centring * average;
      dz = dz_aff + centring * dz_cen;
    } else {
      dz = cholesky.solve(rhs);
    }
    const VectorXd lambda_plus = lambda + (nlp.EqualityTimes(dz) + c).cwiseQuotient(delta_c);
    const VectorXd ds = nlp.InequalityTimes(dz) + g - s;
    const VectorXd dy = mu * s.cwiseInverse() - y - sigma.cwiseProduct(ds);

    const double alpha_y = FractionToBoundary(y, dy, tau);
    const double theta = Infeasibility(nlp, s);
    const double phi = BarrierObjective(nlp, s, mu);
    const double slope = grad_f.dot(dz) - mu * ds.cwiseQuotient(s).sum();
    if (theta_max < 0.0) {
      theta_max = 1e4 * std::max(1.0, theta);
      theta_min = 1e-4 * std::max(1.0, theta);
    }
    if (mu != filter_mu) {  // a new barrier problem: a new filter
      filter.clear();
      filter_mu = mu;
    }
    // Filter line search (Wachter & Biegler, section 2.3): a trial point is acceptable if the
    // filter allows it and it reduces the infeasibility theta or the barrier objective phi
    // enough; near feasibility, along a descent direction, phi must meet Armijo's condition
    // instead (an "f-type" step, which leaves the filter as it is).
    auto acceptable = [&](double theta_t, double phi_t, double alpha, bool* f_type) {
      if (!std::isfinite(phi_t) || theta_t > theta_max) return false;
      for (const auto& [theta_j, phi_j] : filter) {
        if (theta_t >= theta_j && phi_t >= phi_j) return false;
      }
      *f_type =
          slope < 0.0 && alpha * std::pow(-slope, 2.3) > std::pow(theta, 1.1) && theta <= theta_min;
      if (*f_type) return phi_t <= phi + 1e-4 * alpha * slope;
      return theta_t <= (1.0 - 1e-5) * theta || phi_t <= phi - 1e-5 * theta;
    };
    // Tries z + alpha step_z, s + alpha step_s.
    auto try_step = [&](const VectorXd& step_z, const VectorXd& step_s, double alpha, bool* f_type,
                        double* theta_t) {
      nlp.Scatter(z + alpha * step_z);
      const VectorXd s_trial = s + alpha * step_s;
      if (!nlp.Evaluate(false, nullptr)) return false;
      *theta_t = Infeasibility(nlp, s_trial);
      return acceptable(*theta_t, BarrierObjective(nlp, s_trial, mu), alpha, f_type);
    };
    double alpha = FractionToBoundary(s, ds, tau);
    short_steps = alpha < options.short_step ? short_steps + 1 : 0;
    VectorXd step_z = dz, step_s = ds;
    bool accepted = false, f_type = false;
    int trials = 0;
    for (; trials < options.max_backtracks && !accepted; ++trials) {
      double theta_t = 0.0;
      if (try_step(dz, ds, alpha, &f_type, &theta_t)) {
        accepted = true;
        break;
      }
      if (trials == 0 && theta_t >= theta) {
        // Second-order correction: the same matrix, with the constraint values at the trial
        // point (c_soc = alpha c + c(z + alpha dz)), corrects the step for the constraints'
        // curvature (the Maratos effect) before the step is cut.
        const VectorXd c_soc = alpha * c + nlp.Equalities();
        const VectorXd r_soc = alpha * (g - s) + (nlp.Inequalities() - (s + alpha * ds));
        const VectorXd rhs_soc =
            -grad_f -
            nlp.InequalityTransposeTimes(sigma.cwiseProduct(r_soc) - mu * s.cwiseInverse()) -
            nlp.EqualityTransposeTimes(lambda + c_soc.cwiseQuotient(delta_c));
        const VectorXd dz_soc = cholesky.solve(rhs_soc);
        const VectorXd ds_soc = nlp.InequalityTimes(dz_soc) + r_soc;
        const double alpha_soc = FractionToBoundary(s, ds_soc, tau);
        if (try_step(dz_soc, ds_soc, alpha_soc, &f_type, &theta_t)) {
          step_z = dz_soc;
          step_s = ds_soc;
          alpha = alpha_soc;
          accepted = true;
          ++trials;
          break;
        }
      }
      alpha *= 0.5;
    }
    if (!accepted && restorations < options.max_restorations) {
      // Restoration: no acceptable point along the step, so the constraint violation alone is
      // reduced (Levenberg-Marquardt on the penalised problem with its costs switched off),
      // from the current point. The slacks and their multipliers then start again from the
      // constraints' values, with a new filter.
      ++restorations;
      nlp.Scatter(z);
      Restore(problem, options.restoration_iterations);
      const VectorXd before = z;
      z = nlp.Gather();
      if (!nlp.Evaluate(true, &failed)) {
        z = before;  // the last iterate, which evaluates (the parameters end at z)
        result.status = OuterLoopStatus::kFailed;
        result.failure = "could not evaluate " + failed + " after the restoration phase";
        break;
      }
      g = nlp.Inequalities();
      s = PushedInside(g);
      y = mu * s.cwiseInverse();
      filter.clear();
      theta_max = -1.0;
      result.outer_iterations = iteration;
      const OuterIterationRecord rec =
          report(iteration, "interior_point:restoration", trials, 0.0);
      // A restoration that leaves the violation well above zero, no lower than where it
      // started or than where the last one ended, found a local minimum of the violation: no
      // feasible point is near (the caller's augmented-Lagrangian loop can confirm it).
      const bool no_progress =
          rec.max_violation > 0.9 * violation || rec.max_violation > 0.9 * last_restored_violation;
      last_restored_violation = rec.max_violation;
      if (rec.max_violation > options.tolerance && no_progress) {
        result.status = OuterLoopStatus::kStalled;
        break;
      }
      continue;
    }
    if (!accepted) {
      // No acceptable point along the step and no restoration left: take the shortest step
      // tried, and give up after a few such iterations in a row.
      ++failed_searches;
      alpha *= 2.0;
    } else {
      failed_searches = 0;
    }
    if (!accepted || !f_type) {
      filter.emplace_back((1.0 - 1e-5) * theta, phi - 1e-5 * theta);
    }
    const VectorXd z_before = z;
    z += alpha * step_z;
    s += alpha * step_s;
    lambda += alpha * (lambda_plus - lambda);
    y += alpha_y * dy;
    // Keep y within a factor 1e10 of the central path (IPOPT's kappa_Sigma), whose parameter
    // in free mode is the new point's average complementarity.
    const double centre = oracle ? std::min(1e3, s.dot(y) / double(y.size())) : mu;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      y[i] = std::clamp(y[i], centre / (1e10 * s[i]), 1e10 * centre / s[i]);
    }
    nlp.Scatter(z);
    if (!nlp.Evaluate(true, &failed)) {
      z = z_before;  // the last iterate, which evaluates (the parameters end at z)
      result.status = OuterLoopStatus::kFailed;
      result.failure = "could not evaluate " + failed + " at an accepted iterate";
      break;
    }
    result.outer_iterations = iteration;

    report(iteration, ToString(OuterPhase::kInteriorPoint), trials + 1,
           alpha * (step_z.size() ? step_z.lpNorm<Eigen::Infinity>() : 0.0));
    if (failed_searches >= 5) {
      result.status = OuterLoopStatus::kStalled;
      break;
    }
  }

  if (!result.converged &&
      (options.leave_best_iterate || result.status == OuterLoopStatus::kInterrupted)) {
    z = best_z;
    s = best_s;
    lambda = best_lambda;
    y = best_y;
  }
  // The parameters end at z: the last (or best) iterate, never a trial point or a point that
  // could not be evaluated.
  nlp.Scatter(z);
  // The multipliers into the constraint blocks (the last iterate's; the best one's otherwise).
  for (const NlpBlocks::Block& b : nlp.blocks()) {
    if (b.kind == Kind::kCost) continue;
    ConstraintBlock& block = problem->constraint_block(b.constraint);
    const VectorXd& v = b.kind == Kind::kEquality ? lambda : y;
    for (int i = 0; i < b.rows; ++i) block.lambda[size_t(i)] = v[b.first_row + i];
  }
  result.seconds = elapsed();
  result.violation = problem->Violation();
  result.objective = problem->Objective();
  result.failed_evaluations = problem->failures().count();
  result.last_failed_evaluation = problem->failures().Last();
  // The KKT residual with this method's own multipliers (MeasureKktResidual's estimates from
  // lambda and rho are the augmented Lagrangian's, not these).
  if (nlp.Evaluate(true, nullptr)) {
    const KktError e = Error(nlp, nlp.Gradient(), s, lambda, y, 0.0);
    result.kkt.stationarity = e.stationarity;
    result.kkt.complementarity = y.size() ? s.cwiseProduct(y).lpNorm<Eigen::Infinity>() : 0.0;
    result.kkt.feasibility = result.violation.max();
    result.kkt.multiplier_scale = e.scale;
    result.kkt.measured = true;
  }
  return result;
}

}  // namespace dirtrel
