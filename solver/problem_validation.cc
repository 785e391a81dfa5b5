#include "solver/problem_validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Eigenvalues>

#include "common/format_number.h"
#include "common/join.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/problem_names.h"

namespace dirtrel {
namespace {

std::string Num(double value) { return FormatNumber(value); }

// "1 entry", "2 entries".
std::string Entries(Eigen::Index n) { return std::to_string(n) + (n == 1 ? " entry" : " entries"); }

// "path.to[3].field" -> "path.to[3]" -> "path.to" -> "path" -> "".
std::string ParentField(const std::string& field) {
  if (!field.empty() && field.back() == ']') {
    const size_t open = field.rfind('[');
    if (open != std::string::npos) return field.substr(0, open);
  }
  const size_t dot = field.rfind('.');
  return dot == std::string::npos ? std::string() : field.substr(0, dot);
}

// "<file>:<line>: field '<field>': " with the line of `field` or of its nearest recorded parent.
std::string Location(const std::string& source, const FieldLines* lines, const std::string& field) {
  std::string where = source.empty() ? std::string("<problem>") : source;
  if (lines != nullptr) {
    for (std::string f = field; !f.empty(); f = ParentField(f)) {
      const auto it = lines->find(f);
      if (it != lines->end()) {
        where += ":" + std::to_string(it->second);
        break;
      }
    }
  }
  return where + ": field '" + field + "': ";
}

double MaxAbs(const Eigen::MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

// Checks one Problem against one robot; every method throws InputError on the first failure.
class ProblemChecker {
 public:
  ProblemChecker(const Problem& problem, const RobotModel& robot, const RobotOutputs* outputs,
                 const FieldLines* lines)
      : problem_(problem),
        robot_(robot),
        outputs_(outputs),
        lines_(lines),
        nx_(robot.NumStates()),
        nu_(robot.NumInputs()),
        nw_(robot.NumDisturbances()),
        state_names_(robot.StateNames()),
        input_names_(robot.InputNames()),
        disturbance_names_(robot.DisturbanceNames()) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw InputError(Location(problem_.source, lines_, field) + message);
  }

  // An obstacle's radius at `field`: finite, positive and at most kMaxMagnitude.
  void CheckRadius(const std::string& field, double radius) const {
    if (!std::isfinite(radius) || !(radius > 0.0) || radius > kMaxMagnitude) {
      Fail(field, "is " + Num(radius) + "; give a positive radius");
    }
  }

  void Run() const {
    CheckRobotDimensions();
    CheckHorizon();
    CheckBoundaryStates();
    CheckBounds(problem_.input_bounds, "constraints.input_bounds", 'u');
    CheckBounds(problem_.state_bounds, "constraints.state_bounds", 'x');
    CheckObstacles();
    CheckOutputTerms();
    CheckCosts();
    CheckLqr();
    CheckRobust();
    CheckInitialGuess();
    CheckSolverSettings();
    CheckSimulation();
  }

 private:
  // Which of the robot's spaces a vector or matrix dimension refers to.
  struct Space {
    char symbol;  // 'x', 'u', 'w', or 'y' for a task-space output
    int size;
    const std::vector<std::string>* names;
    std::string output;  // 'y': the output's name
  };
  Space StateSpace() const { return {'x', nx_, &state_names_, ""}; }
  Space InputSpace() const { return {'u', nu_, &input_names_, ""}; }
  Space DisturbanceSpace() const { return {'w', nw_, &disturbance_names_, ""}; }

  // "nx = 2 for robot 'pendulum' (theta, thetadot)".
  std::string Describe(const Space& space) const {
    if (space.symbol == 'y') {
      return "output '" + space.output + "' of robot '" + robot_.Name() + "' has " +
             std::to_string(space.size) + (space.size == 1 ? " component" : " components");
    }
    std::string out = std::string("n") + space.symbol + " = " + std::to_string(space.size) +
                      " for robot '" + robot_.Name() + "'";
    if (!space.names->empty()) out += " (" + Join(*space.names) + ")";
    return out;
  }

  std::string EntryName(const Space& space, int i) const {
    std::string out = "entry " + std::to_string(i);
    if (i < static_cast<int>(space.names->size())) out += " (" + (*space.names)[i] + ")";
    return out;
  }

  void CheckFinite(const Eigen::MatrixXd& m, const std::string& field) const {
    for (int i = 0; i < m.rows(); ++i) {
      for (int j = 0; j < m.cols(); ++j) {
        if (!std::isfinite(m(i, j))) {
          Fail(field,
               (m.cols() == 1 ? "entry " + std::to_string(i)
                              : "entry (" + std::to_string(i) + "," + std::to_string(j) + ")") +
                   " is " + Num(m(i, j)) + "; every entry must be a finite number");
        }
        if (std::abs(m(i, j)) > kMaxMagnitude) {
          Fail(field,
               (m.cols() == 1 ? "entry " + std::to_string(i)
                              : "entry (" + std::to_string(i) + "," + std::to_string(j) + ")") +
                   " is " + Num(m(i, j)) + "; entries are limited to magnitude " +
                   std::string(kMaxMagnitudeText) +
                   " (docs/problem_files.md, \"Input limits\"): rescale the units");
        }
      }
    }
  }

  void CheckVector(const Eigen::VectorXd& v, const Space& space, const std::string& field) const {
    if (v.size() != space.size) {
      Fail(field, "has " + Entries(v.size()) + ", but " + Describe(space) +
                      "; give one number per entry, in that order");
    }
    CheckFinite(v, field);
  }

  void CheckSquare(const Eigen::MatrixXd& m, const Space& space, const std::string& field) const {
    if (m.rows() != space.size || m.cols() != space.size) {
      const std::string n = std::to_string(space.size);
      Fail(field, "is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
                      ", but must be " + n + " x " + n + " since " + Describe(space) + "; write " +
                      n + " rows of " + n + " numbers, or {diag: [...]} with " + n + " entries");
    }
    CheckFinite(m, field);
    const double asymmetry = MaxAbs(m - m.transpose());
    if (asymmetry > 1e-9 * std::max(1.0, MaxAbs(m))) {
      Fail(field, "is not symmetric (largest |M - M'| entry " + Num(asymmetry) +
                      "); a weight matrix must equal its transpose: mirror the entries across "
                      "the diagonal");
    }
  }

  static double SmallestEigenvalue(const Eigen::MatrixXd& m) {
    if (m.size() == 0) return kInfinity;
    const Eigen::MatrixXd symmetric = 0.5 * (m + m.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
    return solver.eigenvalues().minCoeff();
  }

  // A symmetric positive semidefinite matrix over `space`. `role` says what it weighs.
  void CheckPsd(const Eigen::MatrixXd& m, const Space& space, const std::string& field,
                const std::string& role) const {
    CheckSquare(m, space, field);
    const double lambda = SmallestEigenvalue(m);
    if (lambda < -1e-12 * std::max(1.0, MaxAbs(m))) {
      Fail(field,
           "must be positive semidefinite (" + role + "), but its smallest eigenvalue is " +
               Num(lambda) +
               "; make every eigenvalue >= 0 (for a diagonal matrix: every diagonal entry >= 0)");
    }
  }

  // A symmetric positive definite matrix over `space`.
  void CheckPd(const Eigen::MatrixXd& m, const Space& space, const std::string& field,
               const std::string& role) const {
    CheckSquare(m, space, field);
    const double lambda = SmallestEigenvalue(m);
    if (!(lambda > 0.0)) {
      Fail(field,
           "must be positive definite (" + role + "), but its smallest eigenvalue is " +
               Num(lambda) +
               "; make every eigenvalue > 0 (for a diagonal matrix: every diagonal entry > 0)");
    }
  }

  // The robot's own dimensions (after its parameters): what every list below is sized by.
  void CheckRobotDimensions() const {
    for (const auto& [n, what, least] :
         {std::make_tuple(nx_, "nx (states)", 1), std::make_tuple(nu_, "nu (inputs)", 0),
          std::make_tuple(nw_, "nw (disturbances)", 0)}) {
      if (n < least || n > kMaxDimension) {
        Fail(problem_.parameters.empty() ? "robot" : "parameters",
             "robot '" + robot_.Name() + "' has " + what + " = " + std::to_string(n) +
                 "; the solver takes " + std::to_string(least) + " to " +
                 std::to_string(kMaxDimension) + " (docs/problem_files.md, \"Input limits\")");
      }
    }
  }

  void CheckHorizon() const {
    if (problem_.knots < 2) {
      Fail("knots", "is " + std::to_string(problem_.knots) +
                        ", but a trajectory needs at least 2 knots (one interval); typical "
                        "values are 21 to 101");
    }
    if (problem_.knots > kMaxKnots) {
      Fail("knots", "is " + std::to_string(problem_.knots) + ", more than the limit of " +
                        std::to_string(kMaxKnots) +
                        " knots (docs/problem_files.md, \"Input limits\")");
    }
    const TimeSpec& t = problem_.time;
    const bool written_fixed = lines_ != nullptr && lines_->count("time.fixed") > 0;
    const std::string min_field = written_fixed ? "time.fixed" : "time.min";
    const std::string max_field = written_fixed ? "time.fixed" : "time.max";
    if (!std::isfinite(t.min_duration)) {
      Fail(min_field, "is " + Num(t.min_duration) + "; the duration bounds must be finite");
    }
    if (!std::isfinite(t.max_duration)) {
      Fail(max_field, "is " + Num(t.max_duration) + "; the duration bounds must be finite");
    }
    if (t.max_duration > kMaxMagnitude) {
      Fail(max_field, "is " + Num(t.max_duration) + " s, more than the limit of " +
                          std::string(kMaxMagnitudeText) +
                          " s (docs/problem_files.md, \"Input limits\")");
    }
    if (!(t.min_duration > 0.0)) {
      Fail(min_field, "is " + Num(t.min_duration) +
                          " s, but the duration must be positive; give a lower bound > 0");
    }
    if (t.min_duration > t.max_duration) {
      Fail(min_field, "min " + Num(t.min_duration) + " s is greater than max " +
                          Num(t.max_duration) + " s; swap them (time: {min: " +
                          Num(t.max_duration) + ", max: " + Num(t.min_duration) +
                          "}), or write time: {fixed: T} for a fixed duration");
    }
  }

  void CheckBoundaryStates() const {
    CheckVector(problem_.x0, StateSpace(), "x0");
    CheckVector(problem_.goal, StateSpace(), "goal");
  }

  void CheckBounds(const Bounds& bounds, const std::string& field, char which) const {
    const Space space = which == 'u' ? InputSpace() : StateSpace();
    if (bounds.lower.size() == 0 && bounds.upper.size() == 0) return;  // unbounded
    // A side left empty is unbounded (FillDefaults makes it -inf / +inf).
    for (const auto& [v, name] : {std::make_pair(&bounds.lower, std::string("lower")),
                                  std::make_pair(&bounds.upper, std::string("upper"))}) {
      if (v->size() != 0 && v->size() != space.size) {
        Fail(field + "." + name, "has " + Entries(v->size()) + ", but " + Describe(space) +
                                     "; give one bound per entry (.inf or -.inf where unbounded)");
      }
    }
    for (int i = 0; i < space.size; ++i) {
      const double lo = bounds.lower.size() != 0 ? bounds.lower[i] : -kInfinity;
      const double hi = bounds.upper.size() != 0 ? bounds.upper[i] : kInfinity;
      if (std::isnan(lo) || lo == kInfinity) {
        Fail(field + ".lower",
             EntryName(space, i) + " is " + Num(lo) + "; a lower bound must be a number or -.inf");
      }
      if (std::isnan(hi) || hi == -kInfinity) {
        Fail(field + ".upper",
             EntryName(space, i) + " is " + Num(hi) + "; an upper bound must be a number or .inf");
      }
      for (const auto& [value, side] : {std::make_pair(lo, ".lower"), std::make_pair(hi, ".upper")}) {
        if (std::isfinite(value) && std::abs(value) > kMaxMagnitude) {
          Fail(field + side,
               EntryName(space, i) + " is " + Num(value) +
                   "; a finite bound is limited to magnitude " + std::string(kMaxMagnitudeText) +
                   " (docs/problem_files.md, \"Input limits\"): write .inf or -.inf for no bound");
        }
      }
      if (lo > hi) {
        Fail(field, EntryName(space, i) + ": lower " + Num(lo) + " is greater than upper " +
                        Num(hi) + "; swap them");
      }
    }
  }

  void CheckObstacles() const {
    for (size_t k = 0; k < problem_.obstacles.size(); ++k) {
      const CircleObstacle& o = problem_.obstacles[k];
      const std::string field = "constraints.obstacles[" + std::to_string(k) + "]";
      for (int index : {o.ix, o.iy}) {
        if (index < 0 || index >= nx_) {
          Fail(field + ".states", "state index " + std::to_string(index) +
                                      " is out of range: " + Describe(StateSpace()) +
                                      ", so indices run from 0 to " + std::to_string(nx_ - 1));
        }
      }
      if (o.ix == o.iy) {
        Fail(field + ".states", "uses state " + std::to_string(o.ix) +
                                    " twice; a circle needs two different state coordinates");
      }
      if (!std::isfinite(o.cx) || !std::isfinite(o.cy)) {
        Fail(field + ".center", "must be two finite numbers");
      }
      if (std::abs(o.cx) > kMaxMagnitude || std::abs(o.cy) > kMaxMagnitude) {
        Fail(field + ".center", "is limited to magnitude " + std::string(kMaxMagnitudeText) +
                                    " per coordinate (docs/problem_files.md, \"Input limits\")");
      }
      CheckRadius(field + ".radius", o.radius);
      CheckKnotRange(field + ".knots", o.first_knot, o.last_knot);
    }
  }

  // A knot range [first, last] as written (before FillDefaults) or resolved: the same check.
  void CheckKnotRange(const std::string& field, int first_written, int last_written) const {
    const int n = problem_.knots;
    const int first = ResolveKnotIndex(first_written, n), last = ResolveKnotIndex(last_written, n);
    for (const auto& [written, resolved] :
         {std::make_pair(first_written, first), std::make_pair(last_written, last)}) {
      if (resolved < 0) {
        Fail(field, "knot " + std::to_string(written) + " is out of range for knots: " +
                        std::to_string(n) + "; use 0.." + std::to_string(n - 1) + ", or -" +
                        std::to_string(n) + "..-1 counting from the end (-1 is the last knot)");
      }
    }
    if (first > last) {
      Fail(field, "first knot " + std::to_string(first) + " comes after last knot " +
                      std::to_string(last) + "; give [first, last] with first <= last");
    }
  }

  // The task-space output terms (output_terms.h): each names an output of the robot, and its
  // vectors and matrices have the output's size.
  void CheckOutputTerms() const {
    const OutputTerms& t = problem_.outputs;
    for (size_t k = 0; k < t.terminal_costs.size(); ++k) {
      CheckOutputCost(t.terminal_costs[k], "costs.terminal_outputs[" + std::to_string(k) + "]");
    }
    for (size_t k = 0; k < t.running_costs.size(); ++k) {
      CheckOutputCost(t.running_costs[k], "costs.running_outputs[" + std::to_string(k) + "]");
    }
    for (size_t k = 0; k < t.terminal_equalities.size(); ++k) {
      const std::string field = "constraints.terminal_outputs[" + std::to_string(k) + "]";
      const OutputEquality& e = t.terminal_equalities[k];
      std::vector<std::string> names;
      CheckVector(e.value, OutputSpace(e.output, field, &names), field + ".value");
    }
    for (size_t k = 0; k < t.obstacles.size(); ++k) {
      const std::string field = "constraints.output_obstacles[" + std::to_string(k) + "]";
      const OutputObstacle& o = t.obstacles[k];
      std::vector<std::string> names;
      const Space space = OutputSpace(o.output, field, &names);
      switch (o.shape) {
        case ObstacleShape::kSphere:
          CheckVector(o.center, space, field + ".sphere.center");
          CheckRadius(field + ".sphere.radius", o.radius);
          break;
        case ObstacleShape::kBox:
          CheckVector(o.lower, space, field + ".box.lower");
          CheckVector(o.upper, space, field + ".box.upper");
          for (int i = 0; i < space.size; ++i) {
            if (!(o.lower[i] < o.upper[i])) {
              Fail(field + ".box", EntryName(space, i) + ": lower " + Num(o.lower[i]) +
                                       " is not below upper " + Num(o.upper[i]) +
                                       "; give lower < upper for every component");
            }
          }
          break;
        case ObstacleShape::kHalfSpace:
          CheckVector(o.normal, space, field + ".half_space.normal");
          if (!(o.normal.norm() > 0.0)) {
            Fail(field + ".half_space.normal",
                 "is zero; give a normal that points out of the obstacle, like [0, 0, 1]");
          }
          if (!std::isfinite(o.offset) || std::abs(o.offset) > kMaxMagnitude) {
            Fail(field + ".half_space.offset", "is " + Num(o.offset) + "; give a finite number");
          }
          break;
      }
      CheckKnotRange(field + ".knots", o.first_knot, o.last_knot);
    }
  }

  void CheckOutputCost(const OutputCost& c, const std::string& field) const {
    std::vector<std::string> names;
    const Space space = OutputSpace(c.output, field, &names);
    CheckPsd(c.W, space, field + ".W", "it weighs the output's error");
    if (c.ref.size() != 0) CheckVector(c.ref, space, field + ".ref");
  }

  // The space of the output called `name` (its components named "<name>[i]" in *names), or a
  // failure at `field`.output naming the outputs there are.
  Space OutputSpace(const std::string& name, const std::string& field,
                    std::vector<std::string>* names) const {
    if (outputs_ == nullptr) {
      Fail(field + ".output", "robot '" + robot_.Name() +
                                  "' has no task-space outputs (its plugin exports none), "
                                  "so output '" +
                                  name +
                                  "' cannot be used; remove this entry or use a robot plugin "
                                  "with outputs (dirtrel_check_plugin lists a plugin's outputs)");
    }
    std::vector<std::string> known;
    for (const OutputInfo& info : outputs_->Outputs()) {
      if (info.name == name) {
        for (int i = 0; i < info.size; ++i) names->push_back(name + "[" + std::to_string(i) + "]");
        return {'y', info.size, names, name};
      }
      known.push_back(info.name);
    }
    Fail(field + ".output", "robot '" + robot_.Name() + "' has no output '" + name +
                                "'; its outputs are: " + Join(known) +
                                ". Write one of these names");
  }

  void CheckCosts() const {
    const double weight = problem_.minimum_time_weight;
    if (!std::isfinite(weight) || weight < 0.0) {
      Fail("costs.minimum_time",
           "is " + Num(weight) + "; the weight on the duration must be >= 0 (0 turns it off)");
    }
    const RunningCost& running = problem_.running;
    if (running.enabled) {
      CheckPsd(running.Q, StateSpace(), "costs.running.Q", "it weighs the state error");
      CheckPsd(running.R, InputSpace(), "costs.running.R", "it weighs the inputs");
      if (running.x_ref.size() != 0) {
        CheckVector(running.x_ref, StateSpace(), "costs.running.x_ref");
      }
      if (running.u_ref.size() != 0) {
        CheckVector(running.u_ref, InputSpace(), "costs.running.u_ref");
      }
    }
    const TerminalCost& terminal = problem_.terminal;
    if (terminal.enabled) {
      CheckPsd(terminal.Q, StateSpace(), "costs.terminal.Q", "it weighs the final state error");
      if (terminal.x_ref.size() != 0) {
        CheckVector(terminal.x_ref, StateSpace(), "costs.terminal.x_ref");
      }
    }
  }

  void CheckLqr() const {
    const LqrWeights& lqr = problem_.lqr;
    CheckPsd(lqr.Q, StateSpace(), "lqr.Q", "the TVLQR state weight");
    CheckPd(lqr.R, InputSpace(), "lqr.R", "the TVLQR gain inverts R + B'PB");
    CheckPsd(lqr.QN, StateSpace(), "lqr.QN", "the TVLQR terminal weight P_N");
  }

  void CheckRobust() const {
    const RobustSpec& robust = problem_.robust;
    if (problem_.method == Method::kDirtrel && !robust.defined) {
      Fail("method",
           "is 'dirtrel', but the problem has no 'robust' section; add robust: {D: "
           "<matrix>} (the disturbance set w' D^-1 w <= 1), or use method: dirtran");
    }
    if (!robust.defined) return;
    if (nw_ == 0) {
      Fail("robust", "robot '" + robot_.Name() +
                         "' has no disturbance inputs (nw = 0), so there is nothing to be robust "
                         "to; remove the 'robust' section");
    }
    CheckPd(robust.D, DisturbanceSpace(), "robust.D",
            "the disturbance set is w' D^-1 w <= 1, so |w_j| <= sqrt(D_jj)");
    CheckDisturbanceConditioning(robust.D);
    if (robust.E1.size() != 0) {
      CheckPsd(robust.E1, StateSpace(), "robust.E1", "the initial deviation ellipsoid");
    }
    // Empty: lqr's weights, checked above.
    if (robust.Ql.size() != 0) {
      CheckPsd(robust.Ql, StateSpace(), "robust.Ql", "the robust cost's state weight");
    }
    if (robust.Rl.size() != 0) {
      CheckPsd(robust.Rl, InputSpace(), "robust.Rl", "the robust cost's input weight");
    }
    if (robust.QNl.size() != 0) {
      CheckPsd(robust.QNl, StateSpace(), "robust.QNl", "the robust cost's terminal weight");
    }
    if (!std::isfinite(robust.weight) || robust.weight < 0.0) {
      Fail("robust.weight",
           "is " + Num(robust.weight) + "; the weight of the robust cost must be >= 0");
    }
  }

  // robust.D's conditioning rule (solver/input_limits.h): every eigenvalue at least
  // kMinDisturbanceEigenvalue, and lambda_max / lambda_min at most kMaxDisturbanceConditioning.
  void CheckDisturbanceConditioning(const Eigen::MatrixXd& d) const {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (d + d.transpose()),
                                                          Eigen::EigenvaluesOnly);
    const double lo = solver.eigenvalues().minCoeff(), hi = solver.eigenvalues().maxCoeff();
    if (lo < kMinDisturbanceEigenvalue) {
      Fail("robust.D",
           "has the eigenvalue " + Num(lo) + ", below the floor of " +
               Num(kMinDisturbanceEigenvalue) +
               " (docs/problem_files.md, \"Input limits\"): such a disturbance is numerically "
               "zero; drop the robust section (method: dirtran) or rescale the "
               "disturbance's units");
    }
    if (hi / lo > kMaxDisturbanceConditioning) {
      Fail("robust.D",
           "has eigenvalues from " + Num(lo) + " to " + Num(hi) + ", a ratio of " + Num(hi / lo) +
               " above the limit of " + Num(kMaxDisturbanceConditioning) +
               " (docs/problem_files.md, \"Input limits\"); rescale the disturbance channels");
    }
  }

  void CheckInitialGuess() const {
    const double duration = problem_.initial_guess.duration;
    const TimeSpec& t = problem_.time;
    if (duration == 0.0) return;  // the middle of the time bounds
    if (!std::isfinite(duration) || duration < t.min_duration || duration > t.max_duration) {
      Fail("initial_guess.duration", "is " + Num(duration) + " s, outside the time bounds [" +
                                         Num(t.min_duration) + ", " + Num(t.max_duration) +
                                         "] s; give a duration inside them, or 0 for the "
                                         "middle");
    }
  }

  void CheckSimulation() const {
    const SimulationSpec& sim = problem_.simulation;
    if (!sim.defined) return;
    if (sim.goal_tolerance.size() > 0 && sim.goal_tolerance.size() != nx_) {
      Fail("simulation.goal_tolerance",
           "has " + Entries(sim.goal_tolerance.size()) + ", but " + Describe(StateSpace()) +
               "; give one tolerance per state (.inf where a state is not judged)");
    }
    for (int j = 0; j < static_cast<int>(sim.goal_tolerance.size()); ++j) {
      if (!(sim.goal_tolerance[j] > 0.0)) {
        Fail("simulation.goal_tolerance", EntryName(StateSpace(), j) + " is " +
                                              Num(sim.goal_tolerance[j]) +
                                              "; a tolerance must be > 0 (.inf: not judged)");
      }
    }
    for (int a : sim.angle_states) {
      if (a < 0 || a >= nx_) {
        Fail("simulation.angle_states", "state index " + std::to_string(a) +
                                            " is out of range: " + Describe(StateSpace()));
      }
    }
  }

  void CheckSolverSettings() const {
    const SolverSettings& s = problem_.solver;
    const SolverSettings defaults;  // the member defaults (problem.h), quoted in the messages
    const auto is_default = [](double value) { return " (" + Num(value) + " is the default)"; };
    const auto positive = [this](double value, const std::string& field, const std::string& what) {
      if (!std::isfinite(value) || !(value > 0.0)) {
        Fail("solver." + field, "is " + Num(value) + "; " + what);
      }
    };
    positive(s.tolerance, "tolerance",
             "the constraint tolerance must be > 0" + is_default(defaults.tolerance));
    if (s.max_outer_iterations < 1) {
      Fail("solver.max_outer_iterations", "is " + std::to_string(s.max_outer_iterations) +
                                              "; give at least 1" +
                                              is_default(defaults.max_outer_iterations));
    }
    if (s.max_inner_iterations < 1) {
      Fail("solver.max_inner_iterations", "is " + std::to_string(s.max_inner_iterations) +
                                              "; give at least 1" +
                                              is_default(defaults.max_inner_iterations));
    }
    if (s.threads < 1) {
      Fail("solver.threads", "is " + std::to_string(s.threads) + "; give at least 1");
    }
    positive(s.initial_rho, "initial_rho",
             "the initial penalty must be > 0" + is_default(defaults.initial_rho));
    if (!std::isfinite(s.rho_growth) || !(s.rho_growth > 1.0)) {
      Fail("solver.rho_growth", "is " + Num(s.rho_growth) +
                                    "; the penalty growth factor must be > 1" +
                                    is_default(defaults.rho_growth));
    }
    if (!(s.max_rho >= s.initial_rho) || std::isnan(s.max_rho)) {
      Fail("solver.max_rho", "is " + Num(s.max_rho) + ", below initial_rho " + Num(s.initial_rho) +
                                 "; give max_rho >= initial_rho");
    }
    positive(s.barrier_mu, "barrier_mu",
             "the initial barrier weight must be > 0" + is_default(defaults.barrier_mu));
    positive(s.barrier_delta, "barrier_delta",
             "the barrier activation distance must be > 0" + is_default(defaults.barrier_delta));
    positive(s.dirtrel_initial_rho, "dirtrel_initial_rho",
             "DIRTREL's initial penalty must be > 0" + is_default(defaults.dirtrel_initial_rho));
  }

  const Problem& problem_;
  const RobotModel& robot_;
  const RobotOutputs* outputs_;  // nullptr: the robot has none
  const FieldLines* lines_;
  const int nx_, nu_, nw_;
  const std::vector<std::string> state_names_, input_names_, disturbance_names_;
};

}  // namespace

void ApplyRobotParameters(const Problem& problem, RobotModel* robot, const FieldLines* lines) {
  for (const auto& [name, value] : problem.parameters) {
    std::string error;
    if (!robot->SetParameter(name, value, &error)) {
      if (error.empty()) {
        error = "robot '" + robot->Name() + "' rejected the value " + Num(value);
      }
      throw InputError(Location(problem.source, lines, "parameters." + name) + error);
    }
  }
}

void ValidateProblem(const Problem& problem, const RobotModel& robot, const FieldLines* lines) {
  ProblemChecker(problem, robot, nullptr, lines).Run();
}

void ValidateProblem(const Problem& problem, const RobotModel& robot, const RobotOutputs* outputs,
                     const FieldLines* lines) {
  ProblemChecker(problem, robot, outputs, lines).Run();
}

}  // namespace dirtrel
