// Settling after refinement (settle.cpp): grounded objects come down onto what is
// below them; objects with no static object below within reach, alone or in a
// cluster resting on each other, stay where they are and are named.
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/refine.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <string>
#include <vector>

namespace unpile {
namespace {

using test::box;

RefineResult settled(const Scene& scene) {
  RefineOptions options;
  options.settle = true;
  return refine(scene, options);
}

// A static 4 m slab whose top is z = 0.
SceneObject floorSlab() { return box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true); }

// Bottom face height of object `i` after the refinement's translations.
double bottom(const Scene& scene, const RefineResult& r, int i) {
  return applyTranslations(scene, r.translations).objects[i].aabb().min.z();
}

TEST(Settle, FloorlessDetectedPileStaysWhereItIsAndIsNamed) {
  // 7 boxes in three rows between two side walls under a plate, y up: no floor.
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/refine/floorless_yup.json");
  const RefineResult r = settled(doc.scene);
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.settle_complete);
  for (size_t i = 0; i < r.translations.size(); ++i) EXPECT_EQ(r.translations[i], Vec3::Zero()) << i;
  EXPECT_EQ(r.unsupported_ids, (std::vector<std::string>{"box1", "box2", "box3", "box4", "box5", "box6", "box7"}));
  ASSERT_EQ(r.unsupported.size(), r.unsupported_ids.size());
  for (size_t k = 0; k < r.unsupported.size(); ++k)
    EXPECT_EQ(doc.scene.objects[r.unsupported[k]].id, r.unsupported_ids[k]);
}

TEST(Settle, GroundedStackComesDownWhileAFarBoxStays) {
  Scene scene;
  scene.objects = {floorSlab(),
                   box("low", {0.4, 0.4, 0.4}, {0, 0, 0.3}),       // 0.1 m above the floor
                   box("on_low", {0.4, 0.4, 0.4}, {0, 0, 0.75}),   // 0.05 m above "low"
                   box("high", {0.4, 0.4, 0.4}, {1.5, 0, 3.0})};   // 2.8 m above the floor
  const RefineResult r = settled(scene);
  EXPECT_TRUE(r.settle_complete);
  EXPECT_NEAR(bottom(scene, r, 1), 0.0, 1e-6);
  EXPECT_NEAR(bottom(scene, r, 2), 0.4, 1e-6);
  EXPECT_EQ(r.translations[3], Vec3::Zero());
  EXPECT_EQ(r.unsupported_ids, std::vector<std::string>{"high"});
}

TEST(Settle, ReachIsTheGapBelowWithinWhichAnObjectSettles) {
  for (double gap : {0.9 * kSettleReach, 1.1 * kSettleReach}) {
    Scene scene;
    scene.objects = {floorSlab(), box("b", {0.4, 0.4, 0.4}, {0, 0, 0.2 + gap})};
    const RefineResult r = settled(scene);
    const bool within = gap < kSettleReach;
    EXPECT_NEAR(bottom(scene, r, 1), within ? 0.0 : gap, 1e-6) << gap;
    EXPECT_EQ(r.unsupported_ids.empty(), within) << gap;
  }
}

TEST(Settle, ClusterOnAnotherFloatingClusterStaysEvenUnderAStaticPlate) {
  Scene scene;
  scene.objects = {box("plate", {2, 2, 0.1}, {0, 0, 2.0}, true),
                   box("a", {0.4, 0.4, 0.4}, {0, 0, 0.2}),
                   box("b", {0.4, 0.4, 0.4}, {0, 0, 0.61})};
  const RefineResult r = settled(scene);
  EXPECT_EQ(r.translations[1], Vec3::Zero());
  EXPECT_EQ(r.translations[2], Vec3::Zero());
  EXPECT_EQ(r.unsupported_ids, (std::vector<std::string>{"a", "b"}));
}

TEST(Settle, WithoutSettlingNothingIsReportedUnsupported) {
  Scene scene;
  scene.objects = {floorSlab(), box("high", {0.4, 0.4, 0.4}, {0, 0, 3.0})};
  const RefineResult r = refine(scene);
  EXPECT_EQ(r.settle_lps, 0);
  EXPECT_TRUE(r.unsupported.empty());
}

}  // namespace
}  // namespace unpile
