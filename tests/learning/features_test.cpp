// Pair features (thesis eq. 5.10-5.17) on a box standing on a box, with a
// two-point cloud whose DBAF is computed here term by term.
#include <unpile/learning/features.hpp>

#include "../common/test_scenes.hpp"

#include <unpile/core/random.hpp>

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

// The plain sum of eq. 5.10 over every point, with std::exp and no cut-off.
double plainDbaf(const Vec3& cp, const Vec3List& cloud, double sigma) {
  double sum = 0.0;
  for (const Vec3& p : cloud) sum += term((cp - p).squaredNorm(), sigma);
  return sum / static_cast<double>(cloud.size());
}

TEST(Dbaf, MatchesThePlainSumWithinTheStatedError) {
  // dbaf leaves out the points beyond 6 sigma (each below e^-18 of the peak) and
  // evaluates e^-x to 2e-15: within 1e-12 relative plus e^-18 of the peak.
  const double sigma = 0.1;
  Random random(7);
  Vec3List cloud;
  for (int k = 0; k < 20000; ++k)
    cloud.push_back(Vec3(random.uniform(-1.5, 1.5), random.uniform(-0.5, 0.5), random.uniform(0.0, 1.0)));
  const double peak_error = std::exp(-18.0) * term(0.0, sigma);
  for (const Vec3& cp : {Vec3(0, 0, 0.5), Vec3(1.4, 0.4, 0.9), Vec3(-3, 0, 0.5), Vec3(0.3, -0.2, 0.1)}) {
    const double exact = plainDbaf(cp, cloud, sigma);
    EXPECT_NEAR(dbaf(cp, cloud, sigma), exact, 1e-12 * exact + peak_error) << cp.transpose();
  }
  // Across the cut-off: a point at 5.99 sigma counts in full, one at 6.01 sigma not at all.
  const double inside = dbaf(Vec3::Zero(), {Vec3(5.99 * sigma, 0, 0)}, sigma);
  EXPECT_NEAR(inside, term(std::pow(5.99 * sigma, 2), sigma), 1e-14 * inside);
  EXPECT_EQ(dbaf(Vec3::Zero(), {Vec3(0, 6.01 * sigma, 0)}, sigma), 0.0);
}

TEST(Dbaf, FilePointsRotatedAsBinnedGiveTheSameBitsAsTheRotatedList) {
  // decide bins a cloud file's float points into the DBAF cloud, rotating each
  // into the internal frame on the way; the list rotated first is the reference.
  const double sigma = 0.1;
  Random random(11);
  std::vector<LabelledPoint> file;
  for (int k = 0; k < 5000; ++k)
    file.push_back({static_cast<float>(random.uniform(-1.5, 1.5)), static_cast<float>(random.uniform(0.0, 1.0)),
                    static_cast<float>(random.uniform(-0.5, 0.5)), static_cast<std::uint32_t>(k % 7)});
  const Mat3 R = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX())).toRotationMatrix();  // y up to z up
  Vec3List rotated;
  for (const LabelledPoint& p : file) rotated.push_back(rotatedPoint(R, p));
  EXPECT_NEAR(rotated[0].z(), file[0].y, 1e-6);  // the rotation does turn y into z
  const DbafCloud from_file(file, R, sigma), from_list(rotated, sigma);
  for (const Vec3& cp : {Vec3(0, 0, 0.5), Vec3(1.4, 0.4, 0.9), Vec3(-3, 0, 0.5), Vec3(0.3, -0.2, 0.1)}) {
    EXPECT_EQ(from_file(cp), from_list(cp)) << cp.transpose();
    const double exact = plainDbaf(cp, rotated, sigma);
    EXPECT_NEAR(from_file(cp), exact, 1e-12 * exact + std::exp(-18.0) * term(0.0, sigma)) << cp.transpose();
  }
  EXPECT_GT(from_file(Vec3(0, 0, 0.5)), 0.0);
}

TEST(Dbaf, ExponentialIsAccurateOverTheWholeRange) {
  // One point at distance r: the term is e^(-r^2 / 2 sigma^2) of the peak, for
  // exponents x from 0 up to the cut-off at 18. The exponential's own error is
  // below 2e-15; an ulp of x near 18 moves e^-x by another 4e-15.
  const double sigma = 1.0;
  for (int k = 0; k < 1800; ++k) {
    const double x = 0.01 * k, r = std::sqrt(2.0 * x);
    const double expected = std::exp(-r * r / 2.0);
    EXPECT_NEAR(dbaf(Vec3::Zero(), {Vec3(0, 0, r)}, sigma) / term(0.0, sigma), expected, 1e-14 * expected) << x;
  }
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
    // Within dbaf's stated error: terms beyond 6 sigma (1.2 m here) are left out.
    EXPECT_NEAR(f[0].dbaf[k], expected, 1e-12 * expected + std::exp(-18.0) * term(0.0, 0.2)) << k;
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
