#include "solver/simulation/disturbance_spec.h"

#include <cmath>
#include <random>
#include <vector>

#include "solver/error.h"
#include "solver/io/parse_number.h"

namespace dirtrel {
namespace {

std::string Usage(const std::string& what, const std::string& text) {
  return what + "=" + text +
         ": use none, constant:w1,w2,.., ellipsoid, ellipsoid:boundary or noise:a1,a2,.. "
         "(one number per disturbance channel)";
}

Eigen::VectorXd ParseNumbers(const std::string& list, const std::string& what,
                             const std::string& text) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? comma : comma - start);
    double v = 0.0;
    if (!ParseNumber(item, &v) || !std::isfinite(v)) {
      throw InputError(Usage(what, text) + "; '" + item + "' is not a number");
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

DisturbanceSpec ParseDisturbanceSpec(const std::string& text, const std::string& what) {
  DisturbanceSpec spec;
  spec.text = text;
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (kind == "none" || kind.empty()) {
    if (colon != std::string::npos) throw InputError(Usage(what, text));
    spec.kind = DisturbanceSpec::Kind::kNone;
  } else if (kind == "constant") {
    spec.kind = DisturbanceSpec::Kind::kConstant;
    spec.values = ParseNumbers(rest, what, text);
  } else if (kind == "ellipsoid") {
    if (colon == std::string::npos) {
      spec.kind = DisturbanceSpec::Kind::kEllipsoid;
    } else if (rest == "boundary") {
      spec.kind = DisturbanceSpec::Kind::kEllipsoidBoundary;
    } else {
      throw InputError(Usage(what, text));
    }
  } else if (kind == "noise") {
    spec.kind = DisturbanceSpec::Kind::kNoise;
    spec.values = ParseNumbers(rest, what, text);
    for (int j = 0; j < spec.values.size(); ++j) {
      if (spec.values[j] < 0) throw InputError(Usage(what, text) + "; amplitudes must be >= 0");
    }
  } else {
    throw InputError(Usage(what, text));
  }
  return spec;
}

DisturbanceSignal MakeDisturbance(const DisturbanceSpec& spec, int nw, const Eigen::MatrixXd& D,
                                  double duration, std::uint64_t seed) {
  const bool has_values =
      spec.kind == DisturbanceSpec::Kind::kConstant || spec.kind == DisturbanceSpec::Kind::kNoise;
  if (has_values && spec.values.size() != nw) {
    throw InputError("disturbance '" + spec.text + "' has " + std::to_string(spec.values.size()) +
                     " values; the robot has nw = " + std::to_string(nw) + " disturbance channels");
  }
  switch (spec.kind) {
    case DisturbanceSpec::Kind::kNone:
      return DisturbanceSignal::Zero(nw);
    case DisturbanceSpec::Kind::kConstant:
      return DisturbanceSignal::Constant(spec.values);
    case DisturbanceSpec::Kind::kEllipsoid:
    case DisturbanceSpec::Kind::kEllipsoidBoundary: {
      if (D.rows() != nw) {
        throw InputError("disturbance '" + spec.text + "' needs the solution's D (" +
                         std::to_string(nw) + " x " + std::to_string(nw) +
                         "); this solution has none (solve with robust.D)");
      }
      std::mt19937_64 rng(seed);
      return DisturbanceSignal::FromEllipsoid(
          D, &rng, spec.kind == DisturbanceSpec::Kind::kEllipsoidBoundary);
    }
    case DisturbanceSpec::Kind::kNoise:
      return DisturbanceSignal::BandLimitedNoise(spec.values, duration, seed);
  }
  return DisturbanceSignal::Zero(nw);
}

}  // namespace dirtrel
