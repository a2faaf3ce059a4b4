// The deterministic stacked piles used by tests and benchmarks: every object
// inside the container and none inter-penetrating, at any size that fits.
#include <unpile/scene/container.hpp>
#include <unpile/scene/overlaps.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace unpile {
namespace {

void expectInsideTheContainer(const Scene& scene) {
  constexpr double kSlack = 1e-9;
  for (const SceneObject& o : scene.objects) {
    if (o.is_static) continue;
    const Aabb box = o.aabb();
    EXPECT_GE(box.min.x(), -kSlack) << o.id;  // not past the door
    EXPECT_LE(box.max.x(), Iso20::kLength + kSlack) << o.id;
    EXPECT_GE(box.min.y(), -0.5 * Iso20::kWidth - kSlack) << o.id;
    EXPECT_LE(box.max.y(), 0.5 * Iso20::kWidth + kSlack) << o.id;
    EXPECT_GE(box.min.z(), -kSlack) << o.id;
    EXPECT_LE(box.max.z(), Iso20::kHeight + kSlack) << o.id;
  }
}

class LargePiles : public ::testing::TestWithParam<PileKind> {};

TEST_P(LargePiles, StayInsideTheContainerWithoutOverlaps) {
  for (int objects : {20, 50, 80, 100}) {
    const Scene scene = stackedBoxPile({.boxes = objects, .seed = 7, .kind = GetParam()});
    EXPECT_EQ(scene.movableCount(), objects);
    expectInsideTheContainer(scene);
    EXPECT_TRUE(findOverlaps(scene).empty()) << objects << " objects";
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, LargePiles,
                         ::testing::Values(PileKind::kBox, PileKind::kCylinder, PileKind::kBarrel, PileKind::kMix),
                         [](const auto& info) { return toString(info.param); });

TEST(StackedPile, MoreThanFitsUnderTheCeilingIsRefused) {
  EXPECT_THROW(stackedBoxPile({.boxes = 400}), std::invalid_argument);
}

TEST(StackedPile, SameSeedSamePile) {
  const Scene a = stackedBoxPile({.boxes = 60, .seed = 11}), b = stackedBoxPile({.boxes = 60, .seed = 11});
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i)
    EXPECT_EQ(a.objects[i].X_WO.matrix(), b.objects[i].X_WO.matrix()) << a.objects[i].id;
}

}  // namespace
}  // namespace unpile
