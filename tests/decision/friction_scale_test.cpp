// The friction scale, the last step of the automatic friction model
// (SupportOptions::max_friction_scale), on the analytic case of a box on a
// ramp: with Coulomb friction mu, a box on a slope of angle theta stands exactly
// when mu >= tan(theta). With 64 pyramid edges the inscribed pyramid gives
// between mu cos(pi/64) = 0.9988 mu and mu in every direction, so the least
// scale s of 1.1, 1.2, ... that holds it is the least with s mu >= tan(theta).
#include <unpile/decision/decision.hpp>

#include "../common/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

constexpr double kMu = 0.5;

// A 0.4 m box on a static slab inclined by atan(slope) about x, both of friction kMu.
Scene boxOnRamp(double slope) {
  const Mat3 tilt = Eigen::AngleAxisd(std::atan(slope), Vec3::UnitX()).toRotationMatrix();
  const Vec3 up = tilt * Vec3::UnitZ();
  SceneObject ramp = test::box("ramp", {4, 4, 0.1}, -0.05 * up, true);
  SceneObject box = test::box("box", {0.4, 0.4, 0.4}, 0.2 * up);
  ramp.X_WO.linear() = box.X_WO.linear() = tilt;
  ramp.friction = box.friction = kMu;
  Scene scene;
  scene.objects = {ramp, box};
  return scene;
}

AnalysisOptions exactCone(double max_friction_scale = std::numbers::sqrt2) {
  AnalysisOptions options;
  options.support.threads = 1;
  options.support.statics.friction_cone_edges = 64;
  options.support.max_friction_scale = max_friction_scale;
  return options;
}

TEST(FrictionScale, ABoxThatTheStatedFrictionHoldsNeedsNoScale) {
  const SceneAnalysis a = analyzeScene(boxOnRamp(0.45), exactCone());
  EXPECT_TRUE(a.support.equilibrium);
  EXPECT_EQ(frictionModelName(a.support), "thesis");
  EXPECT_EQ(a.support.friction_scale, 1.0);
  EXPECT_TRUE(a.support.marginal.empty());
}

// tan(theta) = 0.62: 1.2 mu = 0.6 cannot hold it, 1.3 mu = 0.65 can.
TEST(FrictionScale, ABoxSeenAtRestOnASteeperRampGetsTheLeastScaleThatHoldsIt) {
  const SceneAnalysis a = analyzeScene(boxOnRamp(0.62), exactCone());
  EXPECT_TRUE(a.support.equilibrium);
  EXPECT_EQ(frictionModelName(a.support), "side_friction_scaled");
  EXPECT_TRUE(a.support.side_friction_automatic);
  EXPECT_DOUBLE_EQ(a.support.friction_scale, 1.3);
  EXPECT_TRUE(a.support.unstable.empty());
  // Held only by the scale: at rest, but barely.
  EXPECT_EQ(a.support.marginal_ids, std::vector<std::string>{"box"});
  ASSERT_EQ(a.decision.safest_ids, std::vector<std::string>{"box"});

  // Off, or bounded below what it needs: the box cannot stand, and nothing is safe.
  for (double max_scale : {1.0, 1.2}) {
    const SceneAnalysis off = analyzeScene(boxOnRamp(0.62), exactCone(max_scale));
    EXPECT_FALSE(off.support.equilibrium) << max_scale;
    EXPECT_EQ(frictionModelName(off.support), "side_friction") << max_scale;
    EXPECT_EQ(off.support.friction_scale, 1.0) << max_scale;
    EXPECT_EQ(off.support.unstable_ids, std::vector<std::string>{"box"}) << max_scale;
    EXPECT_TRUE(off.support.marginal.empty()) << "it does not rest: unstable, not marginal";
    EXPECT_TRUE(off.decision.safest.empty()) << max_scale;
  }
}

// tan(theta) = 0.75 > sqrt(2) mu = 0.707: no scale within the bound holds it.
TEST(FrictionScale, NoScaleBeyondTheBound) {
  const SceneAnalysis a = analyzeScene(boxOnRamp(0.75), exactCone());
  EXPECT_FALSE(a.support.equilibrium);
  EXPECT_EQ(frictionModelName(a.support), "side_friction");
  EXPECT_EQ(a.support.friction_scale, 1.0);
  EXPECT_EQ(a.support.unstable_ids, std::vector<std::string>{"box"});

  // The bound itself is the last step: tan(theta) = 0.705, which 1.4 mu = 0.7
  // cannot hold and sqrt(2) mu cos(pi/64) = 0.706 can.
  const SceneAnalysis at_bound = analyzeScene(boxOnRamp(0.705), exactCone());
  EXPECT_TRUE(at_bound.support.equilibrium);
  EXPECT_DOUBLE_EQ(at_bound.support.friction_scale, std::numbers::sqrt2);
}

}  // namespace
}  // namespace unpile
