// Hand-computed cases for the separating axis test (thesis Algorithm 4.1):
// depth of penetration (DOP), minimum translation vector (MTV) and its sign
// convention, the box-box fast path against the general path, and compounds.
#include <unpile/geometry/sat.hpp>

#include "../common/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace unpile {
namespace {

using std::numbers::pi;
using test::pose;

constexpr double kSqrt2 = std::numbers::sqrt2;

Mat3 rotation(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// The same box without boxHalfExtents(), so it takes the general SAT path.
ConvexPolyhedron hullBox(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  Vec3List corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  return ConvexPolyhedron::hull(corners);
}

// Overlap of the projections of the posed hulls on unit axis u, by brute force
// over all vertices: min(max_B - min_A, max_A - min_B).
double overlapAlong(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                    const Isometry3& X_WB, const Vec3& u) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double min_A = inf, max_A = -inf, min_B = inf, max_B = -inf;
  for (const Vec3& v : A.vertices()) {
    const double s = u.dot(X_WA * v);
    min_A = std::min(min_A, s);
    max_A = std::max(max_A, s);
  }
  for (const Vec3& v : B.vertices()) {
    const double s = u.dot(X_WB * v);
    min_B = std::min(min_B, s);
    max_B = std::max(max_B, s);
  }
  return std::min(max_B - min_A, max_A - min_B);
}

const Vec3 kUnitCube(1.0, 1.0, 1.0);

// ---------------------------------------------------------------------------
// Boxes, axis-aligned

TEST(Sat, TouchingBoxesHaveZeroDepth) {
  for (const ConvexPolyhedron& box : {ConvexPolyhedron::box(kUnitCube), hullBox(kUnitCube)}) {
    const Penetration p = penetration(box, pose({0, 0, 0}), box, pose({1.0, 0.3, -0.2}));
    EXPECT_NEAR(p.depth, 0.0, 1e-15);
    EXPECT_FALSE(p.overlapping());
    EXPECT_TRUE(p.normal.isApprox(Vec3(-1, 0, 0), 1e-15)) << p.normal.transpose();
  }
}

TEST(Sat, SeparatedBoxesReportTheGap) {
  // B is 0.3 m beyond A along +x and overlaps it in y and z: only x separates.
  for (const ConvexPolyhedron& box : {ConvexPolyhedron::box(kUnitCube), hullBox(kUnitCube)}) {
    const Penetration early = penetration(box, pose({0, 0, 0}), box, pose({1.3, 0.2, 0.1}), SatMode::kEarlyExit);
    EXPECT_LT(early.depth, 0.0);
    EXPECT_FALSE(early.overlapping());
    const Penetration all = penetration(box, pose({0, 0, 0}), box, pose({1.3, 0.2, 0.1}), SatMode::kAllAxes);
    EXPECT_NEAR(all.depth, -0.3, 1e-12);
    EXPECT_TRUE(all.normal.isApprox(Vec3(-1, 0, 0), 1e-12)) << all.normal.transpose();
  }
  // Apart along x by 0.3 and along y by 0.5: the largest gap is the y one; B is below A in y.
  const ConvexPolyhedron box = ConvexPolyhedron::box(kUnitCube);
  const Penetration all = penetration(box, pose({0, 0, 0}), box, pose({1.3, -1.5, 0}), SatMode::kAllAxes);
  EXPECT_NEAR(all.depth, -0.5, 1e-12);
  EXPECT_TRUE(all.normal.isApprox(Vec3(0, 1, 0), 1e-12)) << all.normal.transpose();
}

TEST(Sat, FaceFaceOverlap) {
  // A (1 x 1 x 0.5) rests 0.05 m deep in the top face of B (2 x 2 x 0.5).
  const ConvexPolyhedron a = ConvexPolyhedron::box({1, 1, 0.5});
  const ConvexPolyhedron b = ConvexPolyhedron::box({2, 2, 0.5});
  const Penetration p = penetration(a, pose({0.2, -0.3, 0.45}), b, pose({0, 0, 0}));
  EXPECT_NEAR(p.depth, 0.05, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(Vec3::UnitZ(), 1e-12));
  // Swapping the roles flips the normal, not the depth.
  const Penetration q = penetration(b, pose({0, 0, 0}), a, pose({0.2, -0.3, 0.45}));
  EXPECT_NEAR(q.depth, 0.05, 1e-12);
  EXPECT_TRUE(q.normal.isApprox(-Vec3::UnitZ(), 1e-12));
}

TEST(Sat, BoxInsideBoxExitsThroughTheNearestFace) {
  // A (0.2 cube at (0.3, 0.1, 0)) lies inside B (unit cube at the origin).
  // Exit distances of A: +x 0.5-0.2 = 0.3, -x 0.4+0.5 = 0.9, +y 0.5, -y 0.7, +-z 0.6.
  const ConvexPolyhedron a = ConvexPolyhedron::box({0.2, 0.2, 0.2});
  const ConvexPolyhedron b = ConvexPolyhedron::box(kUnitCube);
  for (const auto& [ha, hb] : {std::pair{a, b}, std::pair{hullBox({0.2, 0.2, 0.2}), hullBox(kUnitCube)}}) {
    const Penetration p = penetration(ha, pose({0.3, 0.1, 0}), hb, pose({0, 0, 0}));
    EXPECT_NEAR(p.depth, 0.3, 1e-12);
    EXPECT_TRUE(p.normal.isApprox(Vec3::UnitX(), 1e-12)) << p.normal.transpose();
  }
  // Concentric: every direction is an exit of 0.6; any face axis will do.
  const Penetration c = penetration(a, pose({0, 0, 0}), b, pose({0, 0, 0}));
  EXPECT_NEAR(c.depth, 0.6, 1e-12);
  EXPECT_NEAR(c.normal.cwiseAbs().maxCoeff(), 1.0, 1e-12);
}

TEST(Sat, BoxRotated45DegreesAboutZ) {
  // A: unit cube turned 45 deg about z at the origin, so its x extent is sqrt(2)/2.
  // B: unit cube at (1, 0, 0), x in [0.5, 1.5]. A's corner pokes into B's face:
  // along x the overlap is sqrt(2)/2 - 1/2; along A's face normals it is 0.5
  // (B projects onto (1,1)/sqrt2 as [0, sqrt2]); along y 1.207; along z 1.
  // Every cross product of edge directions is one of these axes.
  const double expected = kSqrt2 / 2.0 - 0.5;
  const Mat3 R = rotation(Vec3::UnitZ(), pi / 4);
  for (const ConvexPolyhedron& box : {ConvexPolyhedron::box(kUnitCube), hullBox(kUnitCube)}) {
    const Penetration p = penetration(box, pose({0, 0, 0}, R), box, pose({1.0, 0.1, 0}));
    EXPECT_NEAR(p.depth, expected, 1e-12);
    EXPECT_TRUE(p.normal.isApprox(-Vec3::UnitX(), 1e-12)) << p.normal.transpose();
  }
}

TEST(Sat, EdgeEdgeCrossAxisGivesTheMinimum) {
  // A: unit cube turned 45 deg about y: its lowest edge is parallel to y, at
  // z = -sqrt2/2 below its centre. B: unit cube turned 45 deg about x: its top
  // edge is parallel to x, at z = +sqrt2/2. With A's centre at height
  // sqrt2 - 0.1 the two edges cross 0.1 m deep; the MTV is along their common
  // normal y x x = -z (A moves up), which is no face normal of either box.
  const Mat3 R_A = rotation(Vec3::UnitY(), pi / 4);
  const Mat3 R_B = rotation(Vec3::UnitX(), pi / 4);
  const Isometry3 X_WA = pose({0.1, -0.05, kSqrt2 - 0.1}, R_A);
  const Isometry3 X_WB = pose({0, 0, 0}, R_B);
  for (const ConvexPolyhedron& box : {ConvexPolyhedron::box(kUnitCube), hullBox(kUnitCube)}) {
    const Penetration p = penetration(box, X_WA, box, X_WB);
    EXPECT_NEAR(p.depth, 0.1, 1e-12);
    EXPECT_TRUE(p.normal.isApprox(Vec3::UnitZ(), 1e-12)) << p.normal.transpose();
    // No face normal comes close. By hand, along A's face normal (1,0,1)/sqrt2
    // A projects to [0.5, 1.5] and B to +-(sqrt2/2 + 1)/2, an overlap of 0.354.
    for (const Mat3* R : {&R_A, &R_B})
      for (int k = 0; k < 3; ++k) EXPECT_GT(overlapAlong(box, X_WA, box, X_WB, R->col(k)), 0.3);
    EXPECT_NEAR(overlapAlong(box, X_WA, box, X_WB, Vec3(1, 0, 1).normalized()), 0.5 * (kSqrt2 / 2 + 1.0) - 0.5,
                1e-12);
  }
}

TEST(Sat, ParallelEdgesGiveNoNaN) {
  // Axis-aligned boxes: 6 of the 9 edge cross products vanish, the rest repeat face axes.
  const ConvexPolyhedron a = ConvexPolyhedron::box({0.4, 0.6, 0.8});
  const ConvexPolyhedron b = ConvexPolyhedron::box({1.0, 0.5, 0.3});
  const ConvexPolyhedron ha = hullBox({0.4, 0.6, 0.8});
  const ConvexPolyhedron hb = hullBox({1.0, 0.5, 0.3});
  // A spans y in [0.4, 1.0], B spans y in [-0.25, 0.25] shifted by 0.6: [0.35, 0.85].
  // Exits of A: +y 0.85-0.4 = 0.45, -y 1.0-0.35 = 0.65; x: 0.2+0.5 = 0.7; z: 0.4+0.15 = 0.55.
  for (const double tilt : {0.0, 1e-12, 1e-9, 1e-7, 1e-4}) {
    const Mat3 R = rotation(Vec3(1, 2, 3), tilt);
    for (const auto& [pa, pb] : {std::pair{&a, &b}, std::pair{&ha, &hb}}) {
      for (const SatMode mode : {SatMode::kEarlyExit, SatMode::kAllAxes}) {
        const Penetration p = penetration(*pa, pose({0, 0.7, 0}, R), *pb, pose({0, 0.6, 0}), mode);
        ASSERT_TRUE(std::isfinite(p.depth)) << tilt;
        ASSERT_TRUE(p.normal.allFinite()) << tilt;
        EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
        EXPECT_NEAR(p.depth, 0.45, 1e-12 + tilt) << tilt;  // a tilt changes it by O(tilt)
        EXPECT_GT(p.normal.y(), 1.0 - 1e-6) << tilt;
      }
    }
  }
  // Identical coincident boxes: every edge pair is parallel.
  const Penetration p = penetration(a, pose({0, 0, 0}), a, pose({0, 0, 0}), SatMode::kAllAxes);
  EXPECT_NEAR(p.depth, 0.4, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(Vec3::UnitX(), 1e-12) || p.normal.isApprox(-Vec3::UnitX(), 1e-12));
}

// ---------------------------------------------------------------------------
// Cylinders (36-gon prisms) against boxes

TEST(Sat, UprightCylinderSinksIntoABox) {
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(0.3, 1.0, 36);
  const ConvexPolyhedron floor = ConvexPolyhedron::box({2, 2, 0.2});  // top at z = 0
  const Penetration p = penetration(cyl, pose({0.1, 0.2, 0.5 - 0.02}), floor, pose({0, 0, -0.1}));
  EXPECT_NEAR(p.depth, 0.02, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(Vec3::UnitZ(), 1e-12)) << p.normal.transpose();
}

TEST(Sat, LyingCylinderRestsOnAnEdge) {
  // Turned 90 deg about x, the ring vertex at angle 270 deg (k = 27) is lowest
  // at z = -r: the cylinder touches the floor along an edge parallel to y.
  const double r = 0.3;
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(r, 1.0, 36);
  const ConvexPolyhedron floor = ConvexPolyhedron::box({2, 2, 0.2});
  const Mat3 R = rotation(Vec3::UnitX(), pi / 2);
  const Penetration p = penetration(cyl, pose({0, 0, r - 0.01}, R), floor, pose({0, 0, -0.1}));
  EXPECT_NEAR(p.depth, 0.01, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(Vec3::UnitZ(), 1e-12)) << p.normal.transpose();
  // Same, seen from the floor.
  const Penetration q = penetration(floor, pose({0, 0, -0.1}), cyl, pose({0, 0, r - 0.01}, R));
  EXPECT_NEAR(q.depth, 0.01, 1e-12);
  EXPECT_TRUE(q.normal.isApprox(-Vec3::UnitZ(), 1e-12));
}

TEST(Sat, CylinderAgainstABoxSide) {
  // The vertex at angle 0 lies on local +x at distance r; the box face at x = 0.25.
  // Side face normals of the 36-gon are at odd multiples of 5 deg, so the x
  // extent (a vertex) beats any face: depth = r - 0.25 along -x.
  const double r = 0.3;
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(r, 1.0, 36);
  const ConvexPolyhedron wall = ConvexPolyhedron::box({0.5, 2, 2});  // x in [0.25, 0.75]
  const Penetration p = penetration(cyl, pose({0, 0, 0}), wall, pose({0.5, 0, 0}));
  EXPECT_NEAR(p.depth, r - 0.25, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(-Vec3::UnitX(), 1e-12)) << p.normal.transpose();
  // kAllAxes on a separated cylinder: the gap to the wall is exact.
  const Penetration s = penetration(cyl, pose({-0.1, 0, 0}), wall, pose({0.5, 0, 0}), SatMode::kAllAxes);
  EXPECT_NEAR(s.depth, -(0.25 - (r - 0.1)), 1e-12);
  EXPECT_TRUE(s.normal.isApprox(-Vec3::UnitX(), 1e-12));
}

TEST(Sat, TwoCylindersSideBySide) {
  // Parallel upright 36-gons, centres 0.5 apart along x. In plan view A - B is
  // a 36-gon of circumradius 2r with vertices at 10k deg, centred at (0.5, 0):
  // x itself is no candidate axis (it points at a vertex), and the origin is
  // nearest to the two sides with normals at +-5 deg from x, at a distance of
  // apothem - 0.5 cos 5 = (2r - 0.5) cos 5 deg. Vertically the overlap is 0.8.
  const double r = 0.3;
  const double c5 = std::cos(5.0 * pi / 180.0), s5 = std::sin(5.0 * pi / 180.0);
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(r, 1.0, 36);
  const Penetration p = penetration(cyl, pose({0.5, 0, 0}), cyl, pose({0, 0, 0.2}));
  EXPECT_NEAR(p.depth, (2 * r - 0.5) * c5, 1e-12);
  EXPECT_NEAR(p.normal.x(), c5, 1e-12) << p.normal.transpose();
  EXPECT_NEAR(std::abs(p.normal.y()), s5, 1e-12) << p.normal.transpose();  // a tie: either side
  EXPECT_NEAR(p.normal.z(), 0.0, 1e-12);
}

TEST(Sat, AnswerAlongTheLineOfCentroids) {
  // The general path bounds its search with the exit along the line of
  // centroids; here that line is itself the answer (a tie with a face axis).
  const ConvexPolyhedron cyl = ConvexPolyhedron::cylinder(0.3, 1.0, 36);
  const Penetration stacked = penetration(cyl, pose({0, 0, 0.7}), cyl, pose({0, 0, 0}));
  EXPECT_NEAR(stacked.depth, 0.3, 1e-12);
  EXPECT_TRUE(stacked.normal.isApprox(Vec3::UnitZ(), 1e-12)) << stacked.normal.transpose();
  // Concentric (no line at all): a barrel inside a longer cylinder leaves through the side.
  const ConvexPolyhedron barrel = ConvexPolyhedron::barrel(0.1, 0.15, 0.5, 36);
  const ConvexPolyhedron tall = ConvexPolyhedron::cylinder(0.3, 2.0, 36);
  const Penetration inside = penetration(barrel, pose({0, 0, 0}), tall, pose({0, 0, 0}));
  // Mid-ring vertex (0.15 at 0 deg) to the side face at 5 deg: 0.15 cos 5 + 0.3 cos 5.
  EXPECT_NEAR(inside.depth, 0.45 * std::cos(5.0 * pi / 180.0), 1e-12);
  EXPECT_NEAR(inside.normal.z(), 0.0, 1e-12);
  // Touching end to end, along the line of centroids.
  const Penetration touching = penetration(cyl, pose({0, 0, 1.0}), cyl, pose({0, 0, 0}), SatMode::kAllAxes);
  EXPECT_NEAR(touching.depth, 0.0, 1e-15);
  EXPECT_TRUE(touching.normal.isApprox(Vec3::UnitZ(), 1e-12));
}

// ---------------------------------------------------------------------------
// The sign and direction convention, on random poses

TEST(Sat, TranslatingAByTheMtvSeparatesWithLeastMotion) {
  test::Random random(7);
  const ConvexPolyhedron shapes[] = {ConvexPolyhedron::box({0.6, 0.4, 0.3}), hullBox({0.5, 0.5, 0.2}),
                                     ConvexPolyhedron::cylinder(0.25, 0.7, 36),
                                     ConvexPolyhedron::barrel(0.2, 0.3, 0.8, 36)};
  int tested = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const ConvexPolyhedron& a = shapes[trial % 4];
    const ConvexPolyhedron& b = shapes[(trial / 4) % 4];
    const Isometry3 X_WA = pose(random.inBall(0.5), random.rotation());
    const Isometry3 X_WB = pose(random.inBall(0.5), random.rotation());
    const Penetration p = penetration(a, X_WA, b, X_WB);
    if (!p.overlapping()) continue;
    ++tested;
    // The depth is the overlap of the projections along the normal.
    EXPECT_NEAR(overlapAlong(a, X_WA, b, X_WB, p.normal), p.depth, 1e-12);
    auto moved = [&](double distance) {
      Isometry3 X = X_WA;
      X.translation() += distance * p.normal;
      return penetration(a, X, b, X_WB, SatMode::kAllAxes).depth;
    };
    // Depth is 1-Lipschitz in translation, so moving by t along the MTV leaves exactly depth - t.
    EXPECT_NEAR(moved(p.depth), 0.0, 1e-12);
    EXPECT_NEAR(moved(p.depth - 1e-6), 1e-6, 1e-12);
    EXPECT_GT(moved(p.depth - 1e-6), 0.0);
    EXPECT_LT(moved(p.depth + 1e-6), 0.0);
    EXPECT_NEAR(moved(0.5 * p.depth), 0.5 * p.depth, 1e-12);
  }
  EXPECT_GT(tested, 200);
}

// ---------------------------------------------------------------------------
// The box-box fast path against the general path on the same box

TEST(Sat, BoxFastPathAgreesWithGeneralPath) {
  test::Random random(42);
  int overlapping = 0, separated = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec3 size_A(random.uniform(0.1, 1.0), random.uniform(0.1, 1.0), random.uniform(0.1, 1.0));
    const Vec3 size_B(random.uniform(0.1, 1.0), random.uniform(0.1, 1.0), random.uniform(0.1, 1.0));
    const ConvexPolyhedron fast_A = ConvexPolyhedron::box(size_A), fast_B = ConvexPolyhedron::box(size_B);
    const ConvexPolyhedron slow_A = hullBox(size_A), slow_B = hullBox(size_B);
    ASSERT_TRUE(fast_A.boxHalfExtents() && !slow_A.boxHalfExtents());
    // Every 10th pair axis-aligned or sharing an axis, to exercise parallel edges.
    Mat3 R_A = random.rotation(), R_B = random.rotation();
    if (trial % 10 == 0) R_B = R_A;
    if (trial % 10 == 1) R_B = R_A * rotation(Vec3::UnitZ(), random.uniform(0, pi));
    const Isometry3 X_WA = pose(random.inBall(1.0), R_A);
    const Isometry3 X_WB = pose(random.inBall(1.0), R_B);

    const Penetration fast = penetration(fast_A, X_WA, fast_B, X_WB, SatMode::kAllAxes);
    const Penetration slow = penetration(slow_A, X_WA, slow_B, X_WB, SatMode::kAllAxes);
    ASSERT_NEAR(fast.depth, slow.depth, 1e-12) << trial;
    // Each normal is an axis of that depth (ties may pick different axes).
    EXPECT_NEAR(overlapAlong(slow_A, X_WA, slow_B, X_WB, fast.normal), fast.depth, 1e-12) << trial;
    EXPECT_NEAR(overlapAlong(slow_A, X_WA, slow_B, X_WB, slow.normal), slow.depth, 1e-12) << trial;
    // Early exit agrees on whether they overlap, and on the depth when they do.
    const Penetration fast_early = penetration(fast_A, X_WA, fast_B, X_WB, SatMode::kEarlyExit);
    const Penetration slow_early = penetration(slow_A, X_WA, slow_B, X_WB, SatMode::kEarlyExit);
    ASSERT_EQ(fast_early.overlapping(), fast.overlapping()) << trial;
    ASSERT_EQ(slow_early.overlapping(), fast.overlapping()) << trial;
    if (fast.overlapping()) {
      ++overlapping;
      EXPECT_NEAR(fast_early.depth, fast.depth, 1e-12);
      EXPECT_NEAR(slow_early.depth, fast.depth, 1e-12);
    } else {
      ++separated;
    }
  }
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(separated, 1000);
}

// The least overlap over every face normal and every cross product of edge
// directions: the SAT by enumeration, the reference for the pruned search.
double bruteForceSat(const ConvexPolyhedron& a, const Isometry3& X_WA, const ConvexPolyhedron& b,
                     const Isometry3& X_WB) {
  const Mat3 R_A = X_WA.linear(), R_B = X_WB.linear();
  double brute = std::numeric_limits<double>::infinity();
  for (const Vec3& n : a.faceAxes()) brute = std::min(brute, overlapAlong(a, X_WA, b, X_WB, R_A * n));
  for (const Vec3& n : b.faceAxes()) brute = std::min(brute, overlapAlong(a, X_WA, b, X_WB, R_B * n));
  for (const Vec3& e_A : a.edgeDirections()) {
    for (const Vec3& e_B : b.edgeDirections()) {
      const Vec3 l = (R_A * e_A).cross(R_B * e_B);
      if (l.norm() >= 1e-8) brute = std::min(brute, overlapAlong(a, X_WA, b, X_WB, l.normalized()));
    }
  }
  return brute;
}

// The general path against a brute-force SAT over the same candidate axes
// (every face axis and every edge-direction cross product, every projection
// over all vertices): equal for overlapping hulls. For apart hulls kAllAxes
// tests only the facet normals of the Minkowski difference (the edge pairs
// whose Gauss-map arcs cross), a subset of the brute-force axes: its gap is
// at most their largest and exact along its normal. In early-exit mode an
// apart pair only needs some separating axis, with its gap exact.
//
// Besides 36-gons and boxes, two irregular hulls test the ball and chord
// bounds where they are weakest: a cloud of 60 points off the origin (an
// off-centre centroid, many small faces) and a thin wedge (a 10 degree edge,
// the largest arc secant).
TEST(Sat, GeneralPathMatchesBruteForceSat) {
  test::Random random(5);
  Vec3List cloud;
  for (int k = 0; k < 60; ++k) cloud.push_back(Vec3(0.25, -0.1, 0.05) + Vec3(0.4, 0.25, 0.15).cwiseProduct(random.inBall(1.0)));
  const double half_angle = 5.0 * pi / 180.0;
  Vec3List wedge;
  for (const double z : {-0.3, 0.3})
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.5, 0.5 * std::tan(half_angle), 0), Vec3(0.5, -0.5 * std::tan(half_angle), 0)})
      wedge.push_back(p + Vec3(-0.2, 0, z));
  const ConvexPolyhedron shapes[] = {ConvexPolyhedron::cylinder(0.3, 0.8, 36), ConvexPolyhedron::cylinder(0.45, 0.15, 36),
                                     ConvexPolyhedron::barrel(0.1, 0.14, 1.1, 36), ConvexPolyhedron::barrel(0.3, 0.4, 0.5, 36),
                                     hullBox({0.7, 0.2, 0.4}), ConvexPolyhedron::box({0.3, 0.3, 0.3}),
                                     ConvexPolyhedron::hull(cloud), ConvexPolyhedron::hull(wedge)};
  constexpr int kShapes = std::size(shapes);
  int overlapping = 0, apart = 0;
  for (int trial = 0; trial < 10 * kShapes * kShapes; ++trial) {
    const ConvexPolyhedron& a = shapes[trial % kShapes];
    const ConvexPolyhedron& b = shapes[(trial / kShapes) % kShapes];
    if (a.boxHalfExtents() && b.boxHalfExtents()) continue;
    const Mat3 R_A = random.rotation();
    const Mat3 R_B = trial % 5 == 0 ? Mat3(R_A * rotation(Vec3::UnitZ(), random.uniform(0, pi))) : random.rotation();
    const Isometry3 X_WA = pose(random.inBall(0.3), R_A);
    const Isometry3 X_WB = pose(X_WA.translation() + random.inBall(1.0), R_B);
    const double brute = bruteForceSat(a, X_WA, b, X_WB);
    const Penetration all = penetration(a, X_WA, b, X_WB, SatMode::kAllAxes);
    if (brute > 0.0) {
      ASSERT_NEAR(all.depth, brute, 1e-12) << trial;
    } else {
      ASSERT_LE(all.depth, 0.0) << trial;
      ASSERT_GE(all.depth, brute - 1e-12) << trial;
    }
    EXPECT_NEAR(overlapAlong(a, X_WA, b, X_WB, all.normal), all.depth, 1e-12) << trial;
    const Penetration early = penetration(a, X_WA, b, X_WB, SatMode::kEarlyExit);
    ASSERT_EQ(early.overlapping(), brute > 0.0) << trial;
    EXPECT_NEAR(overlapAlong(a, X_WA, b, X_WB, early.normal), early.depth, 1e-12) << trial;
    if (brute > 0.0) {
      ++overlapping;
      EXPECT_NEAR(early.depth, brute, 1e-12) << trial;
    } else {
      ++apart;
    }
  }
  EXPECT_GT(overlapping, 120);
  EXPECT_GT(apart, 120);
}

// Cylinders and barrels turned about the vertical only, with exact zeros in
// their rotations, as they stand in a pile: parallel caps and side edges make
// supports tie exactly (a whole cap), which the edge walk breaks symbolically.
TEST(Sat, UprightPairsMatchBruteForceSat) {
  test::Random random(11);
  const ConvexPolyhedron shapes[] = {ConvexPolyhedron::cylinder(0.3, 0.8, 36), ConvexPolyhedron::cylinder(0.45, 0.15, 36),
                                     ConvexPolyhedron::barrel(0.3, 0.4, 0.5, 36)};
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolyhedron& a = shapes[trial % 3];
    const ConvexPolyhedron& b = shapes[(trial / 3) % 3];
    const Isometry3 X_WA = pose(random.inBall(0.3), rotation(Vec3::UnitZ(), random.uniform(0, 2 * pi)));
    const Isometry3 X_WB = pose(X_WA.translation() + random.inBall(0.8), rotation(Vec3::UnitZ(), random.uniform(0, 2 * pi)));
    const double brute = bruteForceSat(a, X_WA, b, X_WB);
    if (brute <= 0.0) continue;
    ++overlapping;
    for (const SatMode mode : {SatMode::kAllAxes, SatMode::kEarlyExit}) {
      const Penetration p = penetration(a, X_WA, b, X_WB, mode);
      ASSERT_NEAR(p.depth, brute, 1e-12) << trial;
      EXPECT_NEAR(overlapAlong(a, X_WA, b, X_WB, p.normal), p.depth, 1e-12) << trial;
    }
  }
  EXPECT_GT(overlapping, 100);
}

// ---------------------------------------------------------------------------
// Compound shapes

TEST(Sat, CompoundTakesTheDeepestPartPair) {
  // An L of two boxes: a 1 x 0.2 x 0.2 bar along x and a 0.2 x 0.2 x 1 post at its +x end.
  std::vector<ShapePart> parts;
  parts.push_back({ConvexPolyhedron::box({1.0, 0.2, 0.2}), pose({0, 0, 0})});
  parts.push_back({ConvexPolyhedron::box({0.2, 0.2, 1.0}), pose({0.4, 0, 0.6})});
  const Shape ell(std::move(parts));
  const Shape cube(ConvexPolyhedron::box({0.2, 0.2, 0.2}));
  // The cube dips 0.05 into the bar's top (z = 0.1) and 0.08 into the post's -x face (x = 0.3).
  const Isometry3 X_WB = pose({0.3 - 0.1 + 0.08, 0, 0.1 + 0.1 - 0.05});
  const Penetration p = penetration(ell, pose({0, 0, 0}), cube, X_WB);
  // Bar (x in [-0.5, 0.5], z in [-0.1, 0.1]) against the cube (x in [0.18, 0.38],
  // z in [0.05, 0.25]): exits -z 0.05, -x 0.32, +z 0.35, y 0.2: 0.05.
  // Post (x in [0.3, 0.5], z in [0.1, 1.1]): exits +x 0.08, +z 0.15, y 0.2, -x 0.32: 0.08, the deepest.
  EXPECT_NEAR(p.depth, 0.08, 1e-12);
  EXPECT_TRUE(p.normal.isApprox(Vec3::UnitX(), 1e-12)) << p.normal.transpose();

  // Rotating the whole object rotates the answer.
  const Mat3 R = rotation(Vec3(0.3, -1, 2), 0.7);
  const Penetration r = penetration(ell, pose({1, 2, 3}, R), cube, pose(Vec3(1, 2, 3) + R * X_WB.translation(), R));
  EXPECT_NEAR(r.depth, 0.08, 1e-12);
  EXPECT_TRUE(r.normal.isApprox(R * Vec3::UnitX(), 1e-12));

  // Apart: no overlap anywhere; kAllAxes reports the least gap (0.1 to the bar's top).
  const Penetration s = penetration(ell, pose({0, 0, 0}), cube, pose({-0.2, 0, 0.3}), SatMode::kAllAxes);
  EXPECT_FALSE(s.overlapping());
  EXPECT_NEAR(s.depth, -0.1, 1e-12);
  EXPECT_TRUE(s.normal.isApprox(-Vec3::UnitZ(), 1e-12)) << s.normal.transpose();
  const Penetration e = penetration(ell, pose({0, 0, 0}), cube, pose({-0.2, 0, 0.3}), SatMode::kEarlyExit);
  EXPECT_FALSE(e.overlapping());
}

TEST(Sat, CompoundAgainstCompoundMatchesTheBestPartPair) {
  test::Random random(3);
  std::vector<ShapePart> parts_A, parts_B;
  parts_A.push_back({ConvexPolyhedron::box({0.4, 0.3, 0.2}), pose({0.2, 0, 0})});
  parts_A.push_back({ConvexPolyhedron::cylinder(0.15, 0.4, 36), pose({-0.2, 0.1, 0}, rotation(Vec3::UnitX(), 0.5))});
  parts_B.push_back({ConvexPolyhedron::barrel(0.1, 0.15, 0.5, 36), pose({0, 0, 0.1})});
  parts_B.push_back({ConvexPolyhedron::box({0.3, 0.3, 0.3}), pose({0, 0.3, -0.1}, rotation(Vec3::UnitZ(), 0.3))});
  const Shape A(parts_A), B(parts_B);
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Isometry3 X_WA = pose(random.inBall(0.6), random.rotation());
    const Isometry3 X_WB = pose(random.inBall(0.6), random.rotation());
    double deepest = -std::numeric_limits<double>::infinity();
    for (const ShapePart& pa : parts_A)
      for (const ShapePart& pb : parts_B)
        deepest = std::max(deepest, penetration(pa.hull, X_WA * pa.X_OP, pb.hull, X_WB * pb.X_OP, SatMode::kAllAxes).depth);
    const Penetration all = penetration(A, X_WA, B, X_WB, SatMode::kAllAxes);
    EXPECT_NEAR(all.depth, deepest, 1e-12) << trial;
    const Penetration early = penetration(A, X_WA, B, X_WB, SatMode::kEarlyExit);
    EXPECT_EQ(early.overlapping(), deepest > 0.0) << trial;
    if (deepest > 0.0) {
      ++overlapping;
      EXPECT_NEAR(early.depth, deepest, 1e-12) << trial;
    }
  }
  EXPECT_GT(overlapping, 50);
}

}  // namespace
}  // namespace unpile
