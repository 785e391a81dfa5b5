// ParseNumber (solver/io/parse_number.h): the one number syntax of problem files and flags.
#include "solver/io/parse_number.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace dirtrel {
namespace {

double Parsed(const std::string& text) {
  double value = -12345.0;
  EXPECT_TRUE(ParseNumber(text, &value)) << text;
  return value;
}

TEST(ParseNumberTest, DecimalsInfinitiesAndMultiplesOfPi) {
  EXPECT_EQ(Parsed("1.5"), 1.5);
  EXPECT_EQ(Parsed("-2e-3"), -2e-3);
  EXPECT_EQ(Parsed("+4"), 4.0);
  EXPECT_EQ(Parsed(".5"), 0.5);
  EXPECT_EQ(Parsed(" 3 "), 3.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Parsed(".inf"), inf);
  EXPECT_EQ(Parsed("-.inf"), -inf);
  EXPECT_EQ(Parsed("inf"), inf);
  EXPECT_EQ(Parsed("-inf"), -inf);
  EXPECT_EQ(Parsed("pi"), M_PI);
  EXPECT_EQ(Parsed("-pi/2"), -M_PI / 2);
  EXPECT_EQ(Parsed("2*pi"), 2 * M_PI);
  EXPECT_EQ(Parsed("1e-320"), 1e-320);  // subnormal, still a number
}

TEST(ParseNumberTest, RefusesEverythingElseAndLeavesTheOutputAlone) {
  for (const std::string bad : {"", " ", "nan", ".nan", "0x10", "1.5.2", "e5", "1e999", "pie",
                                "pi/0", "pi*2", "1,5", "m=1"}) {
    double value = 7.0;
    EXPECT_FALSE(ParseNumber(bad, &value)) << bad;
    EXPECT_EQ(value, 7.0) << bad;
  }
}

// A problem file may hold a scalar as long as the file (1 MiB). std::regex's recursive matcher
// overflowed the stack (SIGSEGV) from about 1e5 digits on; the scanner takes them in one pass.
TEST(ParseNumberTest, ScalarsAsLongAsAProblemFile) {
  const std::string digits(1 << 20, '1');
  double value = 0.0;
  EXPECT_FALSE(ParseNumber(digits, &value));  // 1.1e1048575 overflows
  const std::string zeros = "0." + std::string(1 << 20, '0') + "5";
  ASSERT_TRUE(ParseNumber(zeros, &value));
  EXPECT_EQ(value, 0.0);  // 5e-1048577 underflows to 0, a number like 1e-999
  EXPECT_FALSE(ParseNumber(std::string(1 << 20, '.'), &value));
  EXPECT_FALSE(ParseNumber(digits + "*pi", &value));  // the factor overflows
  ASSERT_TRUE(ParseNumber("2" + std::string(1 << 20, ' ') + "*pi", &value));
  EXPECT_EQ(value, 2 * M_PI);
}

}  // namespace
}  // namespace dirtrel
