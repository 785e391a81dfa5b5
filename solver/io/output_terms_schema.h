// The problem file's keys for task-space outputs (solver/output_terms.h; docs/problem_files.md,
// "Task-space outputs"):
//
//   costs:
//     terminal_outputs: [{output: tool.velocity, W: {diag: [10, 10, 10]}, ref: [0, 0, 0]}]
//     running_outputs:  [{output: tool.position, W: ..., ref: ..., time_weighted: true}]
//   constraints:
//     terminal_outputs: [{output: tool.position, value: [0.4, 0, 1.03]}]
//     output_obstacles: [{output: tool.position, box: {lower: [...], upper: [...]},
//                         knots: [0, -1]},
//                        {output: ..., sphere: {center: [...], radius: 0.1}},
//                        {output: ..., half_space: {normal: [0, 0, 1], offset: 0}}]
//
// Written against the problem-file parser's Reader and Section (problem_file.cc, which
// instantiates these templates), so that the output keys live in a file of their own. What
// needs the robot (does the output exist, its size) is checked later by ValidateOutputTerms.
#ifndef DIRTREL_SOLVER_IO_OUTPUT_TERMS_SCHEMA_H_
#define DIRTREL_SOLVER_IO_OUTPUT_TERMS_SCHEMA_H_

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "solver/output_terms.h"

namespace dirtrel {
namespace output_schema {

// The elements of a list-valued key, each with its field path "path[k]" recorded.
template <class Reader>
std::vector<std::pair<YAML::Node, std::string>> Elements(Reader* reader, const YAML::Node& node,
                                                         const std::string& path,
                                                         const std::string& example) {
  if (!node.IsSequence()) {
    reader->FailField(node, path, "expected a list like [" + example + "]");
  }
  std::vector<std::pair<YAML::Node, std::string>> out;
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string field = path + "[" + std::to_string(k) + "]";
    reader->Record(field, node[k]);
    out.emplace_back(node[k], field);
  }
  return out;
}

template <class Reader, class Section>
std::string OutputName(Reader* reader, const Section& section) {
  const std::string name =
      reader->Text(section.Require("output",
                                   "output: tool0.position (an output of the robot; "
                                   "dirtrel_check_plugin lists them)"),
                   section.Field("output"));
  if (name.empty()) {
    reader->FailField(section.Get("output"), section.Field("output"),
                      "is empty; name an output of the robot");
  }
  return name;
}

// costs.terminal_outputs or costs.running_outputs.
template <class Reader, class Section>
std::vector<OutputCost> ParseOutputCosts(Reader* reader, const YAML::Node& node,
                                         const std::string& path, bool running) {
  const std::string example = running ? "{output: tool0.position, W: {diag: [1, 1, 1]}}"
                                      : "{output: tool0.velocity, W: {diag: [10, 10, 10]}}";
  std::vector<std::string> keys = {"output", "W", "ref"};
  if (running) keys.push_back("time_weighted");
  std::vector<OutputCost> out;
  for (const auto& [element, field] : Elements(reader, node, path, example)) {
    Section section(reader, element, field, keys, example);
    OutputCost cost;
    cost.output = OutputName(reader, section);
    cost.W = reader->Matrix(section.Require("W", "W: {diag: [1, 1, 1]} (the output's weight)"),
                            section.Field("W"));
    if (section.Has("ref")) cost.ref = reader->Vector(section.Get("ref"), section.Field("ref"));
    if (section.Has("time_weighted")) {
      cost.time_weighted =
          reader->Bool(section.Get("time_weighted"), section.Field("time_weighted"));
    }
    if (!running) cost.time_weighted = false;
    out.push_back(std::move(cost));
  }
  return out;
}

// constraints.terminal_outputs.
template <class Reader, class Section>
std::vector<OutputEquality> ParseOutputEqualities(Reader* reader, const YAML::Node& node,
                                                  const std::string& path) {
  const std::string example = "{output: tool0.position, value: [0.4, 0, 1.03]}";
  std::vector<OutputEquality> out;
  for (const auto& [element, field] : Elements(reader, node, path, example)) {
    Section section(reader, element, field, {"output", "value"}, example);
    OutputEquality equality;
    equality.output = OutputName(reader, section);
    equality.value = reader->Vector(
        section.Require("value", "value: [0.4, 0, 1.03] (the output's required final value)"),
        section.Field("value"));
    out.push_back(std::move(equality));
  }
  return out;
}

// constraints.output_obstacles: exactly one of sphere, box, half_space per obstacle.
template <class Reader, class Section>
std::vector<OutputObstacle> ParseOutputObstacles(Reader* reader, const YAML::Node& node,
                                                 const std::string& path) {
  const std::string example =
      "{output: tool0.position, box: {lower: [0.3, -0.4, 0.9], upper: [0.8, 0.4, 1.0]}}";
  const std::string shapes =
      "sphere: {center: [...], radius: r}, box: {lower: [...], upper: [...]} or "
      "half_space: {normal: [...], offset: b}";
  std::vector<OutputObstacle> out;
  for (const auto& [element, field] : Elements(reader, node, path, example)) {
    Section section(reader, element, field, {"output", "sphere", "box", "half_space", "knots"},
                    example);
    OutputObstacle o;
    o.output = OutputName(reader, section);
    const int given =
        int(section.Has("sphere")) + int(section.Has("box")) + int(section.Has("half_space"));
    if (given != 1) {
      reader->FailField(element, field,
                        std::string(given == 0 ? "has no shape" : "has more than one shape") +
                            "; give exactly one of " + shapes);
    }
    if (section.Has("sphere")) {
      o.shape = ObstacleShape::kSphere;
      Section shape(reader, section.Get("sphere"), section.Field("sphere"), {"center", "radius"},
                    "{center: [0.5, 0, 0.8], radius: 0.1}");
      o.center =
          reader->Vector(shape.Require("center", "center: [0.5, 0, 0.8]"), shape.Field("center"));
      o.radius = reader->Number(shape.Require("radius", "radius: 0.1"), shape.Field("radius"));
    } else if (section.Has("box")) {
      o.shape = ObstacleShape::kBox;
      Section shape(reader, section.Get("box"), section.Field("box"), {"lower", "upper"},
                    "{lower: [0.3, -0.4, 0.9], upper: [0.8, 0.4, 1.0]}");
      o.lower =
          reader->Vector(shape.Require("lower", "lower: [0.3, -0.4, 0.9]"), shape.Field("lower"));
      o.upper =
          reader->Vector(shape.Require("upper", "upper: [0.8, 0.4, 1.0]"), shape.Field("upper"));
    } else {
      o.shape = ObstacleShape::kHalfSpace;
      Section shape(reader, section.Get("half_space"), section.Field("half_space"),
                    {"normal", "offset"}, "{normal: [0, 0, 1], offset: 0}");
      o.normal = reader->Vector(
          shape.Require("normal", "normal: [0, 0, 1] (pointing out of the obstacle)"),
          shape.Field("normal"));
      o.offset = reader->Number(shape.Require("offset", "offset: 0"), shape.Field("offset"));
    }
    if (section.Has("knots")) {
      // As written: N may still change (--knots); FillDefaults resolves, validation checks.
      const YAML::Node knots = section.Get("knots");
      const std::string knots_field = section.Field("knots");
      if (!knots.IsSequence() || knots.size() != 2) {
        reader->FailField(knots, knots_field,
                          "expected two whole numbers [first, last] like [1, -2]");
      }
      reader->Record(knots_field + "[0]", knots[0]);
      reader->Record(knots_field + "[1]", knots[1]);
      o.first_knot = reader->Integer(knots[0], knots_field + "[0]");
      o.last_knot = reader->Integer(knots[1], knots_field + "[1]");
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace output_schema
}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_OUTPUT_TERMS_SCHEMA_H_
