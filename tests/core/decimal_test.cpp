// The shortest round-trip decimal: read back with strtod (not from_chars, which
// shares its library with to_chars) it gives the same bits, and no decimal of
// fewer significant digits (printf's %.Ng, also independent) reads back to them.
#include <unpile/core/decimal.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace unpile {
namespace {

double readBack(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  return x;
}

// Significant digits of a decimal such as "-1.25e-07" or "0.0012": its mantissa's
// digits without leading and trailing zeros.
int significantDigits(const std::string& text) {
  std::string digits;
  for (char c : text.substr(0, text.find('e')))
    if (c >= '0' && c <= '9') digits += c;
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  return static_cast<int>(digits.find_last_not_of('0') - first + 1);
}

// The fewest significant digits with which %.Ng reads back to x.
int fewestDigits(double x) {
  for (int n = 1; n < 17; ++n) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", n, x);
    if (std::bit_cast<std::uint64_t>(std::strtod(buffer, nullptr)) == std::bit_cast<std::uint64_t>(x)) return n;
  }
  return 17;
}

void expectShortestRoundTrip(double x) {
  const std::string text = shortestDecimal(x);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(readBack(text)), std::bit_cast<std::uint64_t>(x)) << text;
  const int fewest = fewestDigits(x);
  if (text.find_first_of(".e") == std::string::npos) {
    // A whole number written out in full (all its digits, as std::to_chars does in
    // fixed form): only when that is no longer than the fewest digits in e-form.
    char scientific[40];
    std::snprintf(scientific, sizeof scientific, "%.*e", fewest - 1, x);
    EXPECT_LE(text.size(), std::string(scientific).size()) << text << " against " << scientific;
  } else {
    EXPECT_EQ(significantDigits(text), fewest) << text;
  }
}

TEST(ShortestDecimal, ReadsBackToTheSameBitsWithTheFewestDigits) {
  constexpr double kMin = std::numeric_limits<double>::min();
  const std::vector<double> values = {0.0, -0.0, 0.1, 0.2, 0.3, 1.0 / 3.0, -2.5, 1e300, -1e300, 1e-300, 123456789.0,
                                      1e22, 1e23, 5e-324, -5e-324, 2.2250738585072009e-308, kMin, kMin / 3,
                                      std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::epsilon(), 0.1 + 0.2};
  for (double x : values) expectShortestRoundTrip(x);
  // Bit patterns drawn at random: every exponent, subnormals among them.
  std::mt19937_64 bits(20161216);
  for (int k = 0; k < 20000; ++k) {
    const double x = std::bit_cast<double>(bits());
    if (std::isfinite(x)) expectShortestRoundTrip(x);
  }
}

TEST(ShortestDecimal, WritesTheUsualForms) {
  EXPECT_EQ(shortestDecimal(0.1), "0.1");
  EXPECT_EQ(shortestDecimal(0.0), "0");
  EXPECT_EQ(shortestDecimal(-0.0), "-0");  // the sign survives
  EXPECT_TRUE(std::signbit(readBack(shortestDecimal(-0.0))));
  EXPECT_EQ(shortestDecimal(1e300), "1e+300");
  EXPECT_EQ(shortestDecimal(5e-324), "5e-324");
  EXPECT_EQ(shortestDecimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortestDecimal(-2.2250738585072014e-308), "-2.2250738585072014e-308");
}

}  // namespace
}  // namespace unpile
