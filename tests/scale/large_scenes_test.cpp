// Scenes at the limits of docs/format.md (issue 13): a floor of 10,000 boxes and
// a hull of 10^5 points, in a bounded time and memory. A program of its own,
// labelled "scale": the sanitized run leaves these out (ctest -LE scale), since
// sanitized they take minutes and every smaller scene runs their code.
#include <unpile/contacts/contacts.hpp>
#include <unpile/decision/decision.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <numbers>
#include <random>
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

// The hull of 10^5 points on a sphere: built in a bounded time (linear-time
// distinct axes), close to the sphere, with exact support points.
TEST(LargeScenes, HullOfAHundredThousandPoints) {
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
