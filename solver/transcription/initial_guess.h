// Initial guesses for the decision variables.
//
// LinearInitialGuess: duration T0 (problem.initial_guess.duration, or the middle of the time
// bounds), h = T0 / (N - 1); configurations interpolated linearly from x0 to goal and their
// rates set to the consistent constant (q_goal - q_0) / T0 at the interior knots (the robot's
// NumConfigurations() says which states are rates); inputs 0. Interpolating the whole state
// (rates 0 while positions move) left the pendulum's feasibility phase stuck
// (docs/design.md: convergence).
// A robot with NumConfigurations() == 0 gets every state interpolated.
//
// GuessFromSolution: a warm start from a previous solution.json, resampled in normalised time
// when its N differs.
#ifndef DIRTREL_SOLVER_TRANSCRIPTION_INITIAL_GUESS_H_
#define DIRTREL_SOLVER_TRANSCRIPTION_INITIAL_GUESS_H_

#include "dirtrel/robot_model.h"
#include "solver/problem.h"
#include "solver/solution.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

double InitialDuration(const Problem& problem);

TrajectoryVariables LinearInitialGuess(const Problem& problem, const RobotModel& robot);

// Throws InputError when the solution's dimensions do not match the problem's robot.
TrajectoryVariables GuessFromSolution(const Problem& problem, const RobotModel& robot,
                                      const Solution& previous,
                                      const std::string& source);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TRANSCRIPTION_INITIAL_GUESS_H_
