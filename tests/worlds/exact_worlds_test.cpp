// Exact marginals and expected costs over consistent worlds (eqs. 5.19-5.22, 5.25)
// against brute force over all 2^(N(N-1)) worlds and hand computations.
#include <unpile/core/error.hpp>
#include <unpile/worlds/support_marginals.hpp>

#include <gtest/gtest.h>

#include "world_test_support.hpp"

namespace unpile {
namespace {

TEST(ExactWorlds, MarginalsEqualBruteForceOverAllWorlds) {
  for (int n = 2; n <= 4; ++n)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const SupportMatrix m = test::randomSupportMatrix(n, seed);
      const std::vector<double> brute = test::bruteForceMarginals(m);
      const WorldSummary exact = exactWorlds(m);
      EXPECT_EQ(exact.method, WorldMethod::kExact);
      EXPECT_EQ(exact.worlds, consistentWorldCount(n));
      EXPECT_TRUE(exact.standard_error.empty());
      for (int i = 0; i < n; ++i) {
        double ec = 0.0;
        for (int j = 0; j < n; ++j) {
          EXPECT_NEAR(exact.marginal[i * n + j], brute[i * n + j], 1e-12) << "N " << n << " pair " << i << j;
          ec += brute[i * n + j];
        }
        EXPECT_NEAR(exact.expected_cost[i], ec, 1e-12);
      }
    }
}

TEST(ExactWorlds, FiveObjectsEqualBruteForce) {
  const SupportMatrix m = test::randomSupportMatrix(5, 7);
  const std::vector<double> brute = test::bruteForceMarginals(m);
  const WorldSummary exact = exactWorlds(m);
  for (std::size_t k = 0; k < brute.size(); ++k) EXPECT_NEAR(exact.marginal[k], brute[k], 1e-12);
}

// Three to seven objects (up to 9,535,241 worlds) world by world, against
// the last two objects summed as sets. The tolerance is relative rounding: both
// add up to millions of positive terms in different orders.
TEST(ExactWorlds, ThreeToSevenObjectsEqualTheWorldByWorldSum) {
  for (int n = 3; n <= 7; ++n)
    for (bool certain_last_pair : {false, true}) {
      if (n == 7 && certain_last_pair) continue;  // 2 s each at 7
      SupportMatrix m = test::randomSupportMatrix(n, 40 + n);
      if (certain_last_pair) {  // the last two objects' pair factors are multiplied in apart
        m(n - 2, n - 1) = 1.0;
        m(n - 1, n - 2) = 0.0;
      }
      const std::vector<double> reference = test::worldByWorldMarginals(m);
      const WorldSummary exact = exactWorlds(m);
      EXPECT_EQ(exact.worlds, consistentWorldCount(n));
      for (std::size_t k = 0; k < reference.size(); ++k)
        EXPECT_NEAR(exact.marginal[k], reference[k], 1e-12) << "N " << n << " pair " << k;
    }
}

// Two objects: all four worlds are consistent, so the marginals are the inputs.
TEST(ExactWorlds, TwoObjectsKeepTheirProbabilities) {
  SupportMatrix m(2, 0.0);
  m(0, 1) = 0.3;
  m(1, 0) = 0.9;
  const WorldSummary s = exactWorlds(m);
  EXPECT_EQ(s.worlds, 4u);
  EXPECT_DOUBLE_EQ(s.marginal[1], 0.3);
  EXPECT_DOUBLE_EQ(s.marginal[2], 0.9);
  EXPECT_DOUBLE_EQ(s.expected_cost[0], 0.3);
  EXPECT_DOUBLE_EQ(s.expected_cost[1], 0.9);
}

// A certainly supports B; B supports C with 0.8, A supports C with 0.3; nothing
// else. Of the four worlds left, (BC, not AC) breaks transitivity, so the others
// (neither: 0.14, AC only: 0.06, both: 0.24) are scaled by 1 / 0.44:
// P(SUPP(A, C)) = 0.30 / 0.44 = 15/22, P(SUPP(B, C)) = 12/22,
// EC(A) = 1 + 15/22 = 37/22, EC(B) = 12/22, EC(C) = 0.
TEST(ExactWorlds, NormalisationByHand) {
  enum { A, B, C };
  SupportMatrix m(3, 0.0);
  m(A, B) = 1.0;
  m(B, C) = 0.8;
  m(A, C) = 0.3;
  const WorldSummary s = exactWorlds(m);
  EXPECT_NEAR(s.marginal[A * 3 + C], 15.0 / 22.0, 1e-15);
  EXPECT_NEAR(s.marginal[B * 3 + C], 12.0 / 22.0, 1e-15);
  EXPECT_NEAR(s.marginal[A * 3 + B], 1.0, 1e-15);
  EXPECT_NEAR(s.expected_cost[A], 37.0 / 22.0, 1e-15);
  EXPECT_NEAR(s.expected_cost[B], 12.0 / 22.0, 1e-15);
  EXPECT_NEAR(s.expected_cost[C], 0.0, 1e-15);
}

// Probabilities near 0 and 1 at N = 7: the product of 42 factors of 1e-8 would
// underflow unscaled; the likeliest world, consistent here, dominates.
TEST(ExactWorlds, ExtremeProbabilitiesDoNotUnderflow) {
  const int n = 7;
  SupportMatrix m(n, 1e-8);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) m(i, j) = 1.0 - 1e-8;  // a chain: i supports every j > i
  const WorldSummary s = exactWorlds(m);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(s.expected_cost[i], n - 1 - i, 1e-4);
}

TEST(ExactWorlds, ContradictoryCertaintiesAreBadInput) {
  SupportMatrix m(3, 0.0);
  m(0, 1) = 1.0;
  m(1, 2) = 1.0;  // 0 supports 1 supports 2, and certainly 0 does not support 2
  EXPECT_THROW(exactWorlds(m), InputError);
}

TEST(ExactWorlds, BadMatricesAreRefused) {
  SupportMatrix m(3, 0.5);
  m(0, 2) = 1.5;
  EXPECT_THROW(exactWorlds(m), InputError);
  m(0, 2) = std::nan("");
  EXPECT_THROW(exactWorlds(m), InputError);
  EXPECT_THROW(exactWorlds(SupportMatrix(kMaxExactObjects + 1, 0.5)), InputError);
  SupportMatrix wrong_size(3, 0.5);
  wrong_size.p.pop_back();
  EXPECT_THROW(exactWorlds(wrong_size), InputError);
}

}  // namespace
}  // namespace unpile
