#include "solver/io/solution_check.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "common/format_number.h"
#include "solver/error.h"
#include "solver/input_limits.h"

namespace dirtrel {
namespace {

std::string Num(double value) { return FormatNumber(value); }

class NumberChecker {
 public:
  explicit NumberChecker(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw InputError(source_ + ": field '" + field + "' " + message);
  }

  // Every entry of m finite and at most kMaxMagnitude. `where` is the field's location,
  // `names` the names of the columns (may be empty).
  void Check(const Eigen::MatrixXd& m, const std::string& field, const std::string& row_word,
             const std::vector<std::string>& names, int matrix_index = -1) const {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const double v = m(i, j);
        if (std::isfinite(v) && std::abs(v) <= kMaxMagnitude) continue;
        std::string where;
        if (matrix_index >= 0) {
          where = "knot " + std::to_string(matrix_index) + " entry (" + std::to_string(i) + "," +
                  std::to_string(j) + ")";
        } else {
          where = row_word + " " + std::to_string(i) + " entry " + std::to_string(j);
          if (j < static_cast<Eigen::Index>(names.size())) where += " (" + names[j] + ")";
        }
        Fail(field, where + " is " + (std::isnan(v) ? std::string("null or NaN") : Num(v)) +
                        "; every entry must be a finite number of magnitude at most " +
                        std::string(kMaxMagnitudeText) + "; the plan is damaged: solve again");
      }
    }
  }

 private:
  const std::string source_;
};

}  // namespace

void CheckSolutionNumbers(const Solution& s, const std::string& source, SolutionUse use) {
  const NumberChecker check(source);
  if (s.N < 2) check.Fail("N", "is " + std::to_string(s.N) + "; a plan has at least 2 knots");
  if (!(std::isfinite(s.h) && s.h > 0.0 && s.h * (s.N - 1) <= kMaxMagnitude)) {
    check.Fail("h", "is " + (std::isnan(s.h) ? std::string("null or NaN") : Num(s.h)) +
                        "; the time step must be a finite number > 0 with (N - 1) h at most " +
                        std::string(kMaxMagnitudeText) + " s; the plan is damaged: solve again");
  }
  check.Check(s.x, "x", "knot", s.state_names);
  check.Check(s.u, "u", "interval", s.input_names);
  if (use != SolutionUse::kSimulation) return;
  if (static_cast<int>(s.K.size()) != s.N - 1) {
    check.Fail("K", "has " + std::to_string(s.K.size()) + " gains, but N - 1 = " +
                        std::to_string(s.N - 1) + "; the plan is damaged: solve again");
  }
  for (size_t i = 0; i < s.K.size(); ++i) {
    check.Check(s.K[i], "K", "", {}, static_cast<int>(i));
  }
}

}  // namespace dirtrel
