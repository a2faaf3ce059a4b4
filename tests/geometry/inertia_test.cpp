// Inertia tensors against the analytic ones of a box, a cylinder (a prism of
// many sides) and a box split into two parts.
#include <unpile/geometry/inertia.hpp>

#include <gtest/gtest.h>

#include <numbers>

namespace unpile {
namespace {

Mat3 boxInertia(double m, const Vec3& s) {
  return (m / 12.0 * Vec3(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                          s.x() * s.x() + s.y() * s.y()))
      .asDiagonal();
}

TEST(Inertia, BoxIsTheAnalyticBox) {
  const Vec3 size(0.6, 0.4, 0.2);
  const Shape box(ConvexPolyhedron::box(size));
  EXPECT_TRUE(shapeInertia(box, 3.0).isApprox(boxInertia(3.0, size), 1e-12)) << shapeInertia(box, 3.0);
  // Density 1: mass = volume.
  EXPECT_TRUE(unitDensityInertia(box.parts()[0].hull).isApprox(boxInertia(0.048, size), 1e-12));
}

TEST(Inertia, ManySidedPrismIsTheAnalyticCylinder) {
  const double r = 0.3, h = 0.8, m = 10.0;
  const Shape prism(ConvexPolyhedron::cylinder(r, h, 720));
  const Mat3 I = shapeInertia(prism, m);
  const double side = m * (3 * r * r + h * h) / 12.0, axial = m * r * r / 2.0;
  EXPECT_NEAR(I(0, 0), side, 1e-4 * side);
  EXPECT_NEAR(I(1, 1), side, 1e-4 * side);
  EXPECT_NEAR(I(2, 2), axial, 1e-4 * axial);
  EXPECT_NEAR(I(0, 1), 0.0, 1e-12);
}

// Two halves, one posed rotated: the parallel axes and the rotation of parts.
TEST(Inertia, TwoPartsMakeTheWholeBox) {
  ShapePart low{ConvexPolyhedron::box({0.2, 0.6, 0.4}), Isometry3::Identity()};
  low.X_OP.translation() = Vec3(0, 0, -0.1);
  ShapePart high{ConvexPolyhedron::box({0.6, 0.2, 0.4}), Isometry3::Identity()};
  high.X_OP.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  high.X_OP.translation() = Vec3(0, 0, 0.3);
  const Shape shape({low, high});
  const Mat3 I = shapeInertia(shape, 8.0);
  // The whole: 0.2 x 0.6 x 0.8 about its centre (z = 0.1).
  EXPECT_TRUE(I.isApprox(boxInertia(8.0, {0.2, 0.6, 0.8}), 1e-12)) << I;
}

}  // namespace
}  // namespace unpile
