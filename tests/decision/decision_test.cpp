// Costs and safest objects in the CSO case (thesis §5.4, eq. 5.23 with one
// possible world): the cost of removing an object is the number it supports.
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace unpile {
namespace {

using Ids = std::vector<std::string>;

Ids ids(const Scene& scene, std::vector<int> objects) {
  Ids s;
  for (int i : objects) s.push_back(scene.objects[i].id);
  std::sort(s.begin(), s.end());
  return s;
}

std::map<std::string, int> costs(const Scene& scene, const Decision& d) {
  std::map<std::string, int> m;
  for (const ObjectDecision& o : d.objects) m[scene.objects[o.object].id] = o.cost;
  return m;
}

// Stack A < B < C: A supports B and C, B supports C, C nothing. Costs 2, 1, 0;
// C alone is safe and safest; objects come in scene order, the floor is not one.
TEST(Decision, StackCostsCountSupportedObjects) {
  const SceneDocument doc = readScene(test::analysisDataPath("stack3.json"));
  const SceneAnalysis a = analyzeScene(doc.scene);
  const Decision& d = a.decision;
  ASSERT_EQ(d.objects.size(), 3u);
  for (size_t k = 0; k + 1 < d.objects.size(); ++k) EXPECT_LT(d.objects[k].object, d.objects[k + 1].object);
  const std::map<std::string, int> want = {{"A", 2}, {"B", 1}, {"C", 0}};
  EXPECT_EQ(costs(doc.scene, d), want);
  for (const ObjectDecision& o : d.objects) {
    EXPECT_EQ(o.cost, static_cast<int>(o.supports.size()));
    EXPECT_EQ(o.safe(), o.cost == 0);
    EXPECT_EQ(o.supports, a.support.supports[o.object]);
  }
  EXPECT_EQ(ids(doc.scene, d.safest), Ids{"C"});
  EXPECT_EQ(a.contacts.size(), 3u);
  EXPECT_TRUE(a.support.equilibrium);
}

// Figure 5.4 (c) bridge: plank 0, left 1 (the plank), middle 0, right 0. Safest:
// every cost-0 object, the plank and the two redundant pillars.
TEST(Decision, BridgeSafestAreAllObjectsOfLeastCost) {
  const SceneDocument doc = readScene(test::analysisDataPath("bridge_three_pillars.json"));
  const Decision d = analyzeScene(doc.scene).decision;
  const std::map<std::string, int> want = {{"plank", 0}, {"left", 1}, {"middle", 0}, {"right", 0}};
  EXPECT_EQ(costs(doc.scene, d), want);
  EXPECT_EQ(ids(doc.scene, d.safest), (Ids{"middle", "plank", "right"}));
}

// Figure 2.5: the topmost A supports B, B supports nothing: B (cost 0) is the
// safest, not the topmost A (cost 1).
TEST(Decision, TopmostIsNotSafestWhenItSupportsALowerObject) {
  const SceneDocument doc = readScene(test::analysisDataPath("lean_on_taller.json"));
  const Decision d = analyzeScene(doc.scene).decision;
  const std::map<std::string, int> want = {{"A", 1}, {"B", 0}};
  EXPECT_EQ(costs(doc.scene, d), want);
  EXPECT_EQ(ids(doc.scene, d.safest), Ids{"B"});
}

// Tent: each slab supports the other, both cost 1; least cost is 1, so both are
// "safest" and neither is safe.
TEST(Decision, TentHasNoSafeObject) {
  const SceneDocument doc = readScene(test::analysisDataPath("tent.json"));
  const Decision d = analyzeScene(doc.scene).decision;
  const std::map<std::string, int> want = {{"P", 1}, {"Q", 1}};
  EXPECT_EQ(costs(doc.scene, d), want);
  EXPECT_EQ(ids(doc.scene, d.safest), (Ids{"P", "Q"}));
  for (const ObjectDecision& o : d.objects) EXPECT_FALSE(o.safe());
}

// decide() only counts: a hand-made report gives the costs it implies.
TEST(Decision, DecideCountsTheReportsSupports) {
  const SceneDocument doc = readScene(test::analysisDataPath("stack3.json"));  // floor, A, B, C
  SupportReport report;
  report.supports = {{1, 2, 3}, {3}, {}, {1, 2}};
  const Decision d = decide(doc.scene, report);
  const std::map<std::string, int> want = {{"A", 1}, {"B", 0}, {"C", 2}};
  EXPECT_EQ(costs(doc.scene, d), want);
  EXPECT_EQ(ids(doc.scene, d.safest), Ids{"B"});
}

// Local analysis options reach the support analysis: on staircase_prop.json the
// prop D supports B and C under the cascade, nothing under Algorithm 5.2.
TEST(Decision, AnalysisOptionsSelectTheSupportAnalysis) {
  const SceneDocument doc = readScene(test::analysisDataPath("staircase_prop.json"));
  AnalysisOptions local;
  local.support.analysis = SupportAnalysis::kLocal;
  EXPECT_EQ(costs(doc.scene, analyzeScene(doc.scene).decision).at("D"), 2);
  EXPECT_EQ(costs(doc.scene, analyzeScene(doc.scene, local).decision).at("D"), 0);
}

// Each object's decision and the safest list name their objects by id.
TEST(Decision, NamesItsObjectsById) {
  size_t objects = 0, supports = 0, safest = 0;
  for (const SceneDocument& doc : test::analysisScenes()) {
    const Decision d = analyzeScene(doc.scene).decision;
    for (const ObjectDecision& o : d.objects) {
      test::expectId(doc.scene, o.object, o.id);
      test::expectIds(doc.scene, o.supports, o.supports_ids);
      EXPECT_FALSE(o.verified_moved_ids) << "nothing was simulated";
      supports += o.supports.size();
    }
    objects += d.objects.size();
    test::expectIds(doc.scene, d.safest, d.safest_ids);
    safest += d.safest.size();
  }
  EXPECT_GT(objects, 20u);
  EXPECT_GT(supports, 10u);
  EXPECT_GT(safest, 5u);
}

}  // namespace
}  // namespace unpile
