#include <unpile/geometry/polyhedron.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
// axis runs along the edge, as n1 x n2; each vertex lists exactly its edges.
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
    // Oriented as n1 x n2, so that the arc runs counter-clockwise about it from face1 to face2.
    const Vec3 n1_x_n2 = barrel.faces()[arc.face1].normal.cross(barrel.faces()[arc.face2].normal);
    EXPECT_NEAR(arc.axis.dot(n1_x_n2), n1_x_n2.norm(), 1e-12);
    for (const int v : {a, b}) {
      const std::vector<int>& edges = barrel.vertexEdges()[v];
      EXPECT_NE(std::find(edges.begin(), edges.end(), static_cast<int>(e)), edges.end());
      ++incident[v];
    }
  }
  for (size_t v = 0; v < incident.size(); ++v) EXPECT_EQ(barrel.vertexEdges()[v].size(), size_t(incident[v]));
  // Each face lists its own edges, one per side.
  for (size_t f = 0; f < barrel.faces().size(); ++f) {
    const std::vector<int>& edges = barrel.faceEdges()[f];
    EXPECT_EQ(edges.size(), barrel.faces()[f].vertices.size());
    for (const int e : edges)
      EXPECT_TRUE(barrel.edgeArcs()[e].face1 == static_cast<int>(f) || barrel.edgeArcs()[e].face2 == static_cast<int>(f));
  }
  // The sharpest edges of a cylinder join a cap to a side: a quarter turn.
  EXPECT_NEAR(ConvexPolyhedron::cylinder(0.3, 0.9, 36).largestHalfAngleSecant(), std::sqrt(2.0), 1e-12);
}

// Without a hint the climb starts at the support table's vertex for the
// direction's cube-map cell: still exact, on a hull of 200 points on a sphere
// and a barrel, along random directions and the cube's axes and cell borders;
// degenerate directions still give a vertex.
TEST(Polyhedron, SupportFromTheTableMatchesScan) {
  Vec3List points;
  for (int k = 0; k < 200; ++k) {  // a Fibonacci sphere
    const double z = 1.0 - (2.0 * k + 1.0) / 200.0, angle = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    points.emplace_back(std::sqrt(1.0 - z * z) * std::cos(angle), std::sqrt(1.0 - z * z) * std::sin(angle), z);
  }
  const ConvexPolyhedron ball = ConvexPolyhedron::hull(points);
  const ConvexPolyhedron barrel = ConvexPolyhedron::barrel(0.25, 0.3, 0.8, 36);
  ASSERT_GT(ball.vertices().size(), 24u);
  Vec3List directions;
  for (int k = 0; k < 2000; ++k)
    directions.push_back(Vec3(std::sin(k * 1.3), std::cos(k * 0.7), std::sin(k * 2.1 + 0.3)).normalized());
  for (int axis = 0; axis < 3; ++axis)
    for (const double border : {-1.0, -0.5, 0.0, 0.25, 1.0}) {
      Vec3 d = Vec3::Zero();
      d[axis] = 1.0;
      d[(axis + 1) % 3] = border;
      directions.push_back(d);
      directions.push_back(-d);
    }
  for (const ConvexPolyhedron* hull : {&ball, &barrel})
    for (const Vec3& d : directions) {
      double best = -1e9;
      for (const Vec3& v : hull->vertices()) best = std::max(best, d.dot(v));
      EXPECT_NEAR(d.dot(hull->vertices()[hull->support(d)]), best, 1e-12);
    }
  for (const Vec3& d : {Vec3(Vec3::Zero()), Vec3(std::nan(""), 0.0, 1.0)}) {
    const int start = ball.supportStart(d);
    EXPECT_GE(start, 0);
    EXPECT_LT(start, static_cast<int>(ball.vertices().size()));
  }
}

}  // namespace
}  // namespace unpile
