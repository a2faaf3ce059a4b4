// Inter-penetrating pairs name both objects by index and by id.
#include <unpile/scene/overlaps.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

namespace unpile {
namespace {

TEST(Overlaps, PairsNameTheirObjectsById) {
  Scene scene;
  scene.objects = {test::box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true),
                   test::box("low", {0.4, 0.4, 0.4}, {0, 0, 0.19}),      // 1 cm into the floor
                   test::box("high", {0.4, 0.4, 0.4}, {0.1, 0, 0.57}),   // 2 cm into "low"
                   test::box("apart", {0.4, 0.4, 0.4}, {1.5, 0, 0.2})};
  const std::vector<PairOverlap> overlaps = findOverlaps(scene);
  ASSERT_EQ(overlaps.size(), 2u);
  for (const PairOverlap& o : overlaps) {
    test::expectId(scene, o.a, o.a_id);
    test::expectId(scene, o.b, o.b_id);
  }
  EXPECT_EQ(overlaps[0].a_id + "-" + overlaps[0].b_id, "floor-low");
  EXPECT_EQ(overlaps[1].a_id + "-" + overlaps[1].b_id, "low-high");
  // With "low" lifted out of the floor (into "high"), one pair is left.
  const std::vector<PairOverlap> lifted =
      findOverlaps(scene, {Vec3::Zero(), Vec3(0, 0, 0.01), Vec3::Zero(), Vec3::Zero()});
  ASSERT_EQ(lifted.size(), 1u);
  test::expectId(scene, lifted[0].a, lifted[0].a_id);
  EXPECT_EQ(lifted[0].a_id + "-" + lifted[0].b_id, "low-high");
}

}  // namespace
}  // namespace unpile
