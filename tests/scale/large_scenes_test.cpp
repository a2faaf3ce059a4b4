// The largest scene of docs/format.md's limits (issue 13): a floor of 10,000
// boxes, in a bounded time and memory. A program of its own, labelled "scale":
// the sanitized run leaves it out (ctest -LE scale), since sanitized it alone
// takes 107 s and every smaller scene runs its code.
#include <unpile/decision/decision.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <string>
#include <vector>

namespace unpile {
namespace {

using test::box;

// 10,000 boxes (the largest pile generate makes) apart on one floor: one
// contact each, every one safe. Bounded time: each stands alone.
TEST(LargeScenes, TenThousandBoxesOnAFloor) {
  constexpr int kSide = 100;
  Scene scene;
  scene.objects.push_back(box("floor", {kSide * 0.5 + 1.0, kSide * 0.5 + 1.0, 0.1}, {0, 0, -0.05}, true));
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j)
      scene.objects.push_back(box("b" + std::to_string(i * kSide + j), {0.3, 0.3, 0.3},
                                  {0.5 * (i - kSide / 2), 0.5 * (j - kSide / 2), 0.15}));
  AnalysisOptions options;
  options.support.threads = 1;
  const SceneAnalysis a = analyzeScene(scene, options);
  EXPECT_EQ(a.contacts.size(), static_cast<size_t>(kSide * kSide));
  EXPECT_TRUE(a.support.equilibrium);
  EXPECT_EQ(a.decision.safest_ids.size(), static_cast<size_t>(kSide * kSide));
}

}  // namespace
}  // namespace unpile
