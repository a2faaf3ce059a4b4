#include <unpile/geometry/polyhedron.hpp>

#include <gtest/gtest.h>

#include <numbers>

namespace unpile {
namespace {

TEST(Polyhedron, BoxHasSixFacesThreeAxesAndExactVolume) {
  const ConvexPolyhedron box = ConvexPolyhedron::box({0.6, 0.4, 0.2});
  EXPECT_EQ(box.vertices().size(), 8u);
  EXPECT_EQ(box.faces().size(), 6u);
  EXPECT_EQ(box.edges().size(), 12u);
  EXPECT_EQ(box.edgeDirections().size(), 3u);
  EXPECT_EQ(box.faceAxes().size(), 3u);
  EXPECT_NEAR(box.volume(), 0.6 * 0.4 * 0.2, 1e-12);
  EXPECT_LT(box.centroid().norm(), 1e-12);
  ASSERT_TRUE(box.boxHalfExtents());
  for (const Face& f : box.faces()) {
    EXPECT_EQ(f.vertices.size(), 4u);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    for (int v : f.vertices) EXPECT_NEAR(f.normal.dot(box.vertices()[v]), f.offset, 1e-12);
  }
}

TEST(Polyhedron, CylinderOf36SegmentsHas19DistinctEdgeDirections) {
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(0.3, 0.9, 36);
  EXPECT_EQ(cyl.vertices().size(), 72u);
  EXPECT_EQ(cyl.faces().size(), 38u);
  EXPECT_EQ(cyl.edgeDirections().size(), 19u);
  EXPECT_EQ(cyl.faceAxes().size(), 19u);
  // Prism over a regular 36-gon: area = n/2 r^2 sin(2 pi / n).
  const double area = 18.0 * 0.09 * std::sin(2.0 * std::numbers::pi / 36.0);
  EXPECT_NEAR(cyl.volume(), area * 0.9, 1e-12);
}

TEST(Polyhedron, BarrelIsTwoFrustums) {
  const double r = 0.25, rm = 0.3, h = 0.8;
  const ConvexPolyhedron barrel = ConvexPolyhedron::barrel(r, rm, h, 36);
  EXPECT_EQ(barrel.vertices().size(), 108u);
  EXPECT_EQ(barrel.faces().size(), 74u);
  // Frustum of regular polygons: V = h/3 (A1 + A2 + sqrt(A1 A2)), twice.
  const double k = 18.0 * std::sin(2.0 * std::numbers::pi / 36.0);
  const double a1 = k * r * r, a2 = k * rm * rm;
  EXPECT_NEAR(barrel.volume(), 2.0 * (h / 2.0) / 3.0 * (a1 + a2 + std::sqrt(a1 * a2)), 1e-12);
}

TEST(Polyhedron, HullOfTetrahedronWithInteriorPoint) {
  const ConvexPolyhedron tet = ConvexPolyhedron::hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}});
  EXPECT_EQ(tet.vertices().size(), 4u);
  EXPECT_EQ(tet.faces().size(), 4u);
  EXPECT_NEAR(tet.volume(), 1.0 / 6.0, 1e-12);
  EXPECT_TRUE(tet.centroid().isApprox(Vec3::Constant(0.25), 1e-12));
}

TEST(Polyhedron, CoplanarPointsAreRejected) {
  EXPECT_THROW(ConvexPolyhedron::hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(ConvexPolyhedron::hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
}

TEST(Polyhedron, HillClimbingSupportMatchesScan) {
  const ConvexPolyhedron barrel = ConvexPolyhedron::barrel(0.25, 0.3, 0.8, 36);
  for (int k = 0; k < 500; ++k) {
    const Vec3 d = Vec3(std::sin(k * 1.3), std::cos(k * 0.7), std::sin(k * 2.1 + 0.3)).normalized();
    double best = -1e9;
    for (const Vec3& v : barrel.vertices()) best = std::max(best, d.dot(v));
    EXPECT_NEAR(d.dot(barrel.vertices()[barrel.support(d, k % 108)]), best, 1e-12);
  }
}

}  // namespace
}  // namespace unpile
