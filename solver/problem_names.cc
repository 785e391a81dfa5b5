#include "solver/problem_names.h"

#include <cstddef>
#include <string>
#include <vector>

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
    case InnerSolver::kQuasiNewton:
      return "quasi_newton";
    case InnerSolver::kInteriorPoint:
      return "interior_point";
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

const char* ToString(NlpSolver solver) {
  switch (solver) {
    case NlpSolver::kAuto:
      return "auto";
    case NlpSolver::kAugmentedLagrangian:
      return "augmented_lagrangian";
    case NlpSolver::kInteriorPoint:
      return "interior_point";
  }
  return "unknown";
}

namespace {

constexpr Integrator kIntegrators[] = {Integrator::kEuler, Integrator::kMidpoint, Integrator::kRk4};
constexpr Method kMethods[] = {Method::kDirtran, Method::kDirtrel};
constexpr RobustRule kRobustRules[] = {RobustRule::kPaper, RobustRule::kSupport};
constexpr InequalityMethod kInequalityMethods[] = {InequalityMethod::kPenalty,
                                                   InequalityMethod::kBarrier};
constexpr InnerSolver kInnerSolvers[] = {InnerSolver::kProjected, InnerSolver::kCeres,
                                         InnerSolver::kAuto, InnerSolver::kQuasiNewton,
                                         InnerSolver::kInteriorPoint};
constexpr Formulation kFormulations[] = {Formulation::kAuto, Formulation::kReduced,
                                         Formulation::kLifted};
constexpr NlpSolver kNlpSolvers[] = {NlpSolver::kAuto, NlpSolver::kAugmentedLagrangian,
                                     NlpSolver::kInteriorPoint};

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

template <typename Enum, size_t kCount>
std::vector<std::string> NamesOf(const Enum (&values)[kCount]) {
  std::vector<std::string> names;
  for (Enum value : values) names.push_back(ToString(value));
  return names;
}

}  // namespace

bool ParseIntegrator(const std::string& name, Integrator* out) {
  return ParseEnum(name, kIntegrators, out);
}
bool ParseMethod(const std::string& name, Method* out) { return ParseEnum(name, kMethods, out); }
bool ParseRobustRule(const std::string& name, RobustRule* out) {
  return ParseEnum(name, kRobustRules, out);
}
bool ParseInequalityMethod(const std::string& name, InequalityMethod* out) {
  return ParseEnum(name, kInequalityMethods, out);
}
bool ParseInnerSolver(const std::string& name, InnerSolver* out) {
  return ParseEnum(name, kInnerSolvers, out);
}
bool ParseFormulation(const std::string& name, Formulation* out) {
  return ParseEnum(name, kFormulations, out);
}

bool ParseNlpSolver(const std::string& name, NlpSolver* out) {
  return ParseEnum(name, kNlpSolvers, out);
}

std::vector<std::string> IntegratorNames() { return NamesOf(kIntegrators); }
std::vector<std::string> MethodNames() { return NamesOf(kMethods); }
std::vector<std::string> RobustRuleNames() { return NamesOf(kRobustRules); }
std::vector<std::string> InequalityMethodNames() { return NamesOf(kInequalityMethods); }
std::vector<std::string> InnerSolverNames() { return NamesOf(kInnerSolvers); }
std::vector<std::string> FormulationNames() { return NamesOf(kFormulations); }
std::vector<std::string> NlpSolverNames() { return NamesOf(kNlpSolvers); }

}  // namespace dirtrel
