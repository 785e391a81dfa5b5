// Which DIRTREL formulation `auto` runs: the one whose linear algebra per Gauss-Newton
// iteration costs fewer flops by the cost model below (docs/benchmarks.md has the measured
// times per iteration it stands for).
//
//   lifted:   the banded factorisation of N stages of n_s = ny + np + nx c variables,
//             about N n_s^3 / 3 flops, with np = nx (nx + 1) / 2, c = r + nw columns of S;
//   reduced:  forming J'J of the m dense robust rows over the n = N nx + (N - 1) nu + 1
//             variables and factoring it: about m n^2 + n^3 / 3 flops.
#ifndef DIRTREL_SOLVER_REDUCED_FORMULATION_CHOICE_H_
#define DIRTREL_SOLVER_REDUCED_FORMULATION_CHOICE_H_

#include "dirtrel/robot_model.h"
#include "solver/problem.h"

namespace dirtrel {

struct FormulationCost {
  double lifted_flops = 0.0;
  double reduced_flops = 0.0;
};
FormulationCost EstimateFormulationCost(const Problem& problem, const RobotModel& robot);

// kReduced or kLifted for `problem` (whose formulation may be kAuto).
Formulation ChooseFormulation(const Problem& problem, const RobotModel& robot);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_REDUCED_FORMULATION_CHOICE_H_
