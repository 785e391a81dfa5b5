// The terms of DIRTREL's lifted formulation, each a residual block with its arguments named by
// role (x_i, u_i, h, P_i, S_i) instead of by pointer:
//   per interval i   Riccati defect (x_i, u_i, h, P_{i+1}, P_i)             defines P_i
//                    funnel defect (x_i, u_i, h, P_{i+1}, S_i, S_{i+1})      defines S_{i+1}
//                    funnel cost (x_i, u_i, h, P_{i+1}, S_i)                 robust cost
//                    robust input bounds (x_i, u_i, h, P_{i+1}, S_i)         inequality
//   terminal         terminal funnel cost (S_{N-1})                           robust cost
//   per knot i       robust state bounds, robust obstacles, robust output
//                    obstacles (x_i, S_i)                                    inequality
// The lifted transcription (dirtrel_transcription.h) adds them to a Ceres problem with P and
// S as decision variables; the reduced one (reduced/reduced_funnel.h) composes the same
// blocks' Jacobians through the recursions that define P and S.
#ifndef DIRTREL_SOLVER_TRANSCRIPTION_LIFTED_TERMS_H_
#define DIRTREL_SOLVER_TRANSCRIPTION_LIFTED_TERMS_H_

#include <ceres/cost_function.h>

#include <memory>
#include <string>
#include <vector>

#include "dirtrel/robot_outputs.h"
#include "solver/dynamics/linearization_cache.h"
#include "solver/problem.h"
#include "solver/transcription/funnel_variables.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

enum class LiftedVariable { kState, kInput, kTimeStep, kRiccati, kFunnel };

struct LiftedArgument {
  LiftedVariable variable;
  int knot = 0;  // unused for the time step
};

enum class LiftedTermKind { kRiccatiDefect, kFunnelDefect, kCost, kInequality };

struct LiftedTerm {
  LiftedTermKind kind;
  int interval = 0;  // i of the defects above (the defined variable is P_i or S_{i+1})
  std::unique_ptr<ceres::CostFunction> function;
  std::vector<LiftedArgument> arguments;
  std::string label;
  std::vector<double> delta;  // inequalities: the barrier's scale per row (empty: 1)
};

// Every term of the table above, in the order the lifted transcription adds them. `columns` is
// the funnel factor's width r + nw.
// `outputs` (the robot's task-space outputs, nullptr: none) are needed when the problem has
// output obstacles, whose robust versions follow the state obstacles'.
std::vector<LiftedTerm> MakeLiftedTerms(const Problem& problem,
                                        std::shared_ptr<const LinearizationCache> cache, int N,
                                        int columns,
                                        const std::shared_ptr<const RobotOutputs>& outputs);

// The storage an argument refers to.
double* ArgumentPointer(const LiftedArgument& a, TrajectoryVariables* vars,
                        FunnelVariables* funnel);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TRANSCRIPTION_LIFTED_TERMS_H_
