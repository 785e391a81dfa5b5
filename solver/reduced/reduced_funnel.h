// DIRTREL's robust terms as functions of the nominal trajectory alone: the reduced
// formulation (docs/design.md, "The reduced formulation").
//
// The lifted formulation makes P_i and S_i decision variables, tied to y = (x, u, h) by the
// Riccati and funnel defects c(y, z) = 0, z = (P, S). Here z = z(y) is defined by those
// defects: the exact recursions (TVLQR backward, square-root funnel forward) compute it, and
// the robust outputs r(y, z(y)) (the funnel cost rows and the robust constraints g) become
// functions of y. Their reduced Jacobian
//
//   J = r_y + r_z Z,     Z = dz/dy = -c_z^-1 c_y,
//
// is composed from the lifted blocks' own Jacobians (lifted_terms.h) by two sweeps, without
// any factorisation, because c_z is block triangular with identity diagonal blocks
// (c = P_i - [...] defines P_i, c = S_{i+1} - [...] defines S_{i+1}):
//
//   tangent, J dY:  dP_{N-1} = 0;  dP_i = -(c^P_i,y dy + c^P_i,P_{i+1} dP_{i+1})   (backward)
//                   dS_0 = 0;  dS_{i+1} = -(c^S_i,y dy + c^S_i,P_{i+1} dP_{i+1} + c^S_i,S_i dS_i)
//                   dr = r_y dy + r_P dP + r_S dS                                   (forward)
//   adjoint, J' W:  gather g_z = r_z' W, g_y = r_y' W;
//                   mu_i = -g_{S_{i+1}}, then g += (c^S_i)' mu_i on S_i, P_{i+1}, y   (backward)
//                   nu_i = -g_{P_i},     then g += (c^P_i)' nu_i on P_{i+1}, y        (forward)
//                   J' W = g_y
//
// mu and nu are the multipliers of the funnel and Riccati defects (c_z' lambda = -r_z' W).
// One sweep costs about one Riccati recursion per column of dY or W.
#ifndef DIRTREL_SOLVER_REDUCED_REDUCED_FUNNEL_H_
#define DIRTREL_SOLVER_REDUCED_REDUCED_FUNNEL_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/robot_model.h"
#include "solver/dynamics/linearization_cache.h"
#include "solver/linalg/row_major.h"
#include "solver/problem.h"
#include "solver/transcription/funnel_variables.h"
#include "solver/transcription/lifted_terms.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

class ReducedFunnel {
 public:
  // One robust output: a lifted cost or inequality term, its rows in the output vector.
  struct Output {
    LiftedTermKind kind;  // kCost or kInequality
    std::string label;
    int first_row = 0;
    int rows = 0;
    std::vector<double> delta;
  };
  // Lets a caller change the lifted terms before they are used (a test breaks one stage).
  using TermEditor = std::function<void(std::vector<LiftedTerm>*)>;

  // A trajectory of N knots. The problem must define its robust part (problem.robust).
  ReducedFunnel(const Problem& problem, std::shared_ptr<const RobotModel> robot, int N,
                const TermEditor& edit = nullptr);

  // y = [x_0 .. x_{N-1}, u_0 .. u_{N-2}, h], the order of these columns.
  int num_variables() const { return time_step_column() + 1; }
  int state_column(int i) const { return i * nx_; }
  int input_column(int i) const { return N_ * nx_ + i * nu_; }
  int time_step_column() const { return N_ * nx_ + (N_ - 1) * nu_; }
  int num_rows() const { return num_rows_; }
  const std::vector<Output>& outputs() const { return outputs_; }

  // The recursions and every output at y (num_variables() values), with the blocks'
  // Jacobians if `jacobians`. False if the dynamics, TVLQR or a block cannot be evaluated or
  // the result is not finite.
  bool Evaluate(const double* y, bool jacobians);
  // Evaluate at the trajectory's values.
  bool Evaluate(const TrajectoryVariables& vars, bool jacobians);

  // After Evaluate: the outputs r(y, z(y)), and z(y) itself.
  const Eigen::VectorXd& residuals() const { return residuals_; }
  const FunnelVariables& funnel() const { return funnel_; }
  const TrajectoryVariables& trajectory() const { return vars_; }

  // After a successful Evaluate(.., true): J dY (num_rows x k) and J' W (num_variables x k);
  // std::logic_error otherwise.
  Eigen::MatrixXd Tangent(const Eigen::MatrixXd& dY) const;
  Eigen::MatrixXd Adjoint(const Eigen::MatrixXd& W) const;
  // The whole reduced Jacobian (num_rows x num_variables): adjoint sweeps, one per row, or
  // tangent sweeps, one per column, whichever are fewer.
  Eigen::MatrixXd Jacobian() const;
  // J' diag(weights) J (num_variables square; weights >= 0, one per row) by one tangent sweep
  // per column, without forming J; outputs whose rows all weigh 0 cost nothing beyond the
  // recursions' sweep. std::logic_error for a wrong size or a negative weight.
  Eigen::MatrixXd WeightedGram(const Eigen::VectorXd& weights) const;

 private:
  // A lifted term's residual and Jacobians at the last evaluation point.
  struct Evaluated {
    std::vector<double> residual;
    std::vector<RowMajorMatrix> jacobian;  // per argument (rows x argument size)
  };
  // The tangent sweep's recursions: dP (backward) and dS (forward) for the columns of dY.
  void Recursions(const Eigen::MatrixXd& dY, std::vector<Eigen::MatrixXd>* dP,
                  std::vector<Eigen::MatrixXd>* dS) const;
  // sum over the term's arguments other than `skip` of J_a d_a, d_a the argument's rows of
  // the tangent (dY, dP, dS).
  Eigen::MatrixXd Push(int term, int skip, const Eigen::MatrixXd& dY,
                       const std::vector<Eigen::MatrixXd>& dP,
                       const std::vector<Eigen::MatrixXd>& dS) const;
  // g_a += J_a' L for the term's arguments other than `skip`.
  void Pull(int term, int skip, const Eigen::MatrixXd& L, Eigen::MatrixXd* gY,
            std::vector<Eigen::MatrixXd>* gP, std::vector<Eigen::MatrixXd>* gS) const;
  int ArgumentSize(const LiftedArgument& a) const;
  void RequireJacobians() const;
  int YColumn(const LiftedArgument& a) const;

  const Problem problem_;
  const std::shared_ptr<const RobotModel> robot_;
  const int N_, nx_, nu_;
  TrajectoryVariables vars_;
  FunnelVariables funnel_;
  std::shared_ptr<LinearizationCache> cache_;
  std::vector<LiftedTerm> terms_;
  std::vector<Evaluated> evaluated_;
  std::vector<int> riccati_, funnel_defect_;  // per interval: the index into terms_
  std::vector<int> output_terms_;             // parallel to outputs_
  std::vector<Output> outputs_;
  int num_rows_ = 0;
  Eigen::VectorXd residuals_;
  bool has_jacobians_ = false;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_REDUCED_REDUCED_FUNNEL_H_
