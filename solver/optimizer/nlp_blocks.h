// A PenalizedProblem read as the nonlinear program it stands for, block by block:
//
//     min_z  f(z) = 1/2 sum_b |r_b(z)|^2   subject to   c(z) = 0,   g(z) >= 0,
//
// where z stacks the problem's free parameter blocks (constant ones, such as a fixed time
// step, are not variables), r_b are the cost terms' raw residuals, c the equality blocks' raw
// values and g the inequality blocks'. Every block is evaluated through its own cost function,
// with its Jacobian on the block's columns; nothing is penalised. Solvers that keep their own
// multipliers (interior_point.h) use it.
//
// Rows: c and g stack their blocks in the order the problem added them; columns follow the
// order in which the blocks (costs, then constraints) first use the parameter blocks, so that
// the order, and with it the factorisation's rounding, is the same in every run.
#ifndef DIRTREL_SOLVER_OPTIMIZER_NLP_BLOCKS_H_
#define DIRTREL_SOLVER_OPTIMIZER_NLP_BLOCKS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/constraints/penalized_problem.h"

namespace dirtrel {

class NlpBlocks {
 public:
  enum class Kind { kCost, kEquality, kInequality };

  struct Block {
    Kind kind = Kind::kCost;
    std::string label;
    RawBlock raw;
    int constraint = -1;  // index into PenalizedProblem::constraint_block (else -1)
    int first_row = 0;    // in r (costs), c or g
    int rows = 0;
    // The block's free coordinates (the entries of its parameter blocks that are variables):
    // for each, its parameter block (index into raw.parameters), its entry in that block, its
    // column in z, and its index among all the block's coordinates (the parameter blocks'
    // entries stacked in order, constant ones included).
    std::vector<int> parameter, entry, columns, local;
    int local_size = 0;  // the entries of all its parameter blocks, constant ones included
    double* Coordinate(size_t j) const { return raw.parameters[size_t(parameter[j])] + entry[j]; }
    // At the last Evaluate: the values, and the Jacobian rows x columns.size() (free
    // coordinates only).
    Eigen::VectorXd value;
    Eigen::MatrixXd jacobian;
  };

  explicit NlpBlocks(PenalizedProblem* problem);

  int num_variables() const { return num_variables_; }
  int num_equalities() const { return num_equalities_; }
  int num_inequalities() const { return num_inequalities_; }
  const std::vector<Block>& blocks() const { return blocks_; }

  // z from the parameter blocks, and back.
  Eigen::VectorXd Gather() const;
  void Scatter(const Eigen::VectorXd& z);

  // Evaluates every block at the parameter blocks' current values, with Jacobians if asked.
  // False if a block fails or returns a non-finite value; `failed` then names it.
  bool Evaluate(bool jacobians, std::string* failed);

  // From the last Evaluate: f, grad f = sum J_r' r, c and g.
  double Objective() const;
  Eigen::VectorXd Gradient() const;
  Eigen::VectorXd Equalities() const;
  Eigen::VectorXd Inequalities() const;
  // J_c' a (a: one entry per equality row) and J_g' b (one per inequality row).
  Eigen::VectorXd EqualityTransposeTimes(const Eigen::VectorXd& a) const;
  Eigen::VectorXd InequalityTransposeTimes(const Eigen::VectorXd& b) const;
  // J_c v and J_g v (v: one entry per variable).
  Eigen::VectorXd EqualityTimes(const Eigen::VectorXd& v) const;
  Eigen::VectorXd InequalityTimes(const Eigen::VectorXd& v) const;

  // The Hessian of w' r_b in block b's free coordinates (columns.size() square) at the current
  // parameter values: the block's exact one where it has one (RawBlock::hessian) and it can be
  // evaluated, else by central differences of the exact gradient J_b' w, symmetrised. The
  // step per coordinate is eps^(1/3) (1 + |z_k|), which balances truncation (O(step^2)) and
  // rounding (O(eps / step)). The parameter blocks are restored. False if an evaluation fails.
  bool BlockHessian(int b, const Eigen::VectorXd& w, Eigen::MatrixXd* hessian) const;

 private:
  bool EvaluateBlock(const Block& block, double* value, Eigen::MatrixXd* jacobian) const;
  // Sums J' v over the blocks of `kind` (v indexed by that kind's rows).
  Eigen::VectorXd TransposeTimes(Kind kind, const Eigen::VectorXd& v) const;
  // J v over the blocks of `kind`, stacked by that kind's `rows` rows.
  Eigen::VectorXd Times(Kind kind, int rows, const Eigen::VectorXd& v) const;
  Eigen::VectorXd Stack(Kind kind, int rows) const;

  std::vector<Block> blocks_;
  // EvaluateBlock's row-major Jacobians and their pointers (so one NlpBlocks is not for
  // concurrent use).
  mutable std::vector<double> scratch_;
  mutable std::vector<double*> pointers_;
  std::vector<double*> parameters_;  // the free parameter blocks, in column order
  std::vector<int> sizes_, offsets_;
  int num_variables_ = 0, num_costs_ = 0, num_equalities_ = 0, num_inequalities_ = 0;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_NLP_BLOCKS_H_
