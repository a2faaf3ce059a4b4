// The criteria of thesis §5.5.4 (eqs. 5.28-5.30) and the baseline DMs on cases
// computed by hand.
#include <unpile/evaluation/metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace unpile {
namespace {

TEST(AverageEntropy, IsTheMeanBinaryEntropyInBits) {
  EXPECT_DOUBLE_EQ(averageEntropy({0.5}), 1.0);
  EXPECT_EQ(averageEntropy({0.0, 1.0}), 0.0);
  // H(1/4) = 1/4 log2 4 + 3/4 log2 (4/3) = 2 - 3/4 log2 3; the mean with H(1/2) = 1.
  const double h_quarter = 2.0 - 0.75 * std::log2(3.0);
  EXPECT_NEAR(averageEntropy({0.25, 0.5}), (h_quarter + 1.0) / 2.0, 1e-15);
  EXPECT_NEAR(averageEntropy({0.75}), h_quarter, 1e-15);
  EXPECT_EQ(averageEntropy({}), 0.0);
}

TEST(BalancedErrorRate, IsTheMeanOfTheTwoLabelsErrorRates) {
  // Positives: 0.9 right, 0.2 wrong (1/2); negatives: 0.7 wrong, 0.1 right (1/2).
  EXPECT_DOUBLE_EQ(balancedErrorRate({0.9, 0.2, 0.7, 0.1}, {1, 1, 0, 0}), 0.5);
  // Positives all right; one negative of three wrong: (0 + 1/3) / 2.
  EXPECT_DOUBLE_EQ(balancedErrorRate({0.9, 0.8, 0.6, 0.1, 0.2}, {1, 1, 0, 0, 0}), 1.0 / 6.0);
  // p = 0.5 counts as predicting 1.
  EXPECT_DOUBLE_EQ(balancedErrorRate({0.5, 0.5}, {1, 0}), 0.5);
  // Only negatives: their error rate alone, not averaged with an empty label.
  EXPECT_DOUBLE_EQ(balancedErrorRate({0.6, 0.1}, {0, 0}), 0.5);
  EXPECT_EQ(balancedErrorRate({}, {}), 0.0);
}

TEST(SuccessRate, IsTheFractionPredictedRight) {
  EXPECT_DOUBLE_EQ(successRate({0.9, 0.8, 0.6, 0.1, 0.2}, {1, 1, 0, 0, 0}), 0.8);
  EXPECT_DOUBLE_EQ(successRate({0.4}, {1}), 0.0);
  EXPECT_EQ(successRate({}, {}), 0.0);
}

TEST(CostMeanSquaredError, IsEquation528) {
  // (2 - 0)^2, (0 - 0)^2, (3 - 1)^2 over three sets.
  EXPECT_DOUBLE_EQ(costMeanSquaredError({2, 0, 3}, {0, 0, 1}), 8.0 / 3.0);
  EXPECT_EQ(costMeanSquaredError({1, 1}, {1, 1}), 0.0);
  EXPECT_EQ(costMeanSquaredError({}, {}), 0.0);
}

TEST(HighestChoice, TakesTheHighestCentreOfMassAndTheFirstOfATie) {
  EXPECT_EQ(highestChoice({0.1, 0.5, 0.5, 0.2}), 1);
  EXPECT_EQ(highestChoice({0.3}), 0);
  EXPECT_EQ(highestChoice({-1.0, -2.0}), 0);
}

TEST(RandomChoice, DrawsEveryObjectAlikeAndRepeatsWithTheSeed) {
  Random random(3), again(3);
  int count[3] = {0, 0, 0};
  const int draws = 30000;
  for (int k = 0; k < draws; ++k) {
    const int c = randomChoice(3, random);
    ASSERT_GE(c, 0);
    ASSERT_LT(c, 3);
    ++count[c];
    EXPECT_EQ(randomChoice(3, again), c);
  }
  // Binomial(30000, 1/3): standard deviation about 82; 5 of them either side.
  for (int c : count) EXPECT_NEAR(c, draws / 3.0, 5 * 82.0);
}

}  // namespace
}  // namespace unpile
