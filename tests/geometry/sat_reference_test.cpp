// Randomised agreement of our SAT depth of penetration with Bullet's GJK/EPA
// (btGjkEpaSolver2::Penetration, double build, margin 0, hulls built from
// exactly our vertices) on 10,000 overlapping box pairs and 10,000 pairs of
// 36-gon cylinders and barrels (and boxes), fixed seeds.
//
// For every pair: |ours - Bullet| <= 1e-6 m, the normals agree (or Bullet's
// axis has the same exit distance: a tie), and moving A by our MTV leaves a
// depth <= 1e-12 m by our SAT and <= 1e-6 m by Bullet. Where Bullet disagrees,
// and on every 50th pair, an independent exact reference decides: the convex
// hull of the Minkowski difference (all pairwise vertex differences, by qhull),
// its least facet distance with every support taken by brute force over the
// vertices; ours must match it to 1e-9 m. Bullet occasionally stops early (its
// GJK reports "separated", or EPA returns an inner-polytope face short of the
// boundary): about 1 pair in 2,000, always an underestimate, and the same
// query seeded with the MTV direction then converges to the exact depth.
#include <unpile/geometry/sat.hpp>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include "../common/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

using test::pose;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDepthTolerance = 1e-6;   // metres: |ours - reference| for every pair
constexpr double kNormalTolerance = 1e-6;  // 1 - dot of agreeing normals
constexpr double kExactTolerance = 1e-9;   // metres: ours against the Minkowski hull

// A shape, its Bullet twin and the radius of a ball about its origin holding it.
struct Body {
  std::string kind;
  ConvexPolyhedron hull;
  std::unique_ptr<btConvexHullShape> bullet;
  double radius = 0.0;
};

Body makeBody(std::string kind, ConvexPolyhedron hull) {
  Body body{std::move(kind), std::move(hull), std::make_unique<btConvexHullShape>(), 0.0};
  for (const Vec3& v : body.hull.vertices()) {
    body.bullet->addPoint(btVector3(v.x(), v.y(), v.z()), false);
    body.radius = std::max(body.radius, v.norm());
  }
  body.bullet->recalcLocalAabb();
  body.bullet->setMargin(0.0);
  return body;
}

btTransform toBullet(const Isometry3& X) {
  const Mat3& R = X.linear();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                     btVector3(X.translation().x(), X.translation().y(), X.translation().z()));
}
Vec3 fromBullet(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

// Bullet's answer in our convention: depth > 0 and the direction to move A.
// sResults::distance is minus the depth; sResults::normal is -(EPA normal) in
// shape 0's LOCAL frame (the witnesses are in world), so it is rotated here;
// witnesses[1] = witnesses[0] + depth * normal (both world). See the test
// BulletConventionOnATrivialCase.
struct BulletAnswer {
  bool penetrating = false;
  int status = 0;  // btGjkEpaSolver2::sResults::eStatus
  double depth = 0.0;
  Vec3 normal = Vec3::Zero();
  Vec3 witness_normal = Vec3::Zero();  // (w1 - w0) / depth
};

// `guess` (world frame) seeds GJK; by default B's centre relative to A's, as
// btGjkEpaPenetrationDepthSolver does.
BulletAnswer bulletPenetration(const Body& a, const Isometry3& X_WA, const Body& b, const Isometry3& X_WB,
                               const Vec3* guess_W = nullptr) {
  btGjkEpaSolver2::sResults r;
  const Vec3 g = X_WA.linear().transpose() * (guess_W ? *guess_W : Vec3(X_WB.translation() - X_WA.translation()));
  BulletAnswer answer;
  answer.penetrating = btGjkEpaSolver2::Penetration(a.bullet.get(), toBullet(X_WA), b.bullet.get(), toBullet(X_WB),
                                                    btVector3(g.x(), g.y(), g.z()), r) &&  // GJK runs in A's frame
                       r.status == btGjkEpaSolver2::sResults::Penetrating;
  answer.status = r.status;
  if (!answer.penetrating) return answer;
  answer.depth = -r.distance;
  answer.normal = X_WA.linear() * fromBullet(r.normal);
  if (answer.depth > 0.0) answer.witness_normal = (fromBullet(r.witnesses[1]) - fromBullet(r.witnesses[0])) / answer.depth;
  return answer;
}

Vec3List worldVertices(const ConvexPolyhedron& P, const Isometry3& X_WP) {
  Vec3List out;
  out.reserve(P.vertices().size());
  for (const Vec3& v : P.vertices()) out.push_back(X_WP * v);
  return out;
}

// Brute-force projections: how far A must move along +u to leave B (max_B - min_A).
double exitAlong(const Vec3List& a, const Vec3List& b, const Vec3& u) {
  double min_A = kInf, max_B = -kInf;
  for (const Vec3& v : a) min_A = std::min(min_A, u.dot(v));
  for (const Vec3& v : b) max_B = std::max(max_B, u.dot(v));
  return max_B - min_A;
}

// The exact depth: the least exit distance over the facet normals of the hull
// of A - B (the distance from the origin to its boundary), every exit distance
// computed by brute force so that an imprecise facet normal can only overestimate.
double minkowskiDepth(const Vec3List& a, const Vec3List& b) {
  Vec3List difference;
  difference.reserve(a.size() * b.size());
  for (const Vec3& p : a)
    for (const Vec3& q : b) difference.push_back(p - q);
  const ConvexPolyhedron M = ConvexPolyhedron::hull(difference);
  double depth = kInf;
  // Facet normal n of A - B: A leaves along -n by max_A.n - min_B.n.
  for (const Face& f : M.faces()) depth = std::min(depth, exitAlong(a, b, -f.normal));
  return depth;
}

struct Statistics {
  int pairs = 0;
  int bullet_failed = 0;      // Bullet returned no penetration for an overlapping pair
  int bullet_inaccurate = 0;  // |ours - Bullet| > tolerance, the exact reference sides with us
  int normal_ties = 0;        // normals differ, but Bullet's axis has the same exit distance
  int exact_checks = 0;
  double max_depth_diff = 0.0;      // over the pairs where Bullet converged
  double max_exact_diff = 0.0;      // |ours - Minkowski hull reference|
  double max_bullet_error = 0.0;    // worst |Bullet - exact| among the adjudicated
  double max_after_ours = 0.0;      // our depth after moving A by our MTV
  double max_after_bullet = 0.0;    // Bullet's depth after moving A by our MTV
  double min_depth = kInf, max_depth = 0.0;
};

void print(const char* name, const Statistics& s) {
  std::printf(
      "[%s] pairs %d, depth in [%.3g, %.3g] m; max |ours - Bullet| %.3g m; Bullet failed %d, inaccurate %d "
      "(worst Bullet error %.3g m); normal ties %d; exact checks %d, max |ours - exact| %.3g m; after moving A by our "
      "MTV: ours %.3g m, Bullet %.3g m\n",
      name, s.pairs, s.min_depth, s.max_depth, s.max_depth_diff, s.bullet_failed, s.bullet_inaccurate,
      s.max_bullet_error, s.normal_ties, s.exact_checks, s.max_exact_diff, s.max_after_ours, s.max_after_bullet);
}

// Checks one overlapping pair; `exact_sample` also compares with the Minkowski hull.
void checkPair(const Body& a, const Isometry3& X_WA, const Body& b, const Isometry3& X_WB, bool exact_sample,
               Statistics& s, const std::string& label) {
  const Penetration ours = penetration(a.hull, X_WA, b.hull, X_WB);
  ASSERT_TRUE(ours.overlapping()) << label;
  ++s.pairs;
  s.min_depth = std::min(s.min_depth, ours.depth);
  s.max_depth = std::max(s.max_depth, ours.depth);
  const Vec3List va = worldVertices(a.hull, X_WA), vb = worldVertices(b.hull, X_WB);
  // Our depth is attained along our normal (so it can only be an upper bound of the exact depth).
  ASSERT_NEAR(exitAlong(va, vb, ours.normal), ours.depth, 1e-12) << label;

  const BulletAnswer bullet = bulletPenetration(a, X_WA, b, X_WB);
  const double diff = bullet.penetrating ? std::abs(ours.depth - bullet.depth) : kInf;
  const bool agree = diff <= kDepthTolerance;
  if (agree) s.max_depth_diff = std::max(s.max_depth_diff, diff);

  if (!agree || exact_sample) {
    // Adjudicate with the exact reference.
    const double exact = minkowskiDepth(va, vb);
    ++s.exact_checks;
    s.max_exact_diff = std::max(s.max_exact_diff, std::abs(ours.depth - exact));
    ASSERT_NEAR(ours.depth, exact, kExactTolerance) << label;
    if (!agree) {
      if (!bullet.penetrating) {
        ++s.bullet_failed;
      } else {
        ++s.bullet_inaccurate;
        s.max_bullet_error = std::max(s.max_bullet_error, std::abs(bullet.depth - exact));
        // EPA works on an inner polytope of A - B: stopping early underestimates.
        EXPECT_LT(bullet.depth, exact) << label;
      }
      // Why: the same query seeded with other GJK directions (an EPA that
      // converged would not depend on the seed).
      const Vec3 seeds[] = {-ours.normal, Vec3::UnitX()};
      std::printf("  %s: ours %.12f, exact %.12f, Bullet %.12f (status %d); reseeded:", label.c_str(), ours.depth,
                  exact, bullet.depth, bullet.status);
      for (const Vec3& seed : seeds) {
        const BulletAnswer again = bulletPenetration(a, X_WA, b, X_WB, &seed);
        std::printf(" %.12f (status %d)", again.depth, again.status);
      }
      std::printf("\n");
      // Seeded with the answer's direction, Bullet converges to the exact depth:
      // the disagreement is Bullet's (GJK or EPA stopping early), not ours.
      const BulletAnswer reseeded = bulletPenetration(a, X_WA, b, X_WB, &seeds[0]);
      EXPECT_TRUE(reseeded.penetrating) << label;
      EXPECT_NEAR(reseeded.depth, exact, kDepthTolerance) << label;
    }
  }

  // Translating A by our MTV leaves it just touching, by our SAT and by Bullet's.
  Isometry3 X_moved = X_WA;
  X_moved.translation() += ours.depth * ours.normal;
  const double after_ours = penetration(a.hull, X_moved, b.hull, X_WB, SatMode::kAllAxes).depth;
  s.max_after_ours = std::max(s.max_after_ours, std::abs(after_ours));
  EXPECT_LE(std::abs(after_ours), 1e-12) << label;
  const BulletAnswer bullet_after = bulletPenetration(a, X_moved, b, X_WB);
  if (bullet_after.penetrating) {
    s.max_after_bullet = std::max(s.max_after_bullet, bullet_after.depth);
    EXPECT_LE(bullet_after.depth, kDepthTolerance) << label;
  }

  // Normals agree, or Bullet's is an equally short way out (a tie between axes).
  if (agree) {
    EXPECT_NEAR(bullet.normal.dot(bullet.witness_normal), 1.0, 1e-6) << label;
    if (ours.normal.dot(bullet.normal) < 1.0 - kNormalTolerance) {
      ++s.normal_ties;
      EXPECT_NEAR(exitAlong(va, vb, bullet.normal), ours.depth, kDepthTolerance) << label;
    }
  }
}

// Random overlapping placements: B anywhere in a ball about A, kept if they overlap.
// One pair in ten has parallel axes (stacked or side by side), as in real piles.
template <typename Pick>
void runPairs(int count, std::uint64_t seed, Pick pick, Statistics& s, const char* name) {
  test::Random random(seed);
  int made = 0;
  for (int attempt = 0; made < count; ++attempt) {
    const auto [a, b] = pick(random, made);
    const Mat3 R_A = random.rotation();
    const Mat3 R_B = made % 10 == 9 ? Mat3(R_A * Eigen::AngleAxisd(random.uniform(0, 2 * std::numbers::pi),
                                                                   Vec3::UnitZ()).toRotationMatrix())
                                    : random.rotation();
    const Isometry3 X_WA = pose(random.inBall(0.5), R_A);
    const Isometry3 X_WB = pose(X_WA.translation() + random.inBall(0.9 * (a->radius + b->radius)), R_B);
    if (!penetration(a->hull, X_WA, b->hull, X_WB).overlapping()) continue;
    const std::string label = std::string(name) + " #" + std::to_string(made) + " (" + a->kind + " vs " + b->kind + ")";
    checkPair(*a, X_WA, *b, X_WB, made % 50 == 0, s, label);
    if (::testing::Test::HasFatalFailure()) return;
    ++made;
  }
}

std::vector<Body> randomBoxes(test::Random& random, int n) {
  std::vector<Body> bodies;
  for (int i = 0; i < n; ++i)
    bodies.push_back(makeBody(
        "box", ConvexPolyhedron::box({random.uniform(0.05, 1.0), random.uniform(0.05, 1.0), random.uniform(0.05, 1.0)})));
  return bodies;
}
std::vector<Body> randomCylinders(test::Random& random, int n) {
  std::vector<Body> bodies;
  for (int i = 0; i < n; ++i)
    bodies.push_back(
        makeBody("cylinder", ConvexPolyhedron::cylinder(random.uniform(0.05, 0.5), random.uniform(0.1, 1.2), 36)));
  return bodies;
}
std::vector<Body> randomBarrels(test::Random& random, int n) {
  std::vector<Body> bodies;
  for (int i = 0; i < n; ++i) {
    const double r = random.uniform(0.05, 0.4);
    bodies.push_back(makeBody("barrel", ConvexPolyhedron::barrel(r, r * random.uniform(1.05, 1.4),
                                                                 random.uniform(0.1, 1.2), 36)));
  }
  return bodies;
}

TEST(SatReference, BulletConventionOnATrivialCase) {
  // A (unit cube) at x = 0.9 overlaps B (unit cube at the origin) by 0.1: A must move +x.
  // A is turned a quarter about z so that a local-frame normal would show.
  const Body cube = makeBody("box", ConvexPolyhedron::box({1, 1, 1}));
  const Mat3 R_A = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  const Isometry3 X_WA = pose({0.9, 0.05, -0.1}, R_A), X_WB = pose({0, 0, 0}, Mat3::Identity());
  btGjkEpaSolver2::sResults r;
  ASSERT_TRUE(btGjkEpaSolver2::Penetration(cube.bullet.get(), toBullet(X_WA), cube.bullet.get(), toBullet(X_WB),
                                           btVector3(1, 0, 0), r));
  EXPECT_EQ(r.status, btGjkEpaSolver2::sResults::Penetrating);
  EXPECT_NEAR(r.distance, -0.1, 1e-12);  // minus the depth
  // The raw normal is in A's local frame: world +x is A's local -y.
  EXPECT_TRUE(fromBullet(r.normal).isApprox(Vec3(0, -1, 0), 1e-9)) << fromBullet(r.normal).transpose();
  // Witnesses are world points on A and B; w1 - w0 = depth * (direction to move A).
  EXPECT_TRUE((fromBullet(r.witnesses[1]) - fromBullet(r.witnesses[0])).isApprox(Vec3(0.1, 0, 0), 1e-9));
  EXPECT_NEAR(fromBullet(r.witnesses[0]).x(), 0.4, 1e-9);  // A's face x = 0.9 - 0.5
  const BulletAnswer bullet = bulletPenetration(cube, X_WA, cube, X_WB);
  const Penetration ours = penetration(cube.hull, X_WA, cube.hull, X_WB);
  EXPECT_NEAR(bullet.depth, 0.1, 1e-12);
  EXPECT_NEAR(ours.depth, 0.1, 1e-12);
  EXPECT_TRUE(bullet.normal.isApprox(Vec3::UnitX(), 1e-9));
  EXPECT_TRUE(ours.normal.isApprox(Vec3::UnitX(), 1e-12));
  // And the exact reference.
  EXPECT_NEAR(minkowskiDepth(worldVertices(cube.hull, X_WA), worldVertices(cube.hull, X_WB)), 0.1, 1e-12);
}

TEST(SatReference, RandomBoxPairsAgreeWithBulletEpa) {
  test::Random random(20240611);
  const std::vector<Body> boxes = randomBoxes(random, 64);
  Statistics s;
  runPairs(
      10000, 1,
      [&](test::Random& r, int) { return std::pair{&boxes[r.index(64)], &boxes[r.index(64)]}; }, s, "box-box");
  print("box-box", s);
  EXPECT_EQ(s.pairs, 10000);
  EXPECT_LE(s.max_depth_diff, kDepthTolerance);
  // Bullet's own failures stay rare (measured: 2 + 2 of 10000); many would mean we call it wrongly.
  EXPECT_LE(s.bullet_failed + s.bullet_inaccurate, s.pairs / 100);
}

TEST(SatReference, Random36GonPairsAgreeWithBulletEpa) {
  test::Random random(20240612);
  const std::vector<Body> boxes = randomBoxes(random, 16);
  const std::vector<Body> cylinders = randomCylinders(random, 32);
  const std::vector<Body> barrels = randomBarrels(random, 32);
  Statistics s;
  runPairs(
      10000, 2,
      [&](test::Random& r, int k) -> std::pair<const Body*, const Body*> {
        switch (k % 4) {
          case 0: return {&cylinders[r.index(32)], &cylinders[r.index(32)]};
          case 1: return {&barrels[r.index(32)], &barrels[r.index(32)]};
          case 2: return {&cylinders[r.index(32)], &barrels[r.index(32)]};
          default: return {&boxes[r.index(16)], &cylinders[r.index(32)]};
        }
      },
      s, "36-gon");
  print("36-gon", s);
  EXPECT_EQ(s.pairs, 10000);
  EXPECT_LE(s.max_depth_diff, kDepthTolerance);
  // Bullet's own failures stay rare (measured: 7 of 10000); many would mean we call it wrongly.
  EXPECT_LE(s.bullet_failed + s.bullet_inaccurate, s.pairs / 100);
}

// Slivers: a triangle of 2-10 m with a fourth vertex a hair (1e-10 to 1e-3 m)
// off its plane, so two faces lie back to back and their edges' Gauss-map arcs
// span half a turn. fuzz_sat found two such pairs whose depth depended on the
// order of (A, B): a NaN secant let a bound drop the deciding edge pair, and
// a half-turn arc's midpoint taken as m1 + m2 (rounding noise) turned the
// candidate axis off the arc. Both orders must give the Minkowski hull's
// answer, overlapping or apart (the least facet exit either way).
TEST(SatReference, SliversAgreeWithTheMinkowskiHullInBothOrders) {
  test::Random random(20261225);
  // In its own frame a sliver lies in the plane z = 0, its fourth vertex a hair above.
  auto makeSliver = [&](double size) {
    auto inPlane = [&](double radius) { return Vec3(random.uniform(-radius, radius), random.uniform(-radius, radius), 0); };
    Vec3List corners{inPlane(size), inPlane(size), inPlane(size)};
    corners.push_back((corners[0] + corners[1] + corners[2]) / 3.0 + inPlane(0.2 * size) +
                      std::pow(10.0, random.uniform(-10.0, -3.0)) * Vec3::UnitZ());
    return ConvexPolyhedron::hull(corners);
  };
  int overlapping = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double size = random.uniform(2.0, 10.0);
    const ConvexPolyhedron sliver = makeSliver(size);
    Vec3List cloud;
    for (int k = 0; k < 5; ++k) cloud.push_back(random.inBall(size));
    // Half the pairs are two slivers; half of those lie in parallel planes a
    // little apart (both Gauss maps then have half-turn arcs about one axis).
    const bool two = trial % 2 == 1, parallel = trial % 4 == 1;
    const ConvexPolyhedron other = two ? makeSliver(size) : ConvexPolyhedron::hull(cloud);
    const Isometry3 X_WA = pose(random.inBall(size), random.rotation());
    const Isometry3 X_WB =
        parallel ? pose(X_WA * Vec3(random.uniform(-size, size), random.uniform(-size, size), random.uniform(-0.1, 0.1)),
                        X_WA.linear())
                 : pose(random.inBall(size), random.rotation());
    const double ab = penetration(sliver, X_WA, other, X_WB, SatMode::kAllAxes).depth;
    const double ba = penetration(other, X_WB, sliver, X_WA, SatMode::kAllAxes).depth;
    const double exact = minkowskiDepth(worldVertices(sliver, X_WA), worldVertices(other, X_WB));
    ASSERT_NEAR(ab, exact, kExactTolerance * size) << trial;
    ASSERT_NEAR(ba, exact, kExactTolerance * size) << trial;
    overlapping += exact > 0.0 ? 1 : 0;
  }
  EXPECT_GT(overlapping, 200);
  EXPECT_LT(overlapping, 3800);
}

}  // namespace
}  // namespace unpile
