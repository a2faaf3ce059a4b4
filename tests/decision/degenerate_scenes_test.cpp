// Degenerate scenes (issue 13, docs/format.md "Limits"): slivers at the smallest
// size the reader allows, exactly touching edges and corners, identical objects
// at one pose, a coplanar stack of 50, a hull of 10^5 points. Each gives the
// answer its geometry implies. The 10,000-box floor is in tests/scale.
#include <unpile/contacts/contacts.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/io/limits.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace unpile {
namespace {

using test::box;

SceneObject floorSlab(double side = 4.0) { return box("floor", {side, side, 0.1}, {0, 0, -0.05}, true); }

SceneAnalysis analysed(const Scene& scene) {
  AnalysisOptions options;
  options.support.threads = 1;
  return analyzeScene(scene, options);
}

std::set<std::string> supportsOf(const SceneAnalysis& a, const std::string& id) {
  for (const ObjectDecision& o : a.decision.objects)
    if (o.id == id) return {o.supports_ids.begin(), o.supports_ids.end()};
  ADD_FAILURE() << "no object " << id;
  return {};
}

// A 1 µm sheet (the reader's smallest size) under a box: within the contact
// tolerance the box touches the floor as well as the sheet, so each of the two
// stands on the floor and neither supports the other. Three contacts, the
// gaps of the geometry, no LP that CLP could not solve.
TEST(DegenerateScenes, SliverOfTheSmallestSizeUnderABox) {
  Scene scene;
  scene.objects = {floorSlab(), box("sliver", {0.4, 0.4, kMinExtent}, {0, 0, 0.5 * kMinExtent}),
                   box("top", {0.3, 0.3, 0.3}, {0, 0, kMinExtent + 0.15})};
  const SceneAnalysis a = analysed(scene);
  std::map<std::pair<std::string, std::string>, double> gaps;
  for (const Contact& c : a.contacts) gaps[{c.a_id, c.b_id}] = c.gap;
  ASSERT_EQ(gaps.size(), 3u);
  EXPECT_NEAR(gaps.at({"sliver", "floor"}), 0.0, 1e-12);
  EXPECT_NEAR(gaps.at({"top", "floor"}), kMinExtent, 1e-12);
  EXPECT_NEAR(gaps.at({"sliver", "top"}), 0.0, 1e-12);
  EXPECT_TRUE(a.support.equilibrium);
  EXPECT_EQ(supportsOf(a, "sliver"), std::set<std::string>{});
  EXPECT_EQ(supportsOf(a, "top"), std::set<std::string>{});
  EXPECT_EQ(a.support.lps.failed, 0);
}

// Two boxes side by side whose vertical edges coincide exactly (diagonal
// neighbours): they touch along a segment and neither supports the other.
TEST(DegenerateScenes, BoxesTouchingAlongAnEdgeOnlyTouch) {
  Scene scene;
  scene.objects = {floorSlab(), box("a", {0.4, 0.4, 0.4}, {0, 0, 0.2}), box("b", {0.4, 0.4, 0.4}, {0.4, 0.4, 0.2})};
  const SceneAnalysis a = analysed(scene);
  int between = 0;
  for (const Contact& c : a.contacts)
    if (c.a_id != "floor" && c.b_id != "floor") {
      ++between;
      EXPECT_EQ(c.points.size(), 2u);
      EXPECT_NEAR(c.gap, 0.0, 1e-12);
    }
  EXPECT_EQ(between, 1);
  EXPECT_TRUE(a.support.equilibrium);
  EXPECT_EQ(supportsOf(a, "a"), std::set<std::string>{});
  EXPECT_EQ(supportsOf(a, "b"), std::set<std::string>{});
}

// A box whose lowest corner rests exactly on another's top corner: a touch at
// one vertex pair is none of the four contact types (thesis §5.2.1), so the
// upper box touches nothing, cannot be at rest, and the analysis says so.
TEST(DegenerateScenes, BoxOnACornerTouchesNothingAndCannotStand) {
  Scene scene;
  scene.objects = {floorSlab(), box("a", {0.4, 0.4, 0.4}, {0, 0, 0.2}), box("b", {0.4, 0.4, 0.4}, {0.4, 0.4, 0.6})};
  const SceneAnalysis a = analysed(scene);
  ASSERT_EQ(a.contacts.size(), 1u);
  EXPECT_EQ(a.contacts[0].a_id, "a");
  EXPECT_EQ(a.contacts[0].b_id, "floor");
  EXPECT_FALSE(a.support.equilibrium);
  EXPECT_EQ(a.support.unstable_ids, std::vector<std::string>{"b"});
}

// Two identical boxes at the same pose: fully inter-penetrating. The analysis
// answers (the overlap is the refinement's business) and names both.
TEST(DegenerateScenes, IdenticalObjectsAtOnePoseAreAnalysedWithoutFault) {
  Scene scene;
  scene.objects = {floorSlab(), box("a", {0.4, 0.4, 0.4}, {0, 0, 0.2}), box("twin", {0.4, 0.4, 0.4}, {0, 0, 0.2})};
  const SceneAnalysis a = analysed(scene);
  ASSERT_EQ(a.decision.objects.size(), 2u);
  EXPECT_EQ(a.decision.objects[0].id, "a");
  EXPECT_EQ(a.decision.objects[1].id, "twin");
  EXPECT_EQ(a.support.lps.failed, 0);
}

// 50 boxes stacked exactly, face on face: each supports every box above it.
TEST(DegenerateScenes, CoplanarStackOfFiftySupportsEverythingAbove) {
  constexpr int kBoxes = 50;
  Scene scene;
  scene.objects.push_back(floorSlab());
  for (int i = 0; i < kBoxes; ++i)
    scene.objects.push_back(box("s" + std::to_string(i), {0.4, 0.4, 0.1}, {0, 0, 0.05 + 0.1 * i}));
  const SceneAnalysis a = analysed(scene);
  EXPECT_TRUE(a.support.equilibrium);
  ASSERT_EQ(a.decision.objects.size(), static_cast<size_t>(kBoxes));
  for (int i = 0; i < kBoxes; ++i) EXPECT_EQ(a.decision.objects[i].cost, kBoxes - 1 - i) << i;
  EXPECT_EQ(a.decision.safest_ids, std::vector<std::string>{"s49"});
}

// The hull of 10^5 points on a sphere: built in a bounded time (linear-time
// distinct axes), close to the sphere, with exact support points.
TEST(DegenerateScenes, HullOfAHundredThousandPoints) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal;
  Vec3List points;
  for (int i = 0; i < 100000; ++i) points.push_back(Vec3(normal(random), normal(random), normal(random)).normalized());
  const ConvexPolyhedron hull = ConvexPolyhedron::hull(points);
  EXPECT_GT(hull.vertices().size(), 90000u);
  EXPECT_NEAR(hull.volume(), 4.0 / 3.0 * std::numbers::pi, 1e-3);
  EXPECT_EQ(static_cast<long>(hull.vertices().size()) - static_cast<long>(hull.edges().size()) +
                static_cast<long>(hull.faces().size()), 2);
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0.3, -0.5, 0.8), Vec3(-1, -1, -1)}) {
    double best = -1e300;
    for (const Vec3& p : hull.vertices()) best = std::max(best, d.dot(p));
    EXPECT_EQ(d.dot(hull.vertices()[hull.support(d)]), best);
  }
}

}  // namespace
}  // namespace unpile
