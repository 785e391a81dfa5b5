#include "solver/reduced/reduced_funnel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "plugins/loader.h"
#include "solver/transcription/dirtrel_transcription.h"

namespace dirtrel {
namespace {

// The defined variable's argument: P_i is the Riccati defect's 5th, S_{i+1} the funnel
// defect's 6th (lifted_terms.h).
constexpr int kRiccatiSelf = 4;
constexpr int kFunnelSelf = 5;

// The rows of a sweep's matrices that an argument stands for: its P_i or S_i block (P, S), or
// the `size` rows of y from `column` (the state, input or time step).
template <class Matrix, class Blocks>
auto ArgumentRows(const LiftedArgument& a, int column, int size, Matrix& y, Blocks& P, Blocks& S)
    -> decltype(y.middleRows(0, 0)) {
  switch (a.variable) {
    case LiftedVariable::kRiccati:
      return P[size_t(a.knot)].topRows(P[size_t(a.knot)].rows());
    case LiftedVariable::kFunnel:
      return S[size_t(a.knot)].topRows(S[size_t(a.knot)].rows());
    default:
      return y.middleRows(column, size);
  }
}

}  // namespace

ReducedFunnel::ReducedFunnel(const Problem& problem, std::shared_ptr<const RobotModel> robot, int N,
                             const TermEditor& edit)
    : problem_(problem),
      robot_(std::move(robot)),
      N_(N),
      nx_(robot_->NumStates()),
      nu_(robot_->NumInputs()),
      vars_(N, nx_, nu_) {
  const int columns =
      int(InitialFunnelFactor(problem.robust.E1).cols()) + robot_->NumDisturbances();
  funnel_ = FunnelVariables(N, nx_, columns);
  cache_ = std::make_shared<LinearizationCache>(robot_, problem.integrator,
                                                CacheKnots(&vars_, &funnel_), 1);
  cache_->EnableClosedLoop(problem.lqr.R);
  terms_ = MakeLiftedTerms(problem, cache_, N, columns, RobotOutputsOf(robot_));
  if (edit) edit(&terms_);
  riccati_.assign(size_t(N - 1), -1);
  funnel_defect_.assign(size_t(N - 1), -1);
  for (int t = 0; t < int(terms_.size()); ++t) {
    const LiftedTerm& term = terms_[size_t(t)];
    switch (term.kind) {
      case LiftedTermKind::kRiccatiDefect:
        riccati_[size_t(term.interval)] = t;
        break;
      case LiftedTermKind::kFunnelDefect:
        funnel_defect_[size_t(term.interval)] = t;
        break;
      case LiftedTermKind::kCost:
      case LiftedTermKind::kInequality:
        outputs_.push_back(
            {term.kind, term.label, num_rows_, term.function->num_residuals(), term.delta});
        output_terms_.push_back(t);
        num_rows_ += term.function->num_residuals();
        break;
    }
  }
  evaluated_.resize(terms_.size());
  for (size_t t = 0; t < terms_.size(); ++t) {
    const LiftedTerm& term = terms_[t];
    const int rows = term.function->num_residuals();
    evaluated_[t].residual.assign(size_t(rows), 0.0);
    for (const LiftedArgument& a : term.arguments) {
      evaluated_[t].jacobian.emplace_back(rows, ArgumentSize(a));
    }
  }
  residuals_ = Eigen::VectorXd::Zero(num_rows_);
}

int ReducedFunnel::ArgumentSize(const LiftedArgument& a) const {
  switch (a.variable) {
    case LiftedVariable::kState:
      return nx_;
    case LiftedVariable::kInput:
      return nu_;
    case LiftedVariable::kTimeStep:
      return 1;
    case LiftedVariable::kRiccati:
      return funnel_.packed_size();
    case LiftedVariable::kFunnel:
      return nx_ * funnel_.columns();
  }
  return 0;
}

int ReducedFunnel::YColumn(const LiftedArgument& a) const {
  switch (a.variable) {
    case LiftedVariable::kState:
      return state_column(a.knot);
    case LiftedVariable::kInput:
      return input_column(a.knot);
    case LiftedVariable::kTimeStep:
      return time_step_column();
    default:
      return -1;
  }
}

bool ReducedFunnel::Evaluate(const TrajectoryVariables& vars, bool jacobians) {
  std::vector<double> y(static_cast<size_t>(num_variables()));
  for (int i = 0; i < N_; ++i) std::copy_n(vars.state(i), nx_, y.begin() + state_column(i));
  for (int i = 0; i + 1 < N_; ++i) {
    std::copy_n(vars.input(i), nu_, y.begin() + input_column(i));
  }
  y[size_t(time_step_column())] = vars.h();
  return Evaluate(y.data(), jacobians);
}

bool ReducedFunnel::Evaluate(const double* y, bool jacobians) {
  has_jacobians_ = false;
  for (int i = 0; i < N_; ++i) std::copy_n(y + state_column(i), nx_, vars_.state(i));
  for (int i = 0; i + 1 < N_; ++i) std::copy_n(y + input_column(i), nu_, vars_.input(i));
  vars_.set_h(y[time_step_column()]);
  if (!ProjectLiftedVariables(problem_, *robot_, vars_, &funnel_)) return false;
  cache_->PrepareForEvaluation(jacobians, true);
  std::vector<double*> parameters, jacobian_pointers;
  for (size_t t = 0; t < terms_.size(); ++t) {
    const LiftedTerm& term = terms_[t];
    // Without Jacobians only the outputs are needed: the defects are zero by construction.
    const bool defect =
        term.kind == LiftedTermKind::kRiccatiDefect || term.kind == LiftedTermKind::kFunnelDefect;
    if (defect && !jacobians) continue;
    Evaluated& e = evaluated_[t];
    parameters.clear();
    jacobian_pointers.clear();
    for (size_t a = 0; a < term.arguments.size(); ++a) {
      parameters.push_back(ArgumentPointer(term.arguments[a], &vars_, &funnel_));
      jacobian_pointers.push_back(e.jacobian[a].data());
    }
    if (!term.function->Evaluate(parameters.data(), e.residual.data(),
                                 jacobians ? jacobian_pointers.data() : nullptr)) {
      return false;
    }
    bool finite = std::all_of(e.residual.begin(), e.residual.end(),
                              [](double v) { return std::isfinite(v); });
    for (size_t a = 0; jacobians && finite && a < e.jacobian.size(); ++a) {
      finite = e.jacobian[a].allFinite();
    }
    if (!finite) return false;
  }
  for (size_t k = 0; k < outputs_.size(); ++k) {
    const std::vector<double>& r = evaluated_[size_t(output_terms_[k])].residual;
    residuals_.segment(outputs_[k].first_row, outputs_[k].rows) =
        Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(r.size()));
  }
  has_jacobians_ = jacobians;
  return true;
}

Eigen::MatrixXd ReducedFunnel::Push(int t, int skip, const Eigen::MatrixXd& dY,
                                    const std::vector<Eigen::MatrixXd>& dP,
                                    const std::vector<Eigen::MatrixXd>& dS) const {
  const LiftedTerm& term = terms_[size_t(t)];
  const Evaluated& e = evaluated_[size_t(t)];
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(term.function->num_residuals(), dY.cols());
  for (int a = 0; a < int(term.arguments.size()); ++a) {
    if (a == skip) continue;
    const LiftedArgument& arg = term.arguments[size_t(a)];
    out.noalias() += e.jacobian[size_t(a)] *
                     ArgumentRows(arg, YColumn(arg), ArgumentSize(arg), dY, dP, dS);
  }
  return out;
}

void ReducedFunnel::Pull(int t, int skip, const Eigen::MatrixXd& L, Eigen::MatrixXd* gY,
                         std::vector<Eigen::MatrixXd>* gP, std::vector<Eigen::MatrixXd>* gS) const {
  const LiftedTerm& term = terms_[size_t(t)];
  const Evaluated& e = evaluated_[size_t(t)];
  for (int a = 0; a < int(term.arguments.size()); ++a) {
    if (a == skip) continue;
    const LiftedArgument& arg = term.arguments[size_t(a)];
    ArgumentRows(arg, YColumn(arg), ArgumentSize(arg), *gY, *gP, *gS).noalias() +=
        e.jacobian[size_t(a)].transpose() * L;
  }
}

void ReducedFunnel::RequireJacobians() const {
  if (!has_jacobians_) {
    throw std::logic_error("ReducedFunnel: a sweep needs Evaluate(..., jacobians = true) first");
  }
}

void ReducedFunnel::Recursions(const Eigen::MatrixXd& dY, std::vector<Eigen::MatrixXd>* dP,
                               std::vector<Eigen::MatrixXd>* dS) const {
  RequireJacobians();
  const Eigen::Index k = dY.cols();
  dP->assign(size_t(N_), Eigen::MatrixXd::Zero(funnel_.packed_size(), k));
  dS->assign(size_t(N_), Eigen::MatrixXd::Zero(nx_ * funnel_.columns(), k));
  for (int i = N_ - 2; i >= 0; --i) {
    (*dP)[size_t(i)] = -Push(riccati_[size_t(i)], kRiccatiSelf, dY, *dP, *dS);
  }
  for (int i = 0; i + 1 < N_; ++i) {
    (*dS)[size_t(i + 1)] = -Push(funnel_defect_[size_t(i)], kFunnelSelf, dY, *dP, *dS);
  }
}

Eigen::MatrixXd ReducedFunnel::Tangent(const Eigen::MatrixXd& dY) const {
  std::vector<Eigen::MatrixXd> dP, dS;
  Recursions(dY, &dP, &dS);
  const Eigen::Index k = dY.cols();
  Eigen::MatrixXd out(num_rows_, k);
  for (size_t o = 0; o < outputs_.size(); ++o) {
    out.middleRows(outputs_[o].first_row, outputs_[o].rows) =
        Push(output_terms_[o], -1, dY, dP, dS);
  }
  return out;
}

Eigen::MatrixXd ReducedFunnel::Adjoint(const Eigen::MatrixXd& W) const {
  RequireJacobians();
  const Eigen::Index k = W.cols();
  Eigen::MatrixXd gY = Eigen::MatrixXd::Zero(num_variables(), k);
  std::vector<Eigen::MatrixXd> gP(size_t(N_), Eigen::MatrixXd::Zero(funnel_.packed_size(), k));
  std::vector<Eigen::MatrixXd> gS(size_t(N_), Eigen::MatrixXd::Zero(nx_ * funnel_.columns(), k));
  for (size_t o = 0; o < outputs_.size(); ++o) {
    Pull(output_terms_[o], -1, W.middleRows(outputs_[o].first_row, outputs_[o].rows), &gY, &gP,
         &gS);
  }
  for (int i = N_ - 2; i >= 0; --i) {
    const Eigen::MatrixXd mu = -gS[size_t(i + 1)];
    Pull(funnel_defect_[size_t(i)], kFunnelSelf, mu, &gY, &gP, &gS);
  }
  for (int i = 0; i + 1 < N_; ++i) {
    const Eigen::MatrixXd nu = -gP[size_t(i)];
    Pull(riccati_[size_t(i)], kRiccatiSelf, nu, &gY, &gP, &gS);
  }
  return gY;
}

Eigen::MatrixXd ReducedFunnel::WeightedGram(const Eigen::VectorXd& weights) const {
  if (weights.size() != num_rows_ || (weights.array() < 0.0).any()) {
    throw std::logic_error("ReducedFunnel::WeightedGram: give one weight >= 0 per output row");
  }
  const int n = num_variables();
  const Eigen::MatrixXd dY = Eigen::MatrixXd::Identity(n, n);
  std::vector<Eigen::MatrixXd> dP, dS;
  Recursions(dY, &dP, &dS);
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  for (size_t o = 0; o < outputs_.size(); ++o) {
    const Eigen::VectorXd w = weights.segment(outputs_[o].first_row, outputs_[o].rows);
    if (!(w.array() > 0.0).any()) continue;
    const Eigen::MatrixXd rows =
        w.cwiseSqrt().asDiagonal() * Push(output_terms_[o], -1, dY, dP, dS);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(rows.transpose());
  }
  return gram.selfadjointView<Eigen::Lower>();
}

Eigen::MatrixXd ReducedFunnel::Jacobian() const {
  if (num_rows_ <= num_variables()) {
    return Adjoint(Eigen::MatrixXd::Identity(num_rows_, num_rows_)).transpose();
  }
  return Tangent(Eigen::MatrixXd::Identity(num_variables(), num_variables()));
}

}  // namespace dirtrel
