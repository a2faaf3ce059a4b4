// The MCMC estimate of expected costs against the exact sums (N = 5..7), its
// stated error, and its determinism.
#include <unpile/core/error.hpp>
#include <unpile/worlds/support_marginals.hpp>

#include <gtest/gtest.h>

#include "world_test_support.hpp"

#include <cmath>

namespace unpile {
namespace {

// Each expected cost within four of its standard errors of the exact value (a
// miss of a correct sampler is then a 1-in-15000 event per object, and the seeds
// are fixed); the errors themselves below `largest_error`, so that this says
// something, and the marginals within `marginal_tolerance`.
void expectWithinStatedError(const SupportMatrix& m, const SamplingOptions& options, double largest_error = 0.05,
                             double marginal_tolerance = 0.03) {
  const WorldSummary exact = exactWorlds(m);
  const WorldSummary sampled = sampleWorlds(m, options);
  EXPECT_EQ(sampled.method, WorldMethod::kSampled);
  EXPECT_EQ(sampled.worlds, options.samples);
  ASSERT_EQ(sampled.standard_error.size(), static_cast<std::size_t>(m.n));
  for (int i = 0; i < m.n; ++i) {
    EXPECT_GT(sampled.standard_error[i], 0.0);
    EXPECT_LT(sampled.standard_error[i], largest_error) << "object " << i;
    EXPECT_NEAR(sampled.expected_cost[i], exact.expected_cost[i], 4.0 * sampled.standard_error[i])
        << "N " << m.n << ", object " << i << ": exact " << exact.expected_cost[i];
  }
  for (std::size_t k = 0; k < exact.marginal.size(); ++k) EXPECT_NEAR(sampled.marginal[k], exact.marginal[k], marginal_tolerance);
}

TEST(WorldSampler, AgreesWithExactSumsForFiveToSevenObjects) {
  SamplingOptions options;
  options.samples = 20000;
  for (int n = 5; n <= 7; ++n) {
    options.seed = 100 + n;
    expectWithinStatedError(test::randomSupportMatrix(n, n), options);
  }
}

// Likely support everywhere: the likeliest worlds have classes of objects that
// all support each other, which single pair flips could never reach or leave.
TEST(WorldSampler, ReachesClassesOfMutualSupport) {
  SupportMatrix m(5, 0.9);
  SamplingOptions options;
  options.seed = 3;
  expectWithinStatedError(m, options);
}

// Near-certain probabilities (0.002 to 0.998) leave likely worlds apart behind
// unlikely ones, so the chain mixes slower: its stated error must say so and still
// cover the miss.
TEST(WorldSampler, StatedErrorCoversSharpProbabilities) {
  SupportMatrix m = test::randomSupportMatrix(6, 11);
  for (double& p : m.p) p = p < 0.5 ? p * 0.1 : 1.0 - (1.0 - p) * 0.1;
  SamplingOptions options;
  options.seed = 5;
  expectWithinStatedError(m, options, 0.5, 0.1);
}

TEST(WorldSampler, SameSeedSameBits) {
  const SupportMatrix m = test::randomSupportMatrix(12, 4);
  SamplingOptions options;
  options.samples = 500;
  options.burn_in = 50;
  options.seed = 9;
  const WorldSummary a = sampleWorlds(m, options), b = sampleWorlds(m, options);
  EXPECT_EQ(a.expected_cost, b.expected_cost);
  EXPECT_EQ(a.standard_error, b.standard_error);
  EXPECT_EQ(a.marginal, b.marginal);
  options.seed = 10;
  EXPECT_NE(sampleWorlds(m, options).expected_cost, a.expected_cost);
}

// 0.99 that i supports each j > i, 0 the other way: the likeliest world by far is
// the chain 0 -> 1 -> ... -> 19 with every transitive pair, where removing i costs
// 19 - i; a world without one pair (i, j) must also lack i -> k -> j, so apart from
// neighbours (i, i + 1) pairs are missing only in far less likely worlds.
TEST(WorldSampler, FindsTheLikelyChainOfTwentyObjects) {
  const int n = 20;
  SupportMatrix m(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) m(i, j) = 0.99;
  SamplingOptions options;
  options.samples = 2000;
  options.burn_in = 500;
  const WorldSummary s = sampleWorlds(m, options);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(s.expected_cost[i], n - 1 - i, 0.1) << i;
}

TEST(WorldSampler, BadOptionsAreRefused) {
  SamplingOptions options;
  options.samples = 5;
  EXPECT_THROW(sampleWorlds(SupportMatrix(4, 0.5), options), InputError);
  EXPECT_THROW(sampleWorlds(SupportMatrix(kMaxWorldObjects + 1, 0.5)), InputError);
}

}  // namespace
}  // namespace unpile
