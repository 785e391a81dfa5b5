#include "solver/simulation/success_criterion.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "common/join.h"
#include "solver/error.h"

namespace dirtrel {

double WrapAngle(double angle) {
  double r = std::remainder(angle, 2.0 * M_PI);  // [-pi, pi]
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}

int FindState(const std::vector<std::string>& state_names, const std::string& name) {
  for (size_t i = 0; i < state_names.size(); ++i) {
    if (state_names[i] == name) return static_cast<int>(i);
  }
  if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) {
    return std::atoi(name.c_str());
  }
  return -1;
}

Eigen::VectorXd DefaultGoalTolerance(int nx) {
  return Eigen::VectorXd::Constant(nx, kDefaultGoalTolerance);
}

SuccessCriterion SwingUpCriterion(const std::vector<std::string>& state_names) {
  const int angle = FindState(state_names, "theta");
  const int rate = FindState(state_names, "thetadot");
  if (angle < 0 || rate < 0) {
    throw InputError("success criterion: no states named 'theta' and 'thetadot' among [" +
                     Join(state_names) +
                     "]; say which to judge with --angle_state and --rate_state");
  }
  SuccessCriterion c;
  c.angle_states = {angle};
  c.rate_states = {rate};
  return c;
}

void CheckCriterion(const SuccessCriterion& criterion, int nx) {
  if (criterion.goal_tolerance.size() > 0) {
    if (criterion.goal_tolerance.size() != nx) {
      throw InputError("success criterion: simulation.goal_tolerance has " +
                       std::to_string(criterion.goal_tolerance.size()) + " entries, but nx = " +
                       std::to_string(nx) + "; give one tolerance per state");
    }
    bool judged = false;
    for (int j = 0; j < nx; ++j) {
      if (!(criterion.goal_tolerance[j] > 0.0)) {
        throw InputError("success criterion: simulation.goal_tolerance entry " +
                         std::to_string(j) + " must be > 0 (.inf: not judged)");
      }
      judged = judged || std::isfinite(criterion.goal_tolerance[j]);
    }
    if (!judged) {
      throw InputError("success criterion: every simulation.goal_tolerance is .inf, so no "
                       "state is judged; give a finite tolerance for at least one state");
    }
    for (int a : criterion.angle_states) {
      if (a < 0 || a >= nx) {
        throw InputError("success criterion: angle state " + std::to_string(a) +
                         " is out of range (nx = " + std::to_string(nx) + ")");
      }
    }
    return;
  }
  if (criterion.angle_states.empty() && criterion.rate_states.empty()) {
    throw InputError("success criterion: no state is judged; give --angle_state or --rate_state");
  }
  for (const std::vector<int>* list : {&criterion.angle_states, &criterion.rate_states}) {
    for (int i : *list) {
      if (i < 0 || i >= nx) {
        throw InputError("success criterion: state index " + std::to_string(i) +
                         " is out of range (nx = " + std::to_string(nx) + ")");
      }
    }
  }
  if (!(criterion.angle_tolerance >= 0.0) || !(criterion.rate_tolerance >= 0.0)) {
    throw InputError("success criterion: tolerances must be non-negative");
  }
}

Verdict Judge(const SuccessCriterion& criterion, const Eigen::VectorXd& x_final,
              const Eigen::VectorXd& goal, bool diverged) {
  if (x_final.size() != goal.size()) {
    throw InputError("success criterion: the goal has " + std::to_string(goal.size()) +
                     " entries, the state " + std::to_string(x_final.size()));
  }
  CheckCriterion(criterion, static_cast<int>(goal.size()));
  Verdict v;
  if (criterion.goal_tolerance.size() > 0) {
    double worst_ratio = -1.0;
    for (int j = 0; j < goal.size(); ++j) {
      const double tolerance = criterion.goal_tolerance[j];
      if (!std::isfinite(tolerance)) continue;
      const bool angle = std::find(criterion.angle_states.begin(), criterion.angle_states.end(),
                                   j) != criterion.angle_states.end();
      const double d = x_final[j] - goal[j];
      const double e = std::abs(angle ? WrapAngle(d) : d);
      const double ratio = std::isnan(e) ? std::numeric_limits<double>::infinity() : e / tolerance;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        v.worst_state = j;
        v.worst_state_error = e;
      }
    }
    std::ostringstream reason;
    if (diverged || !x_final.allFinite()) {
      reason << "the simulation diverged";
    } else if (worst_ratio > 1.0) {
      reason << "final state " << v.worst_state << " is " << v.worst_state_error
             << " from the goal > tolerance " << criterion.goal_tolerance[v.worst_state];
    } else {
      v.success = true;
      reason << "every state within its tolerance";
    }
    v.reason = reason.str();
    return v;
  }
  for (int a : criterion.angle_states) {
    const double e = std::abs(WrapAngle(x_final[a] - goal[a]));
    v.angle_error = std::isnan(e) ? e : std::max(v.angle_error, e);
  }
  for (int r : criterion.rate_states) {
    const double e = std::abs(x_final[r] - goal[r]);
    v.rate_error = std::isnan(e) ? e : std::max(v.rate_error, e);
  }
  std::ostringstream reason;
  if (diverged || !x_final.allFinite()) {
    reason << "the simulation diverged";
  } else if (!(v.angle_error <= criterion.angle_tolerance)) {
    reason << "final angle error " << v.angle_error << " rad > " << criterion.angle_tolerance;
  } else if (!(v.rate_error <= criterion.rate_tolerance)) {
    reason << "final rate error " << v.rate_error << " > " << criterion.rate_tolerance;
  } else {
    v.success = true;
    reason << "within tolerances";
  }
  v.reason = reason.str();
  return v;
}

}  // namespace dirtrel
