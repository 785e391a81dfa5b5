// The names of the Problem enums (solver/problem.h), as problem files and command-line flags
// write them: "midpoint", "dirtrel", "support", "barrier", "auto", "reduced", ...
//
//   Method method;
//   if (!ParseMethod("dirtrel", &method)) ...;   // false for an unknown name
//   std::printf("%s\n", ToString(method));       // "dirtrel"
#ifndef DIRTREL_SOLVER_PROBLEM_NAMES_H_
#define DIRTREL_SOLVER_PROBLEM_NAMES_H_

#include <string>
#include <vector>

#include "solver/problem.h"

namespace dirtrel {

const char* ToString(Integrator integrator);
const char* ToString(Method method);
const char* ToString(RobustRule rule);
const char* ToString(InequalityMethod method);
const char* ToString(InnerSolver solver);
const char* ToString(Formulation formulation);
const char* ToString(NlpSolver solver);

// Parse a name; return false, leaving *out alone, if it is unknown.
bool ParseIntegrator(const std::string& name, Integrator* out);
bool ParseMethod(const std::string& name, Method* out);
bool ParseRobustRule(const std::string& name, RobustRule* out);
bool ParseInequalityMethod(const std::string& name, InequalityMethod* out);
bool ParseInnerSolver(const std::string& name, InnerSolver* out);
bool ParseFormulation(const std::string& name, Formulation* out);
bool ParseNlpSolver(const std::string& name, NlpSolver* out);

// Every name of an enum, in declaration order, for messages: {"euler", "midpoint", "rk4"}.
std::vector<std::string> IntegratorNames();
std::vector<std::string> MethodNames();
std::vector<std::string> RobustRuleNames();
std::vector<std::string> InequalityMethodNames();
std::vector<std::string> InnerSolverNames();
std::vector<std::string> FormulationNames();
std::vector<std::string> NlpSolverNames();

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_PROBLEM_NAMES_H_
