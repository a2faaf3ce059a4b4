#include <unpile/geometry/polyhedron.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <vector>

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

// Each edge's arc joins the normals of the two faces that contain it, and its
// axis runs along the edge; each vertex lists exactly its edges.
TEST(Polyhedron, EdgeArcsJoinTheFacesOfEachEdge) {
  const ConvexPolyhedron barrel = ConvexPolyhedron::barrel(0.25, 0.3, 0.8, 36);
  ASSERT_EQ(barrel.edgeArcs().size(), barrel.edges().size());
  std::vector<int> incident(barrel.vertices().size(), 0);
  for (size_t e = 0; e < barrel.edges().size(); ++e) {
    const auto [a, b] = barrel.edges()[e];
    const EdgeArc& arc = barrel.edgeArcs()[e];
    ASSERT_NE(arc.face1, arc.face2);
    for (const int face : {arc.face1, arc.face2}) {
      const std::vector<int>& vs = barrel.faces()[face].vertices;
      EXPECT_NE(std::find(vs.begin(), vs.end(), a), vs.end());
      EXPECT_NE(std::find(vs.begin(), vs.end(), b), vs.end());
    }
    EXPECT_NEAR(arc.axis.norm(), 1.0, 1e-12);
    EXPECT_LT(arc.axis.cross(barrel.vertices()[b] - barrel.vertices()[a]).norm(), 1e-12);
    for (const int v : {a, b}) {
      const std::vector<int>& edges = barrel.vertexEdges()[v];
      EXPECT_NE(std::find(edges.begin(), edges.end(), static_cast<int>(e)), edges.end());
      ++incident[v];
    }
  }
  for (size_t v = 0; v < incident.size(); ++v) EXPECT_EQ(barrel.vertexEdges()[v].size(), size_t(incident[v]));
}

// The face order visits every face once, each after an adjacent parent.
TEST(Polyhedron, FaceOrderIsASpanningTreeOfAdjacentFaces) {
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(0.3, 0.9, 36);
  ASSERT_EQ(cyl.faceOrder().size(), cyl.faces().size());
  std::vector<char> visited(cyl.faces().size(), 0);
  EXPECT_EQ(cyl.faceOrder()[0].second, -1);
  for (const auto& [face, parent] : cyl.faceOrder()) {
    EXPECT_FALSE(visited[face]);
    visited[face] = 1;
    if (parent < 0) continue;
    EXPECT_TRUE(visited[parent]);
    const bool adjacent = std::any_of(cyl.edgeArcs().begin(), cyl.edgeArcs().end(), [&](const EdgeArc& arc) {
      return (arc.face1 == face && arc.face2 == parent) || (arc.face1 == parent && arc.face2 == face);
    });
    EXPECT_TRUE(adjacent) << face << " " << parent;
  }
}

}  // namespace
}  // namespace unpile
