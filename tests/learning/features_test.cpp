// Pair features (thesis eq. 5.10-5.17) on a box standing on a box, with a
// two-point cloud whose DBAF is computed here term by term.
#include <unpile/learning/features.hpp>

#include "../common/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace unpile {
namespace {

using test::box;

// One Gaussian term of eq. 5.10 for a point at squared distance r2.
double term(double r2, double sigma) {
  return std::exp(-r2 / (2 * sigma * sigma)) / std::pow(2 * std::numbers::pi * sigma * sigma, 1.5);
}

TEST(Dbaf, IsTheMeanGaussianDensityOfTheCloud) {
  const double sigma = 0.2;
  const Vec3List cloud = {Vec3(0, 0, 0), Vec3(0.3, 0, 0), Vec3(0, 0.1, 0.2)};
  const Vec3 cp(0.1, 0, 0);
  const double expected = (term(0.01, sigma) + term(0.04, sigma) + term(0.01 + 0.01 + 0.04, sigma)) / 3.0;
  EXPECT_NEAR(dbaf(cp, cloud, sigma), expected, 1e-12 * expected);
  // A lone point at the interest point gives the density's peak.
  EXPECT_DOUBLE_EQ(dbaf(Vec3::Zero(), {Vec3::Zero()}, sigma), term(0.0, sigma));
  EXPECT_EQ(dbaf(cp, {}, sigma), 0.0);
}

class BoxOnBox : public ::testing::Test {
 protected:
  // Floor slab with its top at z = 0.1; A (1 m cube) on it, B (0.5 m cube) on A.
  Scene scene{{box("floor", Vec3(4, 4, 0.2), Vec3(0, 0, 0.0), true), box("A", Vec3(1, 1, 1), Vec3(0, 0, 0.6)),
               box("B", Vec3(0.5, 0.5, 0.5), Vec3(0.2, 0, 1.35))}};
  // A point on B's top and one on A's -x face.
  Vec3List cloud{Vec3(0.2, 0, 1.6), Vec3(-0.5, 0, 0.6)};
  FeatureOptions options{0.2, 0.5};
};

TEST_F(BoxOnBox, FloorIsTheTopOfTheStaticObjects) { EXPECT_DOUBLE_EQ(floorHeight(scene), 0.1); }

TEST_F(BoxOnBox, HeightsBoxesAndDbafOfEachObject) {
  const std::vector<ObjectFeatures> f = detectedFeatures(scene, cloud, options);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0].height, 0.5, 1e-12);
  EXPECT_NEAR(f[1].height, 1.25, 1e-12);
  const std::array<double, 6> box_b = {-0.05, -0.25, 1.1, 0.45, 0.25, 1.6};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(f[1].box[k], box_b[k], 1e-12) << k;
  // A's interest points: centroid (0, 0, 0.6) -/+ 0.5 along x, y, z.
  const Vec3 c(0, 0, 0.6);
  const Vec3 offsets[6] = {{-0.5, 0, 0}, {0.5, 0, 0}, {0, -0.5, 0}, {0, 0.5, 0}, {0, 0, -0.5}, {0, 0, 0.5}};
  for (int k = 0; k < 6; ++k) {
    const Vec3 cp = c + offsets[k];
    const double expected =
        (term((cp - cloud[0]).squaredNorm(), 0.2) + term((cp - cloud[1]).squaredNorm(), 0.2)) / 2.0;
    EXPECT_NEAR(f[0].dbaf[k], expected, 1e-12 * std::max(expected, 1e-300)) << k;
  }
  // cp1 of A lies on the point of its -x face: the largest of its six.
  EXPECT_EQ(std::max_element(f[0].dbaf.begin(), f[0].dbaf.end()) - f[0].dbaf.begin(), 0);
}

TEST_F(BoxOnBox, PairFeaturesFromEitherSide) {
  const std::vector<ObjectFeatures> f = detectedFeatures(scene, cloud, options);
  const PairFeatures ab = pairFeatures(f[0], f[1]), ba = pairFeatures(f[1], f[0]);
  EXPECT_EQ(ab[0], f[0].height);
  EXPECT_EQ(ab[1], f[1].height);
  // FBB(A, B) = BB(A) - BB(B): A's top is 0.5 below B's top, its bottom 1.0 below B's bottom.
  EXPECT_NEAR(ab[4], -1.0, 1e-12);
  EXPECT_NEAR(ab[7], -0.5, 1e-12);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(ab[2 + k], -ba[2 + k]);  // eq. 5.17: the box difference changes sign
    EXPECT_EQ(ab[8 + k], ba[14 + k]);  // ... and the DBAF halves swap
    EXPECT_EQ(ab[14 + k], ba[8 + k]);
  }
  EXPECT_EQ(ab[0], ba[1]);
  EXPECT_EQ(pairFeatureNames().size(), ab.size());
}

}  // namespace
}  // namespace unpile
