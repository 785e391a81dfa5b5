#include "solver/simulation/closed_loop_output.h"

#include <cmath>
#include <cstdio>

#include "solver/io/json_writer.h"

namespace dirtrel {
namespace {

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", v);
  return buffer;
}

std::string CsvName(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string quoted = "\"";
  for (char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string NameOr(const std::vector<std::string>& names, int j, const char* prefix) {
  return j < static_cast<int>(names.size()) ? names[j] : prefix + std::to_string(j);
}

std::vector<double> IntsAsDoubles(const std::vector<int>& v) { return {v.begin(), v.end()}; }

}  // namespace

std::string ClosedLoopCsv(const ClosedLoopRecord& record) {
  const ClosedLoopTrajectory& run = record.run;
  const int nx = static_cast<int>(run.x.cols());
  const int nu = static_cast<int>(run.u.cols());
  std::string out = "t";
  for (int j = 0; j < nx; ++j) out += "," + CsvName(NameOr(record.state_names, j, "x"));
  for (int j = 0; j < nu; ++j) out += "," + CsvName(NameOr(record.input_names, j, "u"));
  out += "\n";
  for (int k = 0; k < run.NumSamples(); ++k) {
    out += Number(run.t[k]);
    for (int j = 0; j < nx; ++j) out += "," + Number(run.x(k, j));
    const int interval = run.substeps > 0 ? k / run.substeps : 0;
    const bool has_input = k + 1 < run.NumSamples() && interval < run.u.rows();
    for (int j = 0; j < nu; ++j) out += "," + (has_input ? Number(run.u(interval, j)) : "");
    out += "\n";
  }
  return out;
}

std::string ClosedLoopJson(const ClosedLoopRecord& record) {
  JsonWriter w;
  w.BeginObject();
  w.Key("format").String(kSimulationFormat);
  w.Key("label").String(record.label);
  w.Key("solution").String(record.solution_path);
  w.Key("robot").String(record.robot);
  w.Key("method").String(record.method);
  w.Key("plant_parameters").BeginObject(JsonWriter::Layout::kInline);
  for (const auto& [name, value] : record.plant_parameters) w.Key(name).Number(value);
  w.EndObject();
  w.Key("disturbance").String(record.disturbance);
  w.Key("seed").Int(static_cast<long long>(record.seed));
  w.Key("substeps").Int(record.run.substeps);
  w.Key("criterion").BeginObject(JsonWriter::Layout::kInline);
  w.Key("angle_states").Numbers(IntsAsDoubles(record.criterion.angle_states));
  w.Key("rate_states").Numbers(IntsAsDoubles(record.criterion.rate_states));
  w.Key("angle_tolerance").Number(record.criterion.angle_tolerance);
  w.Key("rate_tolerance").Number(record.criterion.rate_tolerance);
  if (record.criterion.goal_tolerance.size() > 0) {  // per state (null: not judged)
    const Eigen::VectorXd& g = record.criterion.goal_tolerance;
    w.Key("goal_tolerance").Numbers({g.data(), g.data() + g.size()});
  }
  w.EndObject();
  w.Key("goal").Numbers({record.goal.data(), record.goal.data() + record.goal.size()});
  w.Key("verdict").BeginObject(JsonWriter::Layout::kInline);
  w.Key("success").Bool(record.verdict.success);
  w.Key("angle_error").Number(record.verdict.angle_error);
  w.Key("rate_error").Number(record.verdict.rate_error);
  w.Key("reason").String(record.verdict.reason);
  if (record.criterion.goal_tolerance.size() > 0) {
    w.Key("worst_state").Int(record.verdict.worst_state);
    w.Key("worst_state_error").Number(record.verdict.worst_state_error);
  }
  if (record.verdict.path_checked) {  // null: nothing of that kind to check
    w.Key("worst_bound_excess").Number(record.verdict.worst_bound_excess);
    w.Key("min_obstacle_clearance").Number(record.verdict.min_obstacle_clearance);
  }
  w.EndObject();
  w.Key("diverged").Bool(record.run.diverged);
  w.Key("message").String(record.run.message);
  w.Key("t").Numbers(record.run.t);
  w.Key("x").Matrix(record.run.x);
  w.Key("u").Matrix(record.run.u);
  w.Key("knot_x").Matrix(record.run.KnotStates());
  w.EndObject();
  return w.str();
}

}  // namespace dirtrel
