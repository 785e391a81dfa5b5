#include "solver/io/solution_json.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <limits>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/atomic_file.h"
#include "solver/io/bounded_file.h"
#include "solver/io/json_writer.h"

namespace dirtrel {

// ---------------------------------------------------------------------------------------------
// Writing

std::string SolutionToJson(const Solution& s) {
  using Layout = JsonWriter::Layout;
  JsonWriter w;
  w.BeginObject();
  w.Key("format").String(kSolutionFormat);
  w.Key("robot").String(s.robot);
  w.Key("method").String(s.method);
  w.Key("integrator").String(s.integrator);
  w.Key("N").Int(s.N);
  w.Key("nx").Int(s.nx);
  w.Key("nu").Int(s.nu);
  w.Key("nw").Int(s.nw);
  w.Key("h").Number(s.h);
  w.Key("t").Numbers(s.t);
  w.Key("x").Matrix(s.x);
  w.Key("u").Matrix(s.u);
  w.Key("K").Matrices(s.K);
  w.Key("P").Matrices(s.P);
  if (!s.E.empty()) w.Key("E").Matrices(s.E);

  w.Key("cost").BeginObject(Layout::kInline);
  w.Key("total").Number(s.cost_total);
  w.Key("nominal").Number(s.cost_nominal);
  w.Key("robust").Number(s.cost_robust);
  w.Key("robust_algorithm1").Number(s.cost_robust_algorithm1);
  w.EndObject();

  w.Key("max_defect").Number(s.max_defect);
  w.Key("max_violation").Number(s.max_violation);
  w.Key("converged").Bool(s.converged);
  w.Key("status").String(s.status);
  w.Key("outer_iterations").Int(s.outer_iterations);
  w.Key("inner_iterations").Int(s.inner_iterations);
  w.Key("solve_seconds").Number(s.solve_seconds);
  if (s.method == "dirtrel") {
    // DIRTREL only: its own part, and the DIRTRAN warm start run before it (zeros when the
    // run was warm-started from --initial_guess instead).
    w.Key("dirtrel_seconds").Number(s.dirtrel_seconds);
    w.Key("warm_start").BeginObject(Layout::kInline);
    w.Key("outer_iterations").Int(s.warm_start_outer_iterations);
    w.Key("inner_iterations").Int(s.warm_start_inner_iterations);
    w.Key("seconds").Number(s.warm_start_seconds);
    w.Key("converged").Bool(s.warm_start_converged);
    w.EndObject();
  }

  w.Key("parameters").BeginObject(Layout::kInline);
  for (const auto& [name, value] : s.parameters) w.Key(name).Number(value);
  w.EndObject();

  w.Key("state_names").Strings(s.state_names);
  w.Key("input_names").Strings(s.input_names);
  w.Key("disturbance_names").Strings(s.disturbance_names);
  w.Key("D").Matrix(s.D);
  w.Key("E1").Matrix(s.E1);
  w.Key("Q").Matrix(s.Q);
  w.Key("R").Matrix(s.R);
  w.Key("QN").Matrix(s.QN);
  w.Key("Ql").Matrix(s.Ql);
  w.Key("Rl").Matrix(s.Rl);
  w.Key("QNl").Matrix(s.QNl);
  w.Key("robust_rule").String(s.robust_rule);
  w.Key("inner_solver").String(s.inner_solver);
  w.Key("inner_solver_stages").Strings(s.inner_solver_stages);
  w.Key("formulation").String(s.formulation);
  w.Key("nlp_solver").String(s.nlp_solver);
  w.Key("nlp_solver_stages").Strings(s.nlp_solver_stages);
  w.Key("formulation_requested").String(s.formulation_requested);
  w.Key("kkt").BeginObject(Layout::kInline);
  w.Key("stationarity").Number(s.kkt_stationarity);
  w.Key("complementarity").Number(s.kkt_complementarity);
  w.EndObject();
  w.Key("failed_evaluations").BeginObject(Layout::kInline);
  w.Key("count").Int(s.failed_evaluations);
  w.Key("last").String(s.last_failed_evaluation);
  w.EndObject();
  if (!s.unmet_constraints.empty()) {  // status "infeasible"
    w.Key("unmet_constraints").BeginArray();
    for (const auto& [label, violation] : s.unmet_constraints) {
      w.BeginObject(Layout::kInline);
      w.Key("constraint").String(label);
      w.Key("violation").Number(violation);
      w.EndObject();
    }
    w.EndArray();
  }

  const DerivativeCheckRecord& check = s.derivative_check;
  if (check.ran) {  // status max_iterations, stalled, infeasible or failed
    w.Key("derivative_check").BeginObject(Layout::kInline);
    w.Key("knots").Numbers(std::vector<double>(check.knots.begin(), check.knots.end()));
    w.Key("agree").Bool(check.agree);
    w.Key("worst_knot").Int(check.worst_knot);
    w.Key("worst").String(check.worst);
    w.Key("error_over_tolerance").Number(check.worst_ratio);
    w.EndObject();
  }

  w.Key("history").BeginArray();
  for (const OuterIterationRecord& r : s.history) {
    w.BeginObject(Layout::kInline);
    w.Key("iteration").Int(r.iteration);
    w.Key("phase").String(r.phase);
    w.Key("cost").Number(r.cost);
    w.Key("max_violation").Number(r.max_violation);
    w.Key("rho").Number(r.rho);
    w.Key("inner_iterations").Int(r.inner_iterations);
    w.Key("step_norm").Number(r.step_norm);
    w.Key("seconds").Number(r.seconds);
    w.Key("worst_constraint").String(r.worst);
    w.Key("failed_evaluations").Int(r.failed_evaluations);
    w.Key("stationarity").Number(r.stationarity);
    w.EndObject();
  }
  w.EndArray();

  w.EndObject();
  return w.str();
}

void WriteSolutionJson(const Solution& s, const std::string& path) {
  WriteFileAtomically(path, SolutionToJson(s));
}

// ---------------------------------------------------------------------------------------------
// Reading

namespace {

// A dimension a field must have, with the name the message uses ("N", "nx", ...).
struct Dim {
  int size;  // -1: any
  const char* name;
};
constexpr Dim kAny{-1, ""};

// A node of the document and its name in messages: "x", "cost.total", "history[3].rho".
struct Field {
  YAML::Node node;
  std::string name;
};

// Reads typed values out of the parsed document; every failure names the file and the field.
class FieldReader {
 public:
  explicit FieldReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(path_ + ": field '" + field + "': " + what +
                     "; the file is damaged or was not written by dirtrel (" + kSolutionFormat +
                     "): regenerate it by solving again");
  }

  // object.key, which must exist.
  Field At(const Field& object, const std::string& key) const {
    const std::string name = object.name.empty() ? key : object.name + "." + key;
    if (!object.node.IsMap()) Fail(object.name, "expected an object");
    const YAML::Node node = object.node[key];
    if (!node.IsDefined()) Fail(name, "missing");
    return {node, name};
  }

  // array[i] (i < size, checked by the caller).
  static Field At(const Field& array, size_t i) {
    return {array.node[i], array.name + "[" + std::to_string(i) + "]"};
  }

  double Number(const Field& f) const {
    if (f.node.IsNull()) return std::numeric_limits<double>::quiet_NaN();
    if (!f.node.IsScalar()) Fail(f.name, "expected a number or null");
    const std::string& text = f.node.Scalar();
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      Fail(f.name, "expected a number or null, found '" + text + "'");
    }
    return value;
  }

  int Int(const Field& f) const {
    if (!f.node.IsScalar()) Fail(f.name, "expected an integer");
    const std::string& text = f.node.Scalar();
    long long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < INT_MIN ||
        value > INT_MAX) {
      Fail(f.name, "expected an integer, found '" + text + "'");
    }
    return static_cast<int>(value);
  }

  // A size: an integer in [0, max], checked before anything is built from it; `of` names
  // the limit ("knots") in the message.
  int Count(const Field& f, int max, const char* of) const {
    const int value = Int(f);
    if (value < 0) Fail(f.name, "must be >= 0, found " + std::to_string(value));
    if (value > max) {
      Fail(f.name, std::to_string(value) + " is more than the " + std::to_string(max) + " " + of +
                       " a solution may have (docs/problem_files.md, \"Input limits\")");
    }
    return value;
  }

  bool Bool(const Field& f) const {
    if (f.node.IsScalar() && f.node.Scalar() == "true") return true;
    if (f.node.IsScalar() && f.node.Scalar() == "false") return false;
    Fail(f.name, "expected true or false");
  }

  std::string String(const Field& f) const {
    if (!f.node.IsScalar()) Fail(f.name, "expected a string");
    return f.node.Scalar();
  }

  void ExpectArray(const Field& f, Dim length, const std::string& of) const {
    if (!f.node.IsSequence()) Fail(f.name, "expected an array of " + of);
    if (length.size >= 0 && static_cast<int>(f.node.size()) != length.size) {
      Fail(f.name, "expected " + std::to_string(length.size) + " " + of + " (" + length.name +
                       "), found " + std::to_string(f.node.size()));
    }
  }

  std::vector<double> Numbers(const Field& f, Dim length) const {
    ExpectArray(f, length, "numbers");
    std::vector<double> values;
    for (size_t i = 0; i < f.node.size(); ++i) values.push_back(Number(At(f, i)));
    return values;
  }

  std::vector<std::string> Strings(const Field& f) const {
    ExpectArray(f, kAny, "strings");
    std::vector<std::string> values;
    for (size_t i = 0; i < f.node.size(); ++i) values.push_back(String(At(f, i)));
    return values;
  }

  // An array of rows. With kAny dimensions the rows must still all have the same length;
  // [] is then the empty 0 x 0 matrix.
  Eigen::MatrixXd Matrix(const Field& f, Dim rows, Dim cols) const {
    ExpectArray(f, rows, "rows");
    const Eigen::Index n_rows = static_cast<Eigen::Index>(f.node.size());
    Eigen::Index n_cols = std::max(cols.size, 0);
    if (cols.size < 0 && n_rows > 0) {
      ExpectArray(At(f, 0), kAny, "numbers (a row)");
      n_cols = static_cast<Eigen::Index>(f.node[0].size());
    }
    const Dim row_length = cols.size >= 0 ? cols : Dim{static_cast<int>(n_cols), "as row 0"};
    Eigen::MatrixXd m(n_rows, n_cols);
    for (Eigen::Index r = 0; r < n_rows; ++r) {
      const Field row = At(f, static_cast<size_t>(r));
      ExpectArray(row, row_length, "numbers");
      for (Eigen::Index c = 0; c < n_cols; ++c) m(r, c) = Number(At(row, static_cast<size_t>(c)));
    }
    return m;
  }

  std::vector<Eigen::MatrixXd> Matrices(const Field& f, Dim count, Dim rows, Dim cols) const {
    ExpectArray(f, count, "matrices");
    std::vector<Eigen::MatrixXd> ms;
    for (size_t i = 0; i < f.node.size(); ++i) ms.push_back(Matrix(At(f, i), rows, cols));
    return ms;
  }

 private:
  std::string path_;
};

// A JSON document has no YAML anchors (&a), aliases (*a) or tags (!t) outside its strings.
// yaml-cpp, which reads the file, would expand an alias to a shared copy, so that a few bytes
// ("P": [*p, *p, ...]) stand for a whole matrix each and the file size no longer bounds what is
// built from it. Returns the offset of the first such character, or npos.
size_t FirstNonJsonMarker(const std::string& text) {
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '&' || c == '*' || c == '!') {
      return i;
    }
  }
  return std::string::npos;
}

}  // namespace

Solution ReadSolutionJson(const std::string& path) {
  if (::access(path.c_str(), F_OK) != 0) {
    throw InputError(path +
                     ": cannot read the file; check the path (dirtrel_solve writes it "
                     "as <output dir>/solution.json)");
  }
  // A regular file of bounded size: a directory, FIFO or device is an error that names it.
  return ParseSolutionJson(ReadBoundedFile(path, kMaxSolutionFileBytes, "solution file"), path);
}

Solution ParseSolutionJson(const std::string& text, const std::string& path) {
  const size_t marker = FirstNonJsonMarker(text);
  if (marker != std::string::npos) {
    throw InputError(path + ": not valid JSON: '" + text.substr(marker, 1) + "' at byte " +
                     std::to_string(marker) +
                     " outside a string (a YAML anchor, alias or tag); the file is damaged or "
                     "was not written by dirtrel: regenerate it by solving again");
  }
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ": not valid JSON: " + e.what() +
                     "; the file is damaged or truncated: regenerate it by solving again");
  }
  if (!document.IsMap()) {
    throw InputError(path + ": not a dirtrel solution: expected a JSON object at the top level");
  }

  const FieldReader in(path);
  const Field root{document, ""};
  auto at = [&](const char* key) { return in.At(root, key); };

  const std::string format = in.String(at("format"));
  if (format != kSolutionFormat) {
    in.Fail("format",
            "unsupported format '" + format + "', this version reads '" + kSolutionFormat + "'");
  }

  Solution s;
  s.robot = in.String(at("robot"));
  s.method = in.String(at("method"));
  s.integrator = in.String(at("integrator"));
  s.N = in.Count(at("N"), kMaxKnots, "knots");
  s.nx = in.Count(at("nx"), kMaxDimension, "states");
  s.nu = in.Count(at("nu"), kMaxDimension, "inputs");
  s.nw = in.Count(at("nw"), kMaxDimension, "disturbances");
  s.h = in.Number(at("h"));

  const Dim N{s.N, "N"}, N1{std::max(s.N - 1, 0), "N-1"};
  const Dim nx{s.nx, "nx"}, nu{s.nu, "nu"};
  s.t = in.Numbers(at("t"), N);
  s.x = in.Matrix(at("x"), N, nx);
  s.u = in.Matrix(at("u"), N1, nu);
  s.K = in.Matrices(at("K"), N1, nu, nx);
  s.P = in.Matrices(at("P"), N, nx, nx);
  if (document["E"].IsDefined()) s.E = in.Matrices(at("E"), N, nx, nx);  // optional

  const Field cost = at("cost");
  s.cost_total = in.Number(in.At(cost, "total"));
  s.cost_nominal = in.Number(in.At(cost, "nominal"));
  s.cost_robust = in.Number(in.At(cost, "robust"));
  s.cost_robust_algorithm1 = in.Number(in.At(cost, "robust_algorithm1"));

  s.max_defect = in.Number(at("max_defect"));
  s.max_violation = in.Number(at("max_violation"));
  s.converged = in.Bool(at("converged"));
  s.status = in.String(at("status"));
  s.outer_iterations = in.Int(at("outer_iterations"));
  s.inner_iterations = in.Int(at("inner_iterations"));
  s.solve_seconds = in.Number(at("solve_seconds"));
  if (document["warm_start"].IsDefined()) {  // optional: DIRTREL only
    s.dirtrel_seconds = in.Number(at("dirtrel_seconds"));
    const Field warm = at("warm_start");
    s.warm_start_outer_iterations = in.Int(in.At(warm, "outer_iterations"));
    s.warm_start_inner_iterations = in.Int(in.At(warm, "inner_iterations"));
    s.warm_start_seconds = in.Number(in.At(warm, "seconds"));
    s.warm_start_converged = in.Bool(in.At(warm, "converged"));
  }

  const Field parameters = at("parameters");
  if (!parameters.node.IsMap()) in.Fail("parameters", "expected an object {name: value, ...}");
  for (const auto& entry : parameters.node) {  // yaml-cpp keeps the file's order
    const std::string name = in.String({entry.first, "parameters (a name)"});
    s.parameters.emplace_back(name, in.Number({entry.second, "parameters." + name}));
  }

  s.state_names = in.Strings(at("state_names"));
  s.input_names = in.Strings(at("input_names"));
  s.disturbance_names = in.Strings(at("disturbance_names"));
  const std::pair<const char*, Eigen::MatrixXd*> weights[] = {
      {"D", &s.D},   {"E1", &s.E1}, {"Q", &s.Q},   {"R", &s.R},
      {"QN", &s.QN}, {"Ql", &s.Ql}, {"Rl", &s.Rl}, {"QNl", &s.QNl}};
  for (const auto& [key, matrix] : weights) *matrix = in.Matrix(at(key), kAny, kAny);
  s.robust_rule = in.String(at("robust_rule"));
  // Optional: files written before it existed are still valid initial guesses.
  if (document["inner_solver"].IsDefined()) s.inner_solver = in.String(at("inner_solver"));
  if (document["formulation"].IsDefined()) s.formulation = in.String(at("formulation"));
  if (document["nlp_solver"].IsDefined()) s.nlp_solver = in.String(at("nlp_solver"));
  if (document["nlp_solver_stages"].IsDefined()) {
    s.nlp_solver_stages = in.Strings(at("nlp_solver_stages"));
  }
  if (document["formulation_requested"].IsDefined()) {
    s.formulation_requested = in.String(at("formulation_requested"));
  }
  if (document["inner_solver_stages"].IsDefined()) {
    s.inner_solver_stages = in.Strings(at("inner_solver_stages"));
  }

  if (document["failed_evaluations"].IsDefined()) {  // optional: files before it lack it
    const Field failed = at("failed_evaluations");
    s.failed_evaluations = in.Int(in.At(failed, "count"));
    s.last_failed_evaluation = in.String(in.At(failed, "last"));
  }
  if (document["unmet_constraints"].IsDefined()) {  // optional: status "infeasible"
    const Field unmet = at("unmet_constraints");
    in.ExpectArray(unmet, kAny, "objects");
    for (size_t i = 0; i < unmet.node.size(); ++i) {
      const Field item = FieldReader::At(unmet, i);
      s.unmet_constraints.emplace_back(in.String(in.At(item, "constraint")),
                                       in.Number(in.At(item, "violation")));
    }
  }

  if (document["derivative_check"].IsDefined()) {  // optional: a solve that stalled
    const Field check = at("derivative_check");
    DerivativeCheckRecord& d = s.derivative_check;
    d.ran = true;
    const Field knots = in.At(check, "knots");
    in.ExpectArray(knots, kAny, "knot indices");
    for (size_t i = 0; i < knots.node.size(); ++i) {
      d.knots.push_back(in.Int(FieldReader::At(knots, i)));
    }
    d.agree = in.Bool(in.At(check, "agree"));
    d.worst_knot = in.Int(in.At(check, "worst_knot"));
    d.worst = in.String(in.At(check, "worst"));
    d.worst_ratio = in.Number(in.At(check, "error_over_tolerance"));
  }

  const Field history = at("history");
  in.ExpectArray(history, kAny, "objects");
  for (size_t i = 0; i < history.node.size(); ++i) {
    const Field item = FieldReader::At(history, i);
    OuterIterationRecord r;
    r.iteration = in.Int(in.At(item, "iteration"));
    r.phase = in.String(in.At(item, "phase"));
    r.cost = in.Number(in.At(item, "cost"));
    r.max_violation = in.Number(in.At(item, "max_violation"));
    r.rho = in.Number(in.At(item, "rho"));
    r.inner_iterations = in.Int(in.At(item, "inner_iterations"));
    r.step_norm = in.Number(in.At(item, "step_norm"));
    r.seconds = in.Number(in.At(item, "seconds"));
    // Added after dirtrel.solution/1 was first written; older files lack it.
    if (item.node.IsMap() && item.node["worst_constraint"].IsDefined()) {
      r.worst = in.String(in.At(item, "worst_constraint"));
    }
    if (item.node.IsMap() && item.node["failed_evaluations"].IsDefined()) {  // optional, later
      r.failed_evaluations = in.Int(in.At(item, "failed_evaluations"));
    }
    if (item.node.IsMap() && item.node["stationarity"].IsDefined()) {  // optional, later
      r.stationarity = in.Number(in.At(item, "stationarity"));
    }
    s.history.push_back(r);
  }
  return s;
}

}  // namespace dirtrel
