// Problem files: YAML -> Problem. The schema and its conventions are in problem_file.h.
//
// Structure: a Reader turns YAML nodes into values (numbers, vectors, matrices, ...) and knows
// the file name for messages; a Section is one YAML map whose keys have been checked against
// the keys it may have. ParseProblem walks the schema top-down with them.
#include "solver/io/problem_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "common/join.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/bounded_file.h"
#include "solver/io/output_terms_schema.h"
#include "solver/io/parse_number.h"
#include "solver/problem_names.h"

namespace dirtrel {
namespace {

// "1 entry", "2 entries".
std::string Entries(size_t n) { return std::to_string(n) + (n == 1 ? " entry" : " entries"); }

// Levenshtein distance, case-insensitive: for "did you mean" hints.
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// What a node is, for "expected X, got Y" messages. A long scalar is cut to its start (a
// scalar may be as long as the file).
std::string Kind(const YAML::Node& node) {
  constexpr size_t kShown = 40;
  if (!node.IsDefined() || node.IsNull()) return "nothing (an empty value)";
  if (node.IsScalar() && node.Scalar().size() > kShown) {
    return "'" + node.Scalar().substr(0, kShown) + "...' (" +
           std::to_string(node.Scalar().size()) + " characters)";
  }
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

class Reader {
 public:
  Reader(std::string source, std::map<std::string, int>* lines)
      : source_(std::move(source)), lines_(lines) {}

  const std::string& source() const { return source_; }

  // "<file>:<line>: " for `node` ("<file>: " when the node has no position).
  std::string Where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null() || mark.line < 0) return source_ + ": ";
    return source_ + ":" + std::to_string(mark.line + 1) + ": ";
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(Where(at) + message);
  }

  // An empty value has no position of its own (yaml-cpp marks the next token), so the message
  // then points at the field's key.
  [[noreturn]] void FailField(const YAML::Node& at, const std::string& field,
                              const std::string& message) const {
    const int key_line = LineOf(field);
    if ((!at.IsDefined() || at.IsNull()) && key_line > 0) {
      throw InputError(source_ + ":" + std::to_string(key_line) + ": field '" + field +
                       "': " + message);
    }
    Fail(at, "field '" + field + "': " + message);
  }

  void Record(const std::string& field, const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    if (!mark.is_null() && mark.line >= 0) (*lines_)[field] = mark.line + 1;
  }

  int LineOf(const std::string& field) const {
    const auto it = lines_->find(field);
    return it == lines_->end() ? 0 : it->second;
  }
  void RecordLine(const std::string& field, int line) {
    if (line > 0) (*lines_)[field] = line;
  }

  std::string Text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) FailField(node, field, "expected a name, got " + Kind(node));
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !ParseNumber(node.Scalar(), &value)) {
      FailField(node, field,
                Kind(node) +
                    " is not a number; write a decimal number (1.5, -2e-3, .inf, "
                    "-.inf) or a multiple of pi as [-][k*]pi[/k] (pi, -pi, 2*pi, pi/2, "
                    "-pi/2)");
    }
    return value;
  }

  int Integer(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !ParseNumber(node.Scalar(), &value) || !std::isfinite(value) ||
        value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max()) {
      FailField(node, field, "expected a whole number, got " + Kind(node));
    }
    return static_cast<int>(value);
  }

  bool Bool(const YAML::Node& node, const std::string& field) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      FailField(node, field, "expected true or false, got " + Kind(node));
    }
    return value;
  }

  // A list that stands for one dimension of a robot (the entries of a vector, the rows of a
  // matrix or a row): at most kMaxDimension entries, checked before anything is built from it.
  // `of` says what the entries are ("entries", "rows").
  void CheckDimension(const YAML::Node& list, const std::string& field, const char* of) const {
    if (list.size() > static_cast<size_t>(kMaxDimension)) {
      FailField(
          list, field,
          "has " + std::to_string(list.size()) + " " + of + ", more than the " +
              std::to_string(kMaxDimension) +
              " states, inputs or disturbances a robot may have (docs/problem_files.md, \"Input "
              "limits\"); give one per state, input or disturbance of the robot "
              "(dirtrel_solve --list_robots shows its dimensions)");
    }
  }

  // A list of numbers; records "field[i]".
  Eigen::VectorXd Vector(const YAML::Node& node, const std::string& field) {
    if (!node.IsSequence()) {
      FailField(node, field, "expected a list of numbers like [0, 1.5], got " + Kind(node));
    }
    CheckDimension(node, field, "entries");
    Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string element = field + "[" + std::to_string(i) + "]";
      Record(element, node[i]);
      v[static_cast<Eigen::Index>(i)] = Number(node[i], element);
    }
    return v;
  }

  // A list of rows or {diag: [...]}; records "field[i]" (rows) and "field[i][j]".
  Eigen::MatrixXd Matrix(const YAML::Node& node, const std::string& field);

 private:
  std::string source_;
  std::map<std::string, int>* lines_;
};

// One YAML map, its keys checked against `known` (and for duplicates) and their lines recorded.
class Section {
 public:
  // `example` shows the expected form in messages, e.g. "{min: 1.0, max: 4.0}".
  Section(Reader* reader, const YAML::Node& node, std::string path, std::vector<std::string> known,
          const std::string& example)
      : reader_(reader), node_(node), path_(std::move(path)) {
    if (!node.IsMap()) {
      if (path_.empty()) {
        reader->Fail(node,
                     "the top level of a problem file must be a map of keys (robot: ..., "
                     "knots: ..., ...), got " +
                         Kind(node) + "; see data/problems/pendulum.yaml");
      }
      reader->FailField(node, path_, "expected a map like " + example + ", got " + Kind(node));
    }
    for (const auto& entry : node) {
      const YAML::Node& key = entry.first;
      if (!key.IsScalar()) {
        reader->Fail(key, "a key " + In() + " must be a plain name, got " + Kind(key));
      }
      const std::string name = key.Scalar();
      if (values_.count(name) > 0) {
        reader->Fail(key, "duplicate key '" + name + "' " + In() +
                              "; it was already given on line " +
                              std::to_string(reader->LineOf(Field(name))) + ", remove one");
      }
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string message = "unknown key '" + name + "' " + In() + "; known keys: " + Join(known);
        std::string best;
        int best_distance = 3;
        for (const std::string& candidate : known) {
          const int d = EditDistance(name, candidate);
          if (d < best_distance && d < static_cast<int>(std::max(name.size(), size_t{2}))) {
            best = candidate;
            best_distance = d;
          }
        }
        if (!best.empty()) message += ". Did you mean '" + best + "'?";
        reader->Fail(key, message);
      }
      reader->Record(Field(name), key);
      values_.emplace(name, entry.second);
    }
  }

  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  YAML::Node Get(const std::string& key) const { return values_.at(key); }
  std::string Field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  // The value of a required key; `example` shows what to add.
  YAML::Node Require(const std::string& key, const std::string& example) const {
    if (!Has(key)) {
      if (path_.empty()) {
        throw InputError(reader_->source() + ": missing required field '" + key + "'; add e.g. " +
                         example);
      }
      reader_->Fail(node_, "missing required field '" + Field(key) + "' in '" + path_ +
                               "'; add e.g. " + example);
    }
    return Get(key);
  }

 private:
  std::string In() const { return path_.empty() ? "at the top level" : "in '" + path_ + "'"; }

  Reader* reader_;
  YAML::Node node_;
  std::string path_;
  std::map<std::string, YAML::Node> values_;
};

Eigen::MatrixXd Reader::Matrix(const YAML::Node& node, const std::string& field) {
  const std::string forms =
      "write a list of rows like [[10, 0], [0, 1]] (1 x 1: [[0.1]]), or "
      "the diagonal like {diag: [10, 1]}";
  if (node.IsMap()) {
    Section section(this, node, field, {"diag"}, "{diag: [10, 1]}");
    const Eigen::VectorXd diagonal =
        Vector(section.Require("diag", "diag: [10, 1]"), section.Field("diag"));
    return diagonal.asDiagonal();
  }
  if (!node.IsSequence()) {
    FailField(node, field, "expected a matrix, got " + Kind(node) + "; " + forms);
  }
  CheckDimension(node, field, "rows");
  const Eigen::Index rows = static_cast<Eigen::Index>(node.size());
  if (rows == 0) return Eigen::MatrixXd(0, 0);
  if (node[0].IsScalar()) {
    FailField(node, field, "expected a matrix (a list of rows), got a flat list; " + forms);
  }
  CheckDimension(node[0], field + "[0]", "entries");
  const Eigen::Index cols = static_cast<Eigen::Index>(node[0].size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const YAML::Node row = node[static_cast<size_t>(i)];
    const std::string row_field = field + "[" + std::to_string(i) + "]";
    Record(row_field, row);
    if (!row.IsSequence()) {
      FailField(
          row, field,
          "row " + std::to_string(i) + " is " + Kind(row) + ", not a list of numbers; " + forms);
    }
    if (static_cast<Eigen::Index>(row.size()) != cols) {
      FailField(row, field,
                "row " + std::to_string(i) + " has " + Entries(row.size()) + ", but row 0 has " +
                    Entries(cols) + "; every row of a matrix needs the same number of entries");
    }
    for (Eigen::Index j = 0; j < cols; ++j) {
      const YAML::Node entry = row[static_cast<size_t>(j)];
      const std::string entry_field = row_field + "[" + std::to_string(j) + "]";
      Record(entry_field, entry);
      m(i, j) = Number(entry, entry_field);
    }
  }
  return m;
}

// Two whole numbers [a, b]; records "field[i]".
std::pair<int, int> IntegerPair(Reader* reader, const YAML::Node& node, const std::string& field,
                                const std::string& example) {
  if (!node.IsSequence() || node.size() != 2) {
    reader->FailField(node, field,
                      "expected two whole numbers like " + example + ", got " +
                          (node.IsSequence() ? "a list of " + Entries(node.size()) : Kind(node)));
  }
  for (size_t i = 0; i < 2; ++i) reader->Record(field + "[" + std::to_string(i) + "]", node[i]);
  return {reader->Integer(node[0], field + "[0]"), reader->Integer(node[1], field + "[1]")};
}

// ---------------------------------------------------------------------------------------------
// The schema, section by section.

void ParseParameters(Reader* reader, const YAML::Node& node, Problem* problem) {
  if (!node.IsMap()) {
    reader->FailField(
        node, "parameters",
        "expected a map of names to values like {m: 1.0, lc: 0.5}, got " + Kind(node));
  }
  std::vector<std::string> seen;
  // Checked before each value is stored: a matrix counts its entries, so {diag: [...]} of n
  // entries adds n^2 (the bound on n keeps one matrix small, this one the sum).
  size_t values = 0;
  const auto count = [&](const YAML::Node& at, const std::string& field, size_t n) {
    values += n;
    if (values > static_cast<size_t>(kMaxParameterValues)) {
      reader->FailField(
          at, field,
          "brings the parameters to " + std::to_string(values) + " values, more than the " +
              std::to_string(kMaxParameterValues) +
              " a problem file may set (docs/problem_files.md, \"Input limits\"; a matrix "
              "counts its entries)");
    }
  };
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      reader->Fail(entry.first, "a parameter name must be a plain name, got " + Kind(entry.first));
    }
    const std::string name = entry.first.Scalar();
    const std::string field = "parameters." + name;
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      reader->Fail(entry.first, "duplicate parameter '" + name + "' in 'parameters'; remove one");
    }
    seen.push_back(name);
    reader->Record(field, entry.first);
    const YAML::Node& value = entry.second;
    if (value.IsScalar()) {
      count(value, field, 1);
      problem->parameters.emplace_back(name, reader->Number(value, field));
      continue;
    }
    if (!value.IsSequence() && !value.IsMap()) {
      reader->FailField(value, field, "expected a number or a matrix, got " + Kind(value));
    }
    const Eigen::MatrixXd m = reader->Matrix(value, field);
    count(value, field, static_cast<size_t>(m.size()));
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const std::string entry_name =
            name + "[" + std::to_string(i) + "," + std::to_string(j) + "]";
        const int line =
            reader->LineOf(field + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
        reader->RecordLine("parameters." + entry_name, line > 0 ? line : reader->LineOf(field));
        problem->parameters.emplace_back(entry_name, m(i, j));
      }
    }
  }
}

template <typename Enum>
Enum ParseName(Reader* reader, const YAML::Node& node, const std::string& field,
               bool (*parse)(const std::string&, Enum*), const std::vector<std::string>& names) {
  Enum value{};
  const std::string text = reader->Text(node, field);
  if (!parse(text, &value)) {
    reader->FailField(node, field, "unknown value '" + text + "'; use one of " + Join(names));
  }
  return value;
}

void ParseTime(Reader* reader, const YAML::Node& node, TimeSpec* time) {
  Section section(reader, node, "time", {"min", "max", "fixed"},
                  "{min: 1.0, max: 4.0} or {fixed: 5.0}");
  if (section.Has("fixed")) {
    if (section.Has("min") || section.Has("max")) {
      reader->FailField(node, "time", "give either {fixed: T} or {min: ..., max: ...}, not both");
    }
    time->min_duration = time->max_duration =
        reader->Number(section.Get("fixed"), section.Field("fixed"));
    return;
  }
  time->min_duration =
      reader->Number(section.Require("min", "min: 1.0 (or fixed: T)"), section.Field("min"));
  time->max_duration =
      reader->Number(section.Require("max", "max: 4.0 (or fixed: T)"), section.Field("max"));
}

void ParseBounds(Reader* reader, const YAML::Node& node, const std::string& path, Bounds* bounds) {
  Section section(reader, node, path, {"lower", "upper"}, "{lower: [-3], upper: [3]}");
  if (section.Has("lower")) {
    bounds->lower = reader->Vector(section.Get("lower"), section.Field("lower"));
  }
  if (section.Has("upper")) {
    bounds->upper = reader->Vector(section.Get("upper"), section.Field("upper"));
  }
  // A side left out stays empty: FillDefaults (problem_defaults.h) makes it -inf / +inf.
  if (section.Has("lower") && section.Has("upper") &&
      bounds->lower.size() != bounds->upper.size()) {
    reader->FailField(node, path,
                      "lower has " + Entries(bounds->lower.size()) + " but upper has " +
                          Entries(bounds->upper.size()) +
                          "; give one bound per entry in both (.inf or -.inf where unbounded)");
  }
}

void ParseObstacles(Reader* reader, const YAML::Node& node, Problem* problem) {
  const std::string path = "constraints.obstacles";
  const std::string example = "{center: [0.5, 0.2], radius: 0.3, states: [0, 1]}";
  if (!node.IsSequence()) {
    reader->FailField(node, path,
                      "expected a list of obstacles like [" + example + "], got " + Kind(node));
  }
  if (node.size() > static_cast<size_t>(kMaxObstacles)) {
    reader->FailField(node, path,
                      "has " + std::to_string(node.size()) + " obstacles, more than the " +
                          std::to_string(kMaxObstacles) +
                          " a problem may have (docs/problem_files.md, \"Input limits\"; each is a "
                          "constraint at every knot); merge nearby circles into larger ones");
  }
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string field = path + "[" + std::to_string(k) + "]";
    reader->Record(field, node[k]);
    Section section(reader, node[k], field, {"center", "radius", "states", "knots"}, example);
    CircleObstacle obstacle;
    const YAML::Node center = section.Require("center", "center: [0.5, 0.2]");
    const Eigen::VectorXd c = reader->Vector(center, section.Field("center"));
    if (c.size() != 2) {
      reader->FailField(center, section.Field("center"),
                        "has " + Entries(c.size()) +
                            "; a circle's center has 2 (the coordinates named by "
                            "'states')");
    }
    obstacle.cx = c[0];
    obstacle.cy = c[1];
    obstacle.radius =
        reader->Number(section.Require("radius", "radius: 0.3"), section.Field("radius"));
    std::tie(obstacle.ix, obstacle.iy) =
        IntegerPair(reader,
                    section.Require("states",
                                    "states: [0, 1] (the state indices of "
                                    "the circle's two coordinates)"),
                    section.Field("states"), "[0, 1]");
    if (section.Has("knots")) {
      // As written: N may still change (--knots), so FillDefaults resolves the range and
      // ValidateProblem checks it.
      std::tie(obstacle.first_knot, obstacle.last_knot) =
          IntegerPair(reader, section.Get("knots"), section.Field("knots"), "[1, -2]");
    }
    problem->obstacles.push_back(obstacle);
  }
}

void ParseConstraints(Reader* reader, const YAML::Node& node, Problem* problem) {
  Section section(reader, node, "constraints",
                  {"initial_state", "terminal_state", "input_bounds", "state_bounds", "obstacles",
                   "terminal_outputs", "output_obstacles"},
                  "{input_bounds: {lower: [-3], upper: [3]}}");
  if (section.Has("initial_state")) {
    problem->initial_state_constraint =
        reader->Bool(section.Get("initial_state"), section.Field("initial_state"));
  }
  if (section.Has("terminal_state")) {
    problem->terminal_state_constraint =
        reader->Bool(section.Get("terminal_state"), section.Field("terminal_state"));
  }
  if (section.Has("input_bounds")) {
    ParseBounds(reader, section.Get("input_bounds"), section.Field("input_bounds"),
                &problem->input_bounds);
  }
  if (section.Has("state_bounds")) {
    ParseBounds(reader, section.Get("state_bounds"), section.Field("state_bounds"),
                &problem->state_bounds);
  }
  if (section.Has("obstacles")) {
    ParseObstacles(reader, section.Get("obstacles"), problem);
  }
  if (section.Has("terminal_outputs")) {
    problem->outputs.terminal_equalities = output_schema::ParseOutputEqualities<Reader, Section>(
        reader, section.Get("terminal_outputs"), section.Field("terminal_outputs"));
  }
  if (section.Has("output_obstacles")) {
    problem->outputs.obstacles = output_schema::ParseOutputObstacles<Reader, Section>(
        reader, section.Get("output_obstacles"), section.Field("output_obstacles"));
  }
}

void ParseCosts(Reader* reader, const YAML::Node& node, Problem* problem) {
  Section section(reader, node, "costs",
                  {"minimum_time", "running", "terminal", "terminal_outputs", "running_outputs"},
                  "{minimum_time: 1.0}");
  if (section.Has("terminal_outputs")) {
    problem->outputs.terminal_costs = output_schema::ParseOutputCosts<Reader, Section>(
        reader, section.Get("terminal_outputs"), section.Field("terminal_outputs"), false);
  }
  if (section.Has("running_outputs")) {
    problem->outputs.running_costs = output_schema::ParseOutputCosts<Reader, Section>(
        reader, section.Get("running_outputs"), section.Field("running_outputs"), true);
  }
  if (section.Has("minimum_time")) {
    problem->minimum_time_weight =
        reader->Number(section.Get("minimum_time"), section.Field("minimum_time"));
  }
  if (section.Has("running")) {
    Section running(reader, section.Get("running"), "costs.running",
                    {"Q", "R", "x_ref", "u_ref", "time_weighted"},
                    "{Q: {diag: [1, 1]}, R: [[0.1]]}");
    RunningCost& cost = problem->running;
    cost.enabled = true;
    cost.Q = reader->Matrix(running.Require("Q", "Q: {diag: [...]} (zeros for no state cost)"),
                            running.Field("Q"));
    cost.R = reader->Matrix(running.Require("R", "R: [[0.1]] (zeros for no input cost)"),
                            running.Field("R"));
    if (running.Has("x_ref")) {
      cost.x_ref = reader->Vector(running.Get("x_ref"), running.Field("x_ref"));
    }
    if (running.Has("u_ref")) {
      cost.u_ref = reader->Vector(running.Get("u_ref"), running.Field("u_ref"));
    }
    if (running.Has("time_weighted")) {
      cost.time_weighted =
          reader->Bool(running.Get("time_weighted"), running.Field("time_weighted"));
    }
  }
  if (section.Has("terminal")) {
    Section terminal(reader, section.Get("terminal"), "costs.terminal", {"Q", "x_ref"},
                     "{Q: {diag: [100, 100]}}");
    TerminalCost& cost = problem->terminal;
    cost.enabled = true;
    cost.Q = reader->Matrix(terminal.Require("Q", "Q: {diag: [...]}"), terminal.Field("Q"));
    if (terminal.Has("x_ref")) {
      cost.x_ref = reader->Vector(terminal.Get("x_ref"), terminal.Field("x_ref"));
    }
  }
}

void ParseLqr(Reader* reader, const YAML::Node& node, LqrWeights* lqr) {
  Section section(reader, node, "lqr", {"Q", "R", "QN"},
                  "{Q: {diag: [10, 1]}, R: [[0.1]], QN: {diag: [100, 100]}}");
  lqr->Q = reader->Matrix(section.Require("Q", "Q: {diag: [10, 1]}"), section.Field("Q"));
  lqr->R = reader->Matrix(section.Require("R", "R: [[0.1]]"), section.Field("R"));
  lqr->QN = reader->Matrix(section.Require("QN", "QN: {diag: [100, 100]}"), section.Field("QN"));
}

void ParseRobust(Reader* reader, const YAML::Node& node, Problem* problem) {
  Section section(reader, node, "robust", {"D", "E1", "Ql", "Rl", "QNl", "rule", "weight"},
                  "{D: [[0.04]]}");
  RobustSpec& robust = problem->robust;
  robust.defined = true;
  robust.D = reader->Matrix(section.Require("D",
                                            "D: [[0.04]] (the disturbance set "
                                            "w' D^-1 w <= 1)"),
                            section.Field("D"));
  // Absent ones stay empty: FillDefaults sizes E1 and copies lqr's weights.
  if (section.Has("E1")) robust.E1 = reader->Matrix(section.Get("E1"), section.Field("E1"));
  if (section.Has("Ql")) robust.Ql = reader->Matrix(section.Get("Ql"), section.Field("Ql"));
  if (section.Has("Rl")) robust.Rl = reader->Matrix(section.Get("Rl"), section.Field("Rl"));
  if (section.Has("QNl")) robust.QNl = reader->Matrix(section.Get("QNl"), section.Field("QNl"));
  if (section.Has("rule")) {
    robust.rule = ParseName<RobustRule>(reader, section.Get("rule"), section.Field("rule"),
                                        &ParseRobustRule, RobustRuleNames());
  }
  if (section.Has("weight")) {
    robust.weight = reader->Number(section.Get("weight"), section.Field("weight"));
  }
}

// simulation: {goal_tolerance: [0.1, 1.0], angle_states: [0]} (SimulationSpec); either key may
// be left out.
void ParseSimulation(Reader* reader, const YAML::Node& node, SimulationSpec* spec) {
  Section section(reader, node, "simulation", {"goal_tolerance", "angle_states"},
                  "{goal_tolerance: [0.1, 1.0], angle_states: [0]}");
  spec->defined = true;
  // Without goal_tolerance every state gets the default (kDefaultGoalTolerance,
  // solver/simulation/success_criterion.h), and the section only names the angle states.
  if (section.Has("goal_tolerance")) {
    spec->goal_tolerance =
        reader->Vector(section.Get("goal_tolerance"), section.Field("goal_tolerance"));
  }
  if (section.Has("angle_states")) {
    const Eigen::VectorXd v =
        reader->Vector(section.Get("angle_states"), section.Field("angle_states"));
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      // In range before the cast (a cast of 1e300 or .inf to int is undefined); ValidateProblem
      // checks the index against nx.
      if (v[i] != std::floor(v[i]) || std::abs(v[i]) > kMaxDimension) {
        reader->FailField(section.Get("angle_states"), section.Field("angle_states"),
                          "entry " + std::to_string(i) + " is not a state index (0, 1, ...)");
      }
      spec->angle_states.push_back(static_cast<int>(v[i]));
    }
  }
}

void ParseSolverSettings(Reader* reader, const YAML::Node& node, SolverSettings* settings) {
  Section section(
      reader, node, "solver",
      {"tolerance", "max_outer_iterations", "max_inner_iterations", "threads", "initial_rho",
       "rho_growth", "max_rho", "inequality_method", "barrier_mu", "barrier_delta",
       "dirtrel_initial_rho", "per_block_penalty", "analytic_lifted_jacobians",
       "dirtrel_inner_solver", "formulation", "nlp_solver"},
      "{tolerance: 1.0e-6}");
  const auto number = [&](const char* key, double* out) {
    if (section.Has(key)) *out = reader->Number(section.Get(key), section.Field(key));
  };
  const auto integer = [&](const char* key, int* out) {
    if (section.Has(key)) *out = reader->Integer(section.Get(key), section.Field(key));
  };
  number("tolerance", &settings->tolerance);
  integer("max_outer_iterations", &settings->max_outer_iterations);
  integer("max_inner_iterations", &settings->max_inner_iterations);
  integer("threads", &settings->threads);
  number("initial_rho", &settings->initial_rho);
  number("rho_growth", &settings->rho_growth);
  number("max_rho", &settings->max_rho);
  if (section.Has("inequality_method")) {
    settings->inequality_method = ParseName<InequalityMethod>(
        reader, section.Get("inequality_method"), section.Field("inequality_method"),
        &ParseInequalityMethod, InequalityMethodNames());
  }
  number("barrier_mu", &settings->barrier_mu);
  number("barrier_delta", &settings->barrier_delta);
  number("dirtrel_initial_rho", &settings->dirtrel_initial_rho);
  if (section.Has("per_block_penalty")) {
    settings->per_block_penalty =
        reader->Bool(section.Get("per_block_penalty"), section.Field("per_block_penalty"));
  }
  if (section.Has("analytic_lifted_jacobians")) {
    settings->analytic_lifted_jacobians = reader->Bool(section.Get("analytic_lifted_jacobians"),
                                                       section.Field("analytic_lifted_jacobians"));
  }
  if (section.Has("dirtrel_inner_solver")) {
    settings->dirtrel_inner_solver = ParseName<InnerSolver>(
        reader, section.Get("dirtrel_inner_solver"), section.Field("dirtrel_inner_solver"),
        &ParseInnerSolver, InnerSolverNames());
  }
  if (section.Has("formulation")) {
    settings->formulation =
        ParseName<Formulation>(reader, section.Get("formulation"), section.Field("formulation"),
                               &ParseFormulation, FormulationNames());
  }
  if (section.Has("nlp_solver")) {
    settings->nlp_solver =
        ParseName<NlpSolver>(reader, section.Get("nlp_solver"), section.Field("nlp_solver"),
                             &ParseNlpSolver, NlpSolverNames());
  }
}

// robot: <name>, or robot: {plugin: <name>, file: <model file>, <option>: <value>, ...}. A
// relative file is resolved against the problem file's directory.
void ParseRobot(Reader* reader, const YAML::Node& node, Problem* problem) {
  if (!node.IsMap()) {
    problem->robot = reader->Text(node, "robot");
    if (problem->robot.empty()) {
      reader->FailField(node, "robot", "is empty; give a robot plugin's name");
    }
    return;
  }
  const char* example = "robot: {plugin: urdf, file: ../robots/two_link.urdf}";
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      reader->Fail(entry.first,
                   "a key of 'robot' must be a plain name, like " + std::string(example));
    }
    const std::string key = entry.first.Scalar(), field = "robot." + key;
    if (reader->LineOf(field) > 0) reader->Fail(entry.first, "duplicate key '" + field + "'");
    reader->Record(field, entry.first);
    const std::string value = reader->Text(entry.second, field);
    if (key == "plugin") {
      problem->robot = value;
    } else if (key == "file") {
      std::filesystem::path file(value);
      if (file.is_relative()) {
        file = (std::filesystem::path(reader->source()).parent_path() / file).lexically_normal();
      }
      problem->robot_configuration.model_file = file.string();
    } else {
      problem->robot_configuration.options[key] = value;
    }
  }
  if (problem->robot.empty()) {
    reader->Fail(node,
                 "the 'robot' map needs 'plugin', the robot plugin's name: " + std::string(example));
  }
}

Problem ParseProblem(Reader* reader, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(reader->source() +
                     ": the problem file is empty; it must be a YAML map (robot: ..., knots: "
                     "..., ...), see data/problems/pendulum.yaml");
  }
  Section top(reader, root, "",
              {"robot", "parameters", "method", "integrator", "knots", "time", "x0", "goal",
               "constraints", "costs", "lqr", "robust", "initial_guess", "solver",
               "simulation"},
              "");
  Problem problem;
  problem.source = reader->source();
  ParseRobot(reader, top.Require("robot", "robot: pendulum (a robot plugin's name)"), &problem);
  if (top.Has("parameters")) ParseParameters(reader, top.Get("parameters"), &problem);
  if (top.Has("method")) {
    problem.method = ParseName<Method>(reader, top.Get("method"), "method", &ParseMethod,
                                       MethodNames());
  }
  if (top.Has("integrator")) {
    problem.integrator = ParseName<Integrator>(reader, top.Get("integrator"), "integrator",
                                               &ParseIntegrator, IntegratorNames());
  }
  problem.knots = reader->Integer(top.Require("knots", "knots: 51"), "knots");
  ParseTime(reader, top.Require("time", "time: {min: 1.0, max: 4.0} or time: {fixed: 5.0}"),
            &problem.time);
  problem.x0 = reader->Vector(top.Require("x0", "x0: [0, 0]"), "x0");
  problem.goal = reader->Vector(top.Require("goal", "goal: [pi, 0]"), "goal");
  if (top.Has("constraints")) ParseConstraints(reader, top.Get("constraints"), &problem);
  if (top.Has("costs")) ParseCosts(reader, top.Get("costs"), &problem);
  ParseLqr(reader,
           top.Require("lqr",
                       "lqr: {Q: {diag: [10, 1]}, R: [[0.1]], QN: {diag: [100, 100]}} "
                       "(the TVLQR weights)"),
           &problem.lqr);
  if (top.Has("robust")) ParseRobust(reader, top.Get("robust"), &problem);
  if (top.Has("initial_guess")) {
    Section guess(reader, top.Get("initial_guess"), "initial_guess", {"duration"},
                  "{duration: 2.5}");
    if (guess.Has("duration")) {
      problem.initial_guess.duration =
          reader->Number(guess.Get("duration"), guess.Field("duration"));
    }
  }
  if (top.Has("solver")) ParseSolverSettings(reader, top.Get("solver"), &problem.solver);
  if (top.Has("simulation")) ParseSimulation(reader, top.Get("simulation"), &problem.simulation);
  return problem;
}

// Where each document the parser reads starts; the events themselves are not needed.
class DocumentStart : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { mark_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  const YAML::Mark& mark() const { return mark_; }

 private:
  YAML::Mark mark_ = YAML::Mark::null_mark();
};

// Throws InputError if `text` holds a second document. Reads at most two documents, where
// YAML::LoadAll reads until the parser stops: yaml-cpp 0.7 does not advance past a ',' that
// begins a document, so LoadAll on "," built empty documents until memory ran out. A second
// document that starts where the first did is that case, reported as the syntax error it is.
void CheckSingleDocument(const std::string& text, const std::string& source_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStart first, second;
  if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second)) return;
  const YAML::Mark& at = second.mark();
  const std::string where = source_name + (at.is_null() ? "" : ":" + std::to_string(at.line + 1));
  if (!at.is_null() && !first.mark().is_null() && at.pos <= first.mark().pos) {
    const std::string token = at.pos >= 0 && static_cast<size_t>(at.pos) < text.size()
                                  ? std::string(1, text[static_cast<size_t>(at.pos)])
                                  : std::string("end of file");
    throw InputError(where + ":" + std::to_string(at.column + 1) + ": YAML syntax error: '" +
                     token +
                     "' cannot begin a document; fix the YAML at that position (check "
                     "indentation, brackets, colons)");
  }
  throw InputError(where +
                   ": a second YAML document (after '---'); a problem file is one document: "
                   "remove the '---' line and merge or delete what follows it");
}

}  // namespace

ProblemFile ParseProblemYaml(const std::string& text, const std::string& source_name) {
  ProblemFile file;
  Reader reader(source_name, &file.lines);
  YAML::Node root;
  try {
    // At most one document: a second one (after '---') is an error, not silently ignored.
    CheckSingleDocument(text, source_name);
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg +
                     "; fix the YAML at that position (check indentation, brackets, colons)");
  }
  try {
    file.problem = ParseProblem(&reader, root);
  } catch (const YAML::Exception& e) {
    // Not expected (the parser checks node types before using them); kept as a clear message.
    const std::string where =
        e.mark.is_null() ? source_name : source_name + ":" + std::to_string(e.mark.line + 1);
    throw InputError(where + ": cannot read the problem: " + e.msg);
  }
  return file;
}

ProblemFile LoadProblemFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path +
                     ": problem file not found; check the path (relative paths start at "
                     "the current directory; the shipped problems are in "
                     "data/problems/)");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a directory, not a problem file; give a .yaml file");
  }
  // A regular file of bounded size (no FIFO, device or /dev/zero; docs/problem_files.md,
  // "Input limits").
  return ParseProblemYaml(ReadBoundedFile(path, kMaxProblemFileBytes, "problem file"), path);
}

}  // namespace dirtrel
