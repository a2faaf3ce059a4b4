// The decision of §5.4: payoff matrix (Table 5.3), expected cost (eq. 5.25),
// least expected cost (eq. 5.24), ties, methods and the drop-lowest heuristic.
#include <unpile/core/error.hpp>
#include <unpile/worlds/expected_cost.hpp>

#include <gtest/gtest.h>

#include "world_test_support.hpp"

namespace unpile {
namespace {

// Two worlds: A certainly supports B, B supports A with 0.25. EC(A) = 1,
// EC(B) = 0.25: take B.
TEST(ExpectedCost, TwoWorldsByHand) {
  SupportMatrix m(2, 0.0);
  m(0, 1) = 1.0;
  m(1, 0) = 0.25;
  const PayoffMatrix payoff = payoffMatrix(m);
  int possible = 0;
  for (double p : payoff.probability) possible += p > 0.0;
  EXPECT_EQ(possible, 2);
  const std::vector<double> ec = expectedCosts(payoff);
  EXPECT_DOUBLE_EQ(ec[0], 1.0);
  EXPECT_DOUBLE_EQ(ec[1], 0.25);
  const RemovalDecision d = decideRemoval(m, {});
  EXPECT_EQ(d.method, DecisionMethod::kExact);
  EXPECT_EQ(d.choice, 1);
  EXPECT_DOUBLE_EQ(*d.expected_cost[1], 0.25);
}

// The hand computation of exact_worlds_test (37/22, 12/22, 0), from the payoff matrix.
TEST(ExpectedCost, PayoffMatrixByHand) {
  enum { A, B, C };
  SupportMatrix m(3, 0.0);
  m(A, B) = 1.0;
  m(B, C) = 0.8;
  m(A, C) = 0.3;
  const PayoffMatrix payoff = payoffMatrix(m);
  ASSERT_EQ(payoff.worlds.size(), 29u);
  double total = 0.0;
  for (std::size_t j = 0; j < payoff.worlds.size(); ++j) {
    total += payoff.probability[j];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(payoff.cost[j][k], payoff.worlds[j].cost(k));
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  const std::vector<double> ec = expectedCosts(payoff);
  EXPECT_NEAR(ec[A], 37.0 / 22.0, 1e-15);
  EXPECT_NEAR(ec[B], 12.0 / 22.0, 1e-15);
  EXPECT_NEAR(ec[C], 0.0, 1e-15);
  EXPECT_EQ(decideRemoval(m, {}).choice, C);
}

TEST(ExpectedCost, MarginalSumsEqualThePayoffMatrix) {
  const SupportMatrix m = test::randomSupportMatrix(5, 21);
  const std::vector<double> ec = expectedCosts(payoffMatrix(m));
  const WorldSummary s = exactWorlds(m);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s.expected_cost[k], ec[k], 1e-12);
}

TEST(ExpectedCost, TiesGoToTheHighestThenTheFirst) {
  const std::vector<double> ec = {0.5, 0.2, 0.2 + 1e-12, 0.7};
  EXPECT_EQ(leastExpectedCost(ec), 1);
  EXPECT_EQ(leastExpectedCost(ec, {0.0, 1.0, 2.0, 3.0}), 2);
  EXPECT_EQ(leastExpectedCost(ec, {0.0, 2.0, 2.0, 3.0}), 1);
  EXPECT_EQ(leastExpectedCost(ec, {}, {0, 3}), 0);
  EXPECT_EQ(leastExpectedCost({}), -1);
  // A clear difference is no tie, however high the other object.
  EXPECT_EQ(leastExpectedCost({0.2, 0.2 + 1e-6}, {0.0, 5.0}), 0);
}

TEST(ExpectedCost, AutoIsExactUpToEightThenSampled) {
  EXPECT_EQ(decideRemoval(test::randomSupportMatrix(kAutoExactObjects, 1), {}).method, DecisionMethod::kExact);
  RemovalOptions options;
  options.sampling.samples = 200;
  options.sampling.burn_in = 20;
  const RemovalDecision d = decideRemoval(test::randomSupportMatrix(kAutoExactObjects + 1, 1), {}, options);
  EXPECT_EQ(d.method, DecisionMethod::kSampled);
  for (const auto& se : d.standard_error) EXPECT_TRUE(se.has_value());
}

// Drop-lowest (end of §5.4): exact over the `keep` highest objects only; the
// others get no expected cost and are never chosen.
TEST(ExpectedCost, DropLowestKeepsTheHighest) {
  const int n = 10;
  const SupportMatrix m = test::randomSupportMatrix(n, 8);
  const std::vector<double> heights = {0.1, 0.9, 0.3, 0.8, 0.2, 0.7, 0.4, 0.6, 0.5, 0.0};
  RemovalOptions options;
  options.method = DecisionMethod::kDropLowest;
  options.keep = 4;
  const RemovalDecision d = decideRemoval(m, heights, options);
  EXPECT_EQ(d.considered, (std::vector<int>{1, 3, 5, 7}));
  const WorldSummary kept = exactWorlds(m.submatrix({1, 3, 5, 7}));
  for (int k = 0; k < n; ++k) {
    const auto at = std::find(d.considered.begin(), d.considered.end(), k);
    if (at == d.considered.end()) {
      EXPECT_FALSE(d.expected_cost[k].has_value());
    } else {
      EXPECT_DOUBLE_EQ(*d.expected_cost[k], kept.expected_cost[at - d.considered.begin()]);
    }
  }
  EXPECT_NE(std::find(d.considered.begin(), d.considered.end(), d.choice), d.considered.end());
  options.keep = kMaxExactObjects + 1;
  EXPECT_THROW(decideRemoval(m, heights, options), InputError);
  options.keep = 4;
  EXPECT_THROW(decideRemoval(m, {}, options), InputError);
}

TEST(ExpectedCost, NoObjectsNoChoice) {
  EXPECT_EQ(decideRemoval(SupportMatrix(0, 0.0), {}).choice, -1);
}

}  // namespace
}  // namespace unpile
