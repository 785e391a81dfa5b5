// ParseNumber as a hand-written scanner over the grammar of parse_number.h:
//
//   number    := blanks (infinity | decimal | multiple) blanks
//   infinity  := [-+]? '.'? (inf | Inf | INF)
//   decimal   := [-+]? mantissa ([eE] [-+]? digit+)?
//   multiple  := '-'? space* (mantissa space* '*' space*)? 'pi' (space* '/' space* mantissa)?
//   mantissa  := digit+ ('.' digit*)? | '.' digit+
//
// One pass, no recursion and no backtracking, so the time is linear in the length of the text
// and the stack use is constant: a problem file may hold a scalar of a megabyte, on which
// std::regex's recursive matcher overflowed the stack.
#include "solver/io/parse_number.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace dirtrel {
namespace {

class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) {}

  bool AtEnd() const { return pos_ == text_.size(); }
  size_t pos() const { return pos_; }
  void Reset(size_t pos) { pos_ = pos; }

  // Consumes `c` if it is next.
  bool Take(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool TakeWord(const char* word) {
    size_t i = 0;
    while (word[i] != '\0' && pos_ + i < text_.size() && text_[pos_ + i] == word[i]) ++i;
    if (word[i] != '\0') return false;
    pos_ += i;
    return true;
  }
  // Consumes a run of digits; returns how many.
  size_t TakeDigits() {
    const size_t start = pos_;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return pos_ - start;
  }
  void TakeSpaces() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  // mantissa := digit+ ('.' digit*)? | '.' digit+
  bool TakeMantissa() {
    if (TakeDigits() > 0) {
      if (Take('.')) TakeDigits();
      return true;
    }
    const size_t start = pos_;
    if (Take('.') && TakeDigits() > 0) return true;
    Reset(start);
    return false;
  }

 private:
  const std::string& text_;
  size_t pos_ = 0;
};

// strtod of a text the scanner accepted; false if it overflows to infinity.
bool Convert(const std::string& text, double* out) {
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && std::isinf(value)) return false;
  *out = value;
  return true;
}

bool ParseInfinity(const std::string& text, double* out) {
  Scanner s(text);
  const bool negative = s.Take('-');
  if (!negative) s.Take('+');
  s.Take('.');
  if (!(s.TakeWord("inf") || s.TakeWord("Inf") || s.TakeWord("INF")) || !s.AtEnd()) return false;
  *out =
      negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  return true;
}

bool ParseDecimal(const std::string& text, double* out) {
  Scanner s(text);
  if (!s.Take('-')) s.Take('+');
  if (!s.TakeMantissa()) return false;
  if (s.Take('e') || s.Take('E')) {
    if (!s.Take('-')) s.Take('+');
    if (s.TakeDigits() == 0) return false;
  }
  return s.AtEnd() && Convert(text, out);
}

// [-][k*]pi[/k]. A factor or quotient that overflows is refused like 1e999.
bool ParseMultipleOfPi(const std::string& text, double* out) {
  Scanner s(text);
  const bool negative = s.Take('-');
  s.TakeSpaces();
  double factor = 1.0, divisor = 1.0;
  const size_t factor_start = s.pos();
  if (s.TakeMantissa()) {
    if (!Convert(text.substr(factor_start, s.pos() - factor_start), &factor)) return false;
    s.TakeSpaces();
    if (!s.Take('*')) return false;
    s.TakeSpaces();
  }
  if (!s.TakeWord("pi")) return false;
  const size_t after_pi = s.pos();
  s.TakeSpaces();
  if (s.Take('/')) {
    s.TakeSpaces();
    const size_t divisor_start = s.pos();
    if (!s.TakeMantissa()) return false;
    if (!Convert(text.substr(divisor_start, s.pos() - divisor_start), &divisor)) return false;
  } else {
    s.Reset(after_pi);
  }
  if (!s.AtEnd() || divisor == 0.0) return false;
  // factor = divisor = 1 gives M_PI exactly; powers of two stay exact.
  const double value = factor * M_PI / divisor;
  if (!std::isfinite(value)) return false;
  *out = negative ? -value : value;
  return true;
}

}  // namespace

bool ParseNumber(const std::string& raw, double* out) {
  const size_t begin = raw.find_first_not_of(" \t");
  const size_t end = raw.find_last_not_of(" \t");
  if (begin == std::string::npos) return false;
  const std::string text = raw.substr(begin, end - begin + 1);
  return ParseInfinity(text, out) || ParseDecimal(text, out) || ParseMultipleOfPi(text, out);
}

}  // namespace dirtrel
