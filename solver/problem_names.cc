#include "solver/problem_names.h"

#include <cstddef>
#include <string>

namespace dirtrel {

const char* ToString(Integrator integrator) {
  switch (integrator) {
    case Integrator::kEuler:
      return "euler";
    case Integrator::kMidpoint:
      return "midpoint";
    case Integrator::kRk4:
      return "rk4";
  }
  return "unknown";
}

const char* ToString(Method method) {
  switch (method) {
    case Method::kDirtran:
      return "dirtran";
    case Method::kDirtrel:
      return "dirtrel";
  }
  return "unknown";
}

const char* ToString(RobustRule rule) {
  switch (rule) {
    case RobustRule::kPaper:
      return "paper";
    case RobustRule::kSupport:
      return "support";
  }
  return "unknown";
}

const char* ToString(InequalityMethod method) {
  switch (method) {
    case InequalityMethod::kPenalty:
      return "penalty";
    case InequalityMethod::kBarrier:
      return "barrier";
  }
  return "unknown";
}

const char* ToString(InnerSolver solver) {
  switch (solver) {
    case InnerSolver::kProjected:
      return "projected";
    case InnerSolver::kCeres:
      return "ceres";
    case InnerSolver::kAuto:
      return "auto";
  }
  return "unknown";
}

const char* ToString(Formulation formulation) {
  switch (formulation) {
    case Formulation::kAuto:
      return "auto";
    case Formulation::kReduced:
      return "reduced";
    case Formulation::kLifted:
      return "lifted";
  }
  return "unknown";
}

namespace {

// Finds `name` among the ToString names of `values`.
template <typename Enum, size_t kCount>
bool ParseEnum(const std::string& name, const Enum (&values)[kCount], Enum* out) {
  for (Enum value : values) {
    if (name == ToString(value)) {
      *out = value;
      return true;
    }
  }
  return false;
}

}  // namespace

bool ParseIntegrator(const std::string& name, Integrator* out) {
  const Integrator values[] = {Integrator::kEuler, Integrator::kMidpoint, Integrator::kRk4};
  return ParseEnum(name, values, out);
}

bool ParseMethod(const std::string& name, Method* out) {
  const Method values[] = {Method::kDirtran, Method::kDirtrel};
  return ParseEnum(name, values, out);
}

bool ParseRobustRule(const std::string& name, RobustRule* out) {
  const RobustRule values[] = {RobustRule::kPaper, RobustRule::kSupport};
  return ParseEnum(name, values, out);
}

bool ParseInequalityMethod(const std::string& name, InequalityMethod* out) {
  const InequalityMethod values[] = {InequalityMethod::kPenalty, InequalityMethod::kBarrier};
  return ParseEnum(name, values, out);
}

bool ParseInnerSolver(const std::string& name, InnerSolver* out) {
  const InnerSolver values[] = {InnerSolver::kProjected, InnerSolver::kCeres, InnerSolver::kAuto};
  return ParseEnum(name, values, out);
}

bool ParseFormulation(const std::string& name, Formulation* out) {
  const Formulation values[] = {Formulation::kAuto, Formulation::kReduced, Formulation::kLifted};
  return ParseEnum(name, values, out);
}

}  // namespace dirtrel
