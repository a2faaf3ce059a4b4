// Removals checked by simulation: the K best candidates are simulated, what
// moved is recorded, and an object whose removal moved something is not safe.
#include <unpile/simulation/verify.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <string>
#include <vector>

namespace unpile {
namespace {

// floor, then A, B, C stacked (indices 1, 2, 3): only C is free.
Scene threeBoxStack() {
  Scene s;
  s.objects = {test::box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), test::box("A", {0.4, 0.4, 0.4}, {0, 0, 0.2}),
               test::box("B", {0.4, 0.4, 0.4}, {0, 0, 0.6}), test::box("C", {0.4, 0.4, 0.4}, {0, 0, 1.0})};
  for (SceneObject& o : s.objects) o.friction = 0.6;
  return s;
}

const ObjectDecision& decisionOf(const SceneAnalysis& a, int object) {
  for (const ObjectDecision& o : a.decision.objects)
    if (o.object == object) return o;
  throw std::runtime_error("no decision");
}

// The analysis is right here: C moves nothing, B moves C. Both simulated
// (K = 2: C, cost 0, then B, cost 1); A, the third, is not.
TEST(Verify, SimulatesTheBestCandidatesAndRecordsWhatMoved) {
  const Scene s = threeBoxStack();
  SceneAnalysis a = analyzeScene(s);
  ASSERT_EQ(a.decision.safest, std::vector<int>{3});
  const std::vector<int> simulated = verifyRemovals(s, a, {2, {}});
  EXPECT_EQ(simulated, (std::vector<int>{3, 2}));
  EXPECT_EQ(decisionOf(a, 3).verified_moved, std::vector<int>{});
  EXPECT_EQ(decisionOf(a, 2).verified_moved, std::vector<int>{3});
  EXPECT_EQ(decisionOf(a, 2).verified_moved_ids, std::vector<std::string>{"C"});
  EXPECT_EQ(decisionOf(a, 3).verified_moved_ids, std::vector<std::string>{});
  EXPECT_FALSE(decisionOf(a, 1).verified_moved.has_value());
  EXPECT_FALSE(decisionOf(a, 1).verified_moved_ids.has_value());
  EXPECT_TRUE(decisionOf(a, 3).safe());
  EXPECT_EQ(a.decision.safest, std::vector<int>{3});
  EXPECT_EQ(a.decision.safest_ids, std::vector<std::string>{"C"});
}

// Where the static answer is wrong (here made so by hand: B said to support
// nothing), the simulation overrules it: B is not safe, and not among the safest.
TEST(Verify, AMovingRemovalIsNotSafe) {
  const Scene s = threeBoxStack();
  SceneAnalysis a = analyzeScene(s);
  for (ObjectDecision& o : a.decision.objects)
    if (o.object == 2) {
      o.supports.clear();
      o.cost = 0;
    }
  a.decision.rankSafest();
  ASSERT_EQ(a.decision.safest, (std::vector<int>{2, 3}));
  ASSERT_EQ(a.decision.safest_ids, (std::vector<std::string>{"B", "C"}));
  verifyRemovals(s, a, {3, {}});
  EXPECT_FALSE(decisionOf(a, 2).safe());
  EXPECT_EQ(a.decision.safest, std::vector<int>{3});
  EXPECT_EQ(a.decision.safest_ids, std::vector<std::string>{"C"});
}

}  // namespace
}  // namespace unpile
