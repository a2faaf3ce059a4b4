// Simulated detection noise (thesis §4.3.1) and the pose error measures
// IPE, RPE and PER (eqs. 4.3-4.5).
#include <unpile/refine/perturb.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace unpile {
namespace {

SceneObject box(const std::string& id, const Vec3& centre, bool is_static = false) {
  SceneObject o;
  o.id = id;
  o.shape = Shape(ConvexPolyhedron::box(Vec3(0.5, 0.4, 0.3)));
  o.X_WO.translation() = centre;
  o.is_static = is_static;
  return o;
}

// Many movable unit-orientation boxes on a grid (they need not be apart) and two
// static ones.
Scene grid(int count) {
  Scene s;
  s.objects.push_back(box("floor", Vec3(0, 0, -1), true));
  for (int i = 0; i < count; ++i) s.objects.push_back(box(std::to_string(i), Vec3(i % 40, i / 40, 0.15)));
  s.objects.push_back(box("wall", Vec3(-5, 0, 0), true));
  return s;
}

bool samePoses(const Scene& a, const Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (size_t i = 0; i < a.objects.size(); ++i)
    if (a.objects[i].id != b.objects[i].id || !(a.objects[i].X_WO.matrix().array() == b.objects[i].X_WO.matrix().array()).all())
      return false;
  return true;
}

TEST(Perturb, SameSeedSameSceneOtherSeedOtherScene) {
  const Scene truth = stackedBoxPile({.boxes = 25, .seed = 3});
  const PerturbOptions options{.sigma_translation = 0.05, .sigma_rotation_deg = 5.0, .seed = 42};
  const Scene a = perturb(truth, options);
  const Scene b = perturb(truth, options);
  EXPECT_TRUE(samePoses(a, b));
  EXPECT_FALSE(samePoses(a, truth));
  PerturbOptions other = options;
  other.seed = 43;
  EXPECT_FALSE(samePoses(a, perturb(truth, other)));
}

TEST(Perturb, StaticObjectsAndEverythingButPosesAreUntouched) {
  const Scene truth = stackedBoxPile({.boxes = 25, .seed = 3});
  const Scene noisy = perturb(truth, {.seed = 9});
  ASSERT_EQ(noisy.objects.size(), truth.objects.size());
  for (size_t i = 0; i < truth.objects.size(); ++i) {
    const SceneObject &t = truth.objects[i], &n = noisy.objects[i];
    EXPECT_EQ(n.id, t.id);
    EXPECT_EQ(n.is_static, t.is_static);
    EXPECT_EQ(n.mass_min, t.mass_min);
    EXPECT_EQ(n.mass_max, t.mass_max);
    EXPECT_EQ(n.shape.volume(), t.shape.volume());
    if (t.is_static) {
      EXPECT_TRUE((n.X_WO.matrix().array() == t.X_WO.matrix().array()).all()) << t.id;
    } else {
      EXPECT_NE(n.X_WO.translation(), t.X_WO.translation()) << t.id;
      EXPECT_TRUE(n.X_WO.linear().isUnitary(1e-12)) << t.id;
      EXPECT_GT(n.X_WO.linear().determinant(), 0.0) << t.id;
    }
  }
}

TEST(Perturb, ZeroSigmaChangesNothing) {
  const Scene truth = stackedBoxPile({.boxes = 10, .seed = 3});
  const Scene noisy = perturb(truth, {.sigma_translation = 0.0, .sigma_rotation_deg = 0.0, .seed = 1});
  for (size_t i = 0; i < truth.objects.size(); ++i) {
    EXPECT_EQ(noisy.objects[i].X_WO.translation(), truth.objects[i].X_WO.translation());
    EXPECT_TRUE(noisy.objects[i].X_WO.linear().isApprox(truth.objects[i].X_WO.linear(), 1e-12));
  }
}

TEST(Perturb, NoiseStatisticsMatchSigma) {
  constexpr int kCount = 3000;
  const Scene truth = grid(kCount);
  const double sigma_t = 0.05, sigma_r = 5.0 * std::numbers::pi / 180.0;
  const Scene noisy = perturb(truth, {.sigma_translation = sigma_t, .sigma_rotation_deg = 5.0, .seed = 2016});
  Vec3 sum = Vec3::Zero(), sum_sq = Vec3::Zero();
  double angle_sq = 0.0;
  int n = 0;
  for (size_t i = 0; i < truth.objects.size(); ++i) {
    if (truth.objects[i].is_static) continue;
    const Vec3 d = noisy.objects[i].X_WO.translation() - truth.objects[i].X_WO.translation();
    sum += d;
    sum_sq += d.cwiseProduct(d);
    const Eigen::AngleAxisd rotation(Mat3(noisy.objects[i].X_WO.linear() * truth.objects[i].X_WO.linear().transpose()));
    angle_sq += rotation.angle() * rotation.angle();
    ++n;
  }
  ASSERT_EQ(n, kCount);
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / n;
    const double sd = std::sqrt(sum_sq[k] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 4.0 * sigma_t / std::sqrt(n)) << "axis " << k;
    EXPECT_NEAR(sd, sigma_t, 0.15 * sigma_t) << "axis " << k;
  }
  // Three independent small angles: the rotation angle squared has mean ~3 sigma^2.
  EXPECT_NEAR(std::sqrt(angle_sq / n / 3.0), sigma_r, 0.15 * sigma_r);
}

// ---------------------------------------------------------------------------
// Eqs. 4.3-4.5 by hand. Truth: B1 at the origin, B2 at (1, 0, 0), a static floor.
// Detected: B1 off by (0.3, 0.4, 0) -> 0.5, B2 off by (0, 0, 1) -> 1; IPE = 1.5.
// Refined: B1 off by (0, 0, 0.2) -> 0.2, B2 off by (0, 0.6, 0.8) -> 1; RPE = 1.2.
// PER = (1.5 - 1.2) / 1.5 * 100 = 20 %. The floor moved in `refined`, and an
// object missing from the truth, must both be ignored.
TEST(PoseError, HandComputedExample) {
  Scene truth, initial, refined;
  truth.objects = {box("floor", Vec3(0, 0, -1), true), box("B1", Vec3(0, 0, 0)), box("B2", Vec3(1, 0, 0))};
  initial.objects = {box("floor", Vec3(0, 0, -1), true), box("B1", Vec3(0.3, 0.4, 0)), box("B2", Vec3(1, 0, 1)),
                     box("ghost", Vec3(9, 9, 9))};
  refined.objects = {box("B2", Vec3(1, 0.6, 0.8)), box("floor", Vec3(0, 0, 5), true), box("B1", Vec3(0, 0, 0.2)),
                     box("ghost", Vec3(0, 0, 0))};
  const PoseError e = poseError(refined, truth, initial);
  EXPECT_NEAR(e.ipe, 1.5, 1e-12);
  EXPECT_NEAR(e.rpe, 1.2, 1e-12);
  EXPECT_NEAR(e.per, 20.0, 1e-9);

  // Refinement that makes things worse gives a negative PER; no error gives 0.
  const PoseError worse = poseError(initial, truth, refined);  // roles swapped: IPE 1.2, RPE 1.5
  EXPECT_NEAR(worse.per, (1.2 - 1.5) / 1.2 * 100.0, 1e-9);
  const PoseError none = poseError(truth, truth, truth);
  EXPECT_EQ(none.ipe, 0.0);
  EXPECT_EQ(none.rpe, 0.0);
  EXPECT_EQ(none.per, 0.0);
}

}  // namespace
}  // namespace unpile
