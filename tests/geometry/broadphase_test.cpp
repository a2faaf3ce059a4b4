// Sort-and-sweep broad phase against the all-pairs test it replaces.
#include <unpile/geometry/broadphase.hpp>

#include "../common/random.hpp"

#include <gtest/gtest.h>


namespace unpile {
namespace {

Aabb box(const Vec3& min, const Vec3& max) {
  Aabb b;
  b.min = min;
  b.max = max;
  return b;
}

// All pairs i < j whose boxes, each grown by `margin` on every side, intersect
// (touching counts), written out independently of Aabb::overlaps.
std::vector<std::pair<int, int>> bruteForce(const std::vector<Aabb>& boxes, double margin) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(boxes.size()); ++j) {
      bool overlap = true;
      for (int k = 0; k < 3; ++k) {
        const double lo_i = boxes[i].min[k] - margin, hi_i = boxes[i].max[k] + margin;
        const double lo_j = boxes[j].min[k] - margin, hi_j = boxes[j].max[k] + margin;
        if (hi_i < lo_j || hi_j < lo_i) overlap = false;
      }
      if (overlap) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

std::vector<Aabb> randomBoxes(test::Random& random, int n, const Vec3& spread, double max_size) {
  std::vector<Aabb> boxes;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(random.uniform(0, spread.x()), random.uniform(0, spread.y()), random.uniform(0, spread.z()));
    const Vec3 h(random.uniform(0.01, max_size), random.uniform(0.01, max_size), random.uniform(0.01, max_size));
    boxes.push_back(box(c - h, c + h));
  }
  return boxes;
}

TEST(BroadPhase, EmptyAndSingle) {
  EXPECT_TRUE(overlappingBoxPairs({}).empty());
  EXPECT_TRUE(overlappingBoxPairs({box({0, 0, 0}, {1, 1, 1})}).empty());
}

TEST(BroadPhase, TouchingAndIdenticalBoxesOverlap) {
  const std::vector<Aabb> boxes = {box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1}),  // share a face
                                   box({0, 0, 0}, {1, 1, 1}),                              // same as 0
                                   box({3, 0, 0}, {4, 1, 1})};                             // 1 m from box 1
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 2}, {1, 2}};
  EXPECT_EQ(overlappingBoxPairs(boxes), expected);
  EXPECT_EQ(bruteForce(boxes, 0.0), expected);
  // Grown by 0.5 m on each side, box 3 reaches box 1 (but not 0 or 2, 2 m away).
  const std::vector<std::pair<int, int>> grown = {{0, 1}, {0, 2}, {1, 2}, {1, 3}};
  EXPECT_EQ(overlappingBoxPairs(boxes, 0.5), grown);
  EXPECT_EQ(overlappingBoxPairs(boxes, 0.49), expected);
}

TEST(BroadPhase, OverlapOnTheSweepAxisAloneIsNotEnough) {
  // All boxes overlap in x (the axis of largest spread is y here) but only 0-1 in y and z.
  const std::vector<Aabb> boxes = {box({0, 0, 0}, {1, 1, 1}), box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}),
                                   box({0, 5, 0}, {1, 6, 1}), box({0, 0, 5}, {1, 1, 6}), box({0, 10, 0}, {1, 11, 1})};
  const std::vector<std::pair<int, int>> expected = {{0, 1}};
  EXPECT_EQ(overlappingBoxPairs(boxes), expected);
}

TEST(BroadPhase, RandomBoxesMatchAllPairs) {
  test::Random random(11);
  const Vec3 spreads[] = {{10, 10, 10}, {30, 3, 3}, {3, 30, 3}, {3, 3, 30}, {2, 2, 2}};
  int total_pairs = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial * 25;
    const std::vector<Aabb> boxes = randomBoxes(random, n, spreads[trial % 5], 0.6);
    for (const double margin : {0.0, 0.02, 0.3}) {
      const auto expected = bruteForce(boxes, margin);
      ASSERT_EQ(overlappingBoxPairs(boxes, margin), expected) << "trial " << trial << " margin " << margin;
      total_pairs += static_cast<int>(expected.size());
    }
  }
  EXPECT_GT(total_pairs, 10000);  // the comparison is not vacuous
}

TEST(BroadPhase, ThousandBoxesOnAGrid) {
  // Unit cubes on a 10 x 10 x 10 grid of pitch 1: face, edge and corner
  // neighbours all touch, exactly as brute force says; a margin of 0.1 adds
  // nothing (the next boxes out are 1 m away).
  std::vector<Aabb> boxes;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) boxes.push_back(box(Vec3(i, j, k), Vec3(i + 1, j + 1, k + 1)));
  const auto pairs = overlappingBoxPairs(boxes);
  EXPECT_EQ(pairs, bruteForce(boxes, 0.0));
  // Neighbour pairs in a 10^3 grid: (3 * 9*10*10) faces + (6 * 9*9*10) edges + (4 * 9*9*9) corners.
  EXPECT_EQ(pairs.size(), 2700u + 4860u + 2916u);
  EXPECT_EQ(overlappingBoxPairs(boxes, 0.1), pairs);
}

}  // namespace
}  // namespace unpile
