// The one random-number source: fixed by the standard's mt19937_64 and our own
// transforms, so its numbers are checked against the engine and against the
// distributions they should follow.
#include <unpile/core/random.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

namespace unpile {
namespace {

TEST(Random, SameSeedSameNumbersAndUniformRange) {
  Random a(7), b(7);
  double lo = 1, hi = 0;
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 0.01);
  EXPECT_GT(hi, 0.99);
  // the first output of mt19937_64 seeded with 7 is fixed by the standard
  EXPECT_EQ(Random(7).uniform(), static_cast<double>(std::mt19937_64(7)() >> 11) * 0x1.0p-53);
  EXPECT_EQ(Random(7).bits(), std::mt19937_64(7)());
  EXPECT_NEAR(Random(3).rotation().norm(), 1.0, 1e-15);
}

TEST(Random, GaussianIsBoxMullerOnTheEngine) {
  // The first value, from two raw outputs, by hand.
  std::mt19937_64 engine(11);
  const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  EXPECT_EQ(Random(11).gaussian(0.5), 0.5 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));

  Random random(2016);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  int beyond_two_sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = random.gaussian(3.0);
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    beyond_two_sigma += std::abs(x) > 6.0;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(sd, 3.0, 0.02);
  EXPECT_NEAR(static_cast<double>(beyond_two_sigma) / n, 0.0455, 0.002);  // P(|x| > 2 sigma)
}

TEST(Random, StreamsAreReproducibleAndDistinct) {
  std::set<double> firsts;
  for (std::uint64_t k = 0; k < 100; ++k) {
    Random a = Random::stream(5, k), b = Random::stream(5, k);
    EXPECT_EQ(a.uniform(), b.uniform());
    firsts.insert(Random::stream(5, k).uniform());
  }
  EXPECT_EQ(firsts.size(), 100u);
  EXPECT_NE(Random::stream(5, 0).uniform(), Random::stream(6, 0).uniform());
}

TEST(Random, IndexCoversTheRangeEvenly) {
  Random random(1);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[random.index(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace unpile
