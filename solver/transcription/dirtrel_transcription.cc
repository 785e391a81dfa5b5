#include "solver/transcription/dirtrel_transcription.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "plugins/loader.h"
#include "solver/dynamics/linearization.h"
#include "solver/error.h"
#include "solver/linalg/symmetric_sqrt.h"
#include "solver/lqr/tvlqr.h"
#include "solver/residuals/tvlqr_gain.h"
#include "solver/transcription/lifted_terms.h"
#include "solver/transcription/transcription.h"

namespace dirtrel {

Eigen::MatrixXd InitialFunnelFactor(const Eigen::MatrixXd& E1) {
  const int nx = int(E1.rows());
  if (nx == 0) return Eigen::MatrixXd(0, 0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (E1 + E1.transpose()));
  const double threshold = 1e-12 * std::max(1.0, eig.eigenvalues().cwiseAbs().maxCoeff());
  std::vector<int> keep;
  for (int k = 0; k < nx; ++k) {
    if (eig.eigenvalues()[k] > threshold) keep.push_back(k);
  }
  Eigen::MatrixXd F(nx, int(keep.size()));
  for (size_t j = 0; j < keep.size(); ++j) {
    F.col(j) = eig.eigenvectors().col(keep[j]) * std::sqrt(eig.eigenvalues()[keep[j]]);
  }
  return F;
}

std::vector<LinearizationCache::KnotPointers> CacheKnots(TrajectoryVariables* vars,
                                                         FunnelVariables* funnel) {
  std::vector<LinearizationCache::KnotPointers> knots;
  for (int i = 0; i + 1 < vars->N(); ++i) {
    knots.push_back({vars->state(i), vars->input(i), vars->time_step(),
                     funnel ? funnel->P(i + 1) : nullptr});
  }
  return knots;
}

FunnelVariables InitialFunnel(const Problem& problem, const RobotModel& robot,
                              const TrajectoryVariables& vars) {
  const int N = vars.N(), nx = vars.nx(), nw = robot.NumDisturbances();
  const Eigen::MatrixXd F = InitialFunnelFactor(problem.robust.E1);
  const int r = int(F.cols()), columns = r + nw;
  FunnelVariables funnel(N, nx, columns);
  const auto lin = LinearizeTrajectory(problem.integrator, robot, vars.StateMatrix(),
                                       vars.InputMatrix(), vars.h());
  const TvlqrResult lqr = SolveTvlqr(lin, problem.lqr.Q, problem.lqr.R, problem.lqr.QN);
  for (int i = 0; i < N; ++i) PackSymmetric(lqr.P[i], funnel.P(i));
  const Eigen::MatrixXd sqrt_D = SymmetricSqrt(problem.robust.D);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(nx, columns);
  S.leftCols(r) = F;
  funnel.SetS(0, S);
  for (int i = 0; i + 1 < N; ++i) {
    Eigen::MatrixXd next = (lin[i].A - lin[i].B * lqr.K[i]) * S;
    next.rightCols(nw) += lin[i].G * sqrt_D;
    S = next;
    funnel.SetS(i + 1, S);
  }
  return funnel;
}

bool ProjectLiftedVariables(const Problem& problem, const RobotModel& robot,
                            const TrajectoryVariables& vars, FunnelVariables* funnel) {
  FunnelVariables exact;
  try {
    exact = InitialFunnel(problem, robot, vars);
  } catch (const InputError&) {
    return false;
  }
  if (!exact.AllFinite()) return false;
  funnel->CopyValuesFrom(exact);
  return true;
}

std::vector<int> AddDirtrelTerms(const Problem& problem, std::shared_ptr<const RobotModel> robot,
                                 std::shared_ptr<const LinearizationCache> cache,
                                 TrajectoryVariables* vars, FunnelVariables* funnel,
                                 PenalizedProblem* out) {
  AddDirtranTerms(problem, robot, vars, out);
  std::vector<int> lifted_defects;
  const int N = vars->N(), nx = vars->nx(), c = funnel->columns();
  const int np = funnel->packed_size();
  ceres::Problem& cp = out->problem();
  for (int i = 0; i < N; ++i) {
    cp.AddParameterBlock(funnel->P(i), np);
    cp.AddParameterBlock(funnel->S(i), nx * c);
  }
  cp.SetParameterBlockConstant(funnel->P(N - 1));  // P_N = Q_N
  cp.SetParameterBlockConstant(funnel->S(0));      // S_1 = [E_1^1/2, 0]
  for (LiftedTerm& term : MakeLiftedTerms(problem, cache, N, c, RobotOutputsOf(robot))) {
    std::vector<double*> blocks;
    for (const LiftedArgument& a : term.arguments) {
      blocks.push_back(ArgumentPointer(a, vars, funnel));
    }
    switch (term.kind) {
      case LiftedTermKind::kRiccatiDefect:
      case LiftedTermKind::kFunnelDefect:
        lifted_defects.push_back(out->NumConstraintBlocks());
        out->AddEquality(std::move(term.function), blocks, term.label);
        break;
      case LiftedTermKind::kCost:
        out->AddCost(std::move(term.function), blocks, term.label, "robust");
        break;
      case LiftedTermKind::kInequality:
        out->AddInequality(std::move(term.function), blocks, term.label, term.delta);
        break;
    }
  }
  return lifted_defects;
}

std::unique_ptr<DirtrelProblem> MakeDirtrelProblem(const Problem& problem,
                                                   std::shared_ptr<const RobotModel> robot,
                                                   TrajectoryVariables* vars) {
  auto d = std::make_unique<DirtrelProblem>();
  d->funnel = InitialFunnel(problem, *robot, *vars);
  d->cache = std::make_shared<LinearizationCache>(
      robot, problem.integrator, CacheKnots(vars, &d->funnel), problem.solver.threads);
  d->cache->EnableClosedLoop(problem.lqr.R);
  ceres::Problem::Options options;
  options.evaluation_callback = d->cache.get();
  d->penalized = std::make_unique<PenalizedProblem>(options);
  d->lifted_defects =
      AddDirtrelTerms(problem, robot, d->cache, vars, &d->funnel, d->penalized.get());
  return d;
}

LiftedFunnel EvaluateLiftedFunnel(const Problem& problem, const RobotModel& robot,
                                  const TrajectoryVariables& vars, const FunnelVariables& funnel) {
  const int N = vars.N();
  const auto lin = LinearizeTrajectory(problem.integrator, robot, vars.StateMatrix(),
                                       vars.InputMatrix(), vars.h());
  LiftedFunnel out;
  const RobustSpec& rs = problem.robust;
  for (int i = 0; i < N; ++i) {
    out.P.push_back(funnel.PMatrix(i));
    const Eigen::MatrixXd S = funnel.SMatrix(i);
    out.E.push_back(S * S.transpose());
  }
  for (int i = 0; i + 1 < N; ++i) {
    DynMatrix<double> K;
    TvlqrGain<double>(lin[i].A, lin[i].B, out.P[i + 1], problem.lqr.R, &K);
    out.K.push_back(K);
    const Eigen::MatrixXd S = funnel.SMatrix(i);
    out.robust_cost += (rs.Ql * S * S.transpose()).trace() +
                       (rs.Rl * K * S * S.transpose() * K.transpose()).trace();
  }
  const Eigen::MatrixXd SN = funnel.SMatrix(N - 1);
  out.robust_cost += (rs.QNl * SN * SN.transpose()).trace();
  return out;
}

}  // namespace dirtrel
