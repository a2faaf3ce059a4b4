// Penetration queries: our SAT depth of penetration (thesis Alg. 4.1) next to
// Bullet's GJK/EPA (btGjkEpaSolver2::Penetration, double build, margin 0) on
// the SAME fixed sets of 1024 random pose pairs, in the same run.
//
//   BM_Sat/<set>      one SAT query per iteration (Time = ns per query)
//   BM_Epa/<set>      one Bullet query per iteration on the same pairs
//   BM_Compare/<set>  both over all 1024 pairs per iteration, one after the other,
//                     with counters sat_ns, epa_ns (thread CPU time per query) and
//                     epa_over_sat (> 1: SAT faster)
//
// Sets: overlapping box-box, cylinder-cylinder, barrel-barrel (36-gons) and
// box-cylinder, placed at random (often deep) and again at shallow depths of at
// most 2 cm (as in pose refinement); separated box-box and barrel-barrel
// (early exit; Bullet stops after GJK); and overlapping upright cylinders.
// Bullet's boxes are btBoxShape (its fastest box support); the 36-gons are
// btConvexHullShape of exactly our vertices. Results: docs/benchmarks.md.
#include <unpile/geometry/sat.hpp>

#include "../tests/common/random.hpp"
#include "thread_cpu_clock.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace unpile {
namespace {

constexpr int kPairs = 1024;

using test::Random;  // the tests' random cases (tests/common/random.hpp)

struct Body {
  ConvexPolyhedron hull;
  std::unique_ptr<btConvexShape> bullet;
  double radius = 0.0;
};

Body boxBody(const Vec3& size) {
  Body body{ConvexPolyhedron::box(size), std::make_unique<btBoxShape>(btVector3(size.x() / 2, size.y() / 2, size.z() / 2)),
            0.5 * size.norm()};
  body.bullet->setMargin(0.0);  // btBoxShape keeps its outer extents
  return body;
}

Body hullBody(ConvexPolyhedron hull) {
  auto shape = std::make_unique<btConvexHullShape>();
  double radius = 0.0;
  for (const Vec3& v : hull.vertices()) {
    shape->addPoint(btVector3(v.x(), v.y(), v.z()), false);
    radius = std::max(radius, v.norm());
  }
  shape->recalcLocalAabb();
  shape->setMargin(0.0);
  return Body{std::move(hull), std::move(shape), radius};
}

btTransform toBullet(const Isometry3& X) {
  const Mat3& R = X.linear();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                     btVector3(X.translation().x(), X.translation().y(), X.translation().z()));
}

struct Pair {
  const Body* a;
  const Body* b;
  Isometry3 X_WA, X_WB;
  btTransform bt_A, bt_B;
  btVector3 guess;  // B's centre relative to A's, in A's frame (where Bullet's GJK runs)
};

struct PairSet {
  std::vector<Body> bodies_A, bodies_B;
  std::vector<Pair> pairs;
};

enum class Kind { kBox, kCylinder, kBarrel };

std::vector<Body> makeBodies(Kind kind, Random& random, int n) {
  std::vector<Body> bodies;
  for (int i = 0; i < n; ++i) {
    switch (kind) {
      case Kind::kBox:
        bodies.push_back(boxBody({random.uniform(0.1, 1.0), random.uniform(0.1, 1.0), random.uniform(0.1, 1.0)}));
        break;
      case Kind::kCylinder:
        bodies.push_back(hullBody(ConvexPolyhedron::cylinder(random.uniform(0.1, 0.5), random.uniform(0.2, 1.2), 36)));
        break;
      case Kind::kBarrel: {
        const double r = random.uniform(0.1, 0.4);
        bodies.push_back(
            hullBody(ConvexPolyhedron::barrel(r, r * random.uniform(1.05, 1.4), random.uniform(0.2, 1.2), 36)));
        break;
      }
    }
  }
  return bodies;
}

enum class Placement {
  kOverlapping,  // B's centre uniform in a ball about A's of 0.9 x (sum of circumradii): often deep
  kShallow,      // then A moved back along the MTV to a depth uniform in (0, 2 cm], as in pose refinement
  kApart,        // apart, with overlapping bounding boxes (no trivial AABB reject)
};

// 1024 pose pairs drawn from 16 random shapes of each kind; `upright` turns
// them about the vertical only (as cylinders stand in a pile), where many
// faces and edges of A and B are parallel.
PairSet makeSet(Kind kind_A, Kind kind_B, Placement placement, std::uint64_t seed, bool upright = false) {
  Random random(seed);
  PairSet set;
  set.bodies_A = makeBodies(kind_A, random, 16);
  set.bodies_B = makeBodies(kind_B, random, 16);
  const bool overlapping = placement != Placement::kApart;
  while (static_cast<int>(set.pairs.size()) < kPairs) {
    const Body& a = set.bodies_A[random.index(16)];
    const Body& b = set.bodies_B[random.index(16)];
    Isometry3 X_WA = Isometry3::Identity(), X_WB = Isometry3::Identity();
    const auto orientation = [&] {
      return upright ? Mat3(Eigen::AngleAxisd(random.uniform(0, 2 * std::numbers::pi), Vec3::UnitZ()))
                     : random.rotation();
    };
    X_WA.linear() = orientation();
    X_WB.linear() = orientation();
    X_WA.translation() = random.inBall(1.0);
    const double reach = a.radius + b.radius;
    X_WB.translation() = X_WA.translation() + random.inBall(overlapping ? 0.9 * reach : 1.5 * reach);
    const Penetration p = penetration(a.hull, X_WA, b.hull, X_WB);
    if (p.overlapping() != overlapping) continue;
    if (!overlapping && !a.hull.aabb(X_WA).overlaps(b.hull.aabb(X_WB))) continue;
    if (placement == Placement::kShallow) {
      // Moving A by t along the MTV lowers the depth by exactly t.
      const double target = 0.02 * (1.0 - random.uniform());
      if (p.depth < target) continue;
      X_WA.translation() += (p.depth - target) * p.normal;
    }
    const Vec3 g = X_WA.linear().transpose() * (X_WB.translation() - X_WA.translation());
    set.pairs.push_back({&a, &b, X_WA, X_WB, toBullet(X_WA), toBullet(X_WB), btVector3(g.x(), g.y(), g.z())});
  }
  return set;
}

#define UNPILE_PAIR_SET(name, ...)                  \
  const PairSet& name() {                           \
    static const PairSet s = makeSet(__VA_ARGS__);  \
    return s;                                       \
  }
UNPILE_PAIR_SET(boxBox, Kind::kBox, Kind::kBox, Placement::kOverlapping, 1)
UNPILE_PAIR_SET(cylCyl, Kind::kCylinder, Kind::kCylinder, Placement::kOverlapping, 2)
UNPILE_PAIR_SET(barrelBarrel, Kind::kBarrel, Kind::kBarrel, Placement::kOverlapping, 3)
UNPILE_PAIR_SET(boxCyl, Kind::kBox, Kind::kCylinder, Placement::kOverlapping, 4)
UNPILE_PAIR_SET(boxBoxShallow, Kind::kBox, Kind::kBox, Placement::kShallow, 7)
UNPILE_PAIR_SET(cylCylShallow, Kind::kCylinder, Kind::kCylinder, Placement::kShallow, 8)
UNPILE_PAIR_SET(barrelBarrelShallow, Kind::kBarrel, Kind::kBarrel, Placement::kShallow, 9)
UNPILE_PAIR_SET(boxBoxApart, Kind::kBox, Kind::kBox, Placement::kApart, 5)
UNPILE_PAIR_SET(barrelBarrelApart, Kind::kBarrel, Kind::kBarrel, Placement::kApart, 6)
UNPILE_PAIR_SET(cylCylUpright, Kind::kCylinder, Kind::kCylinder, Placement::kOverlapping, 10, true)

inline double sat(const Pair& p) { return penetration(p.a->hull, p.X_WA, p.b->hull, p.X_WB).depth; }

inline double epa(const Pair& p) {
  btGjkEpaSolver2::sResults r;
  btGjkEpaSolver2::Penetration(p.a->bullet.get(), p.bt_A, p.b->bullet.get(), p.bt_B, p.guess, r);
  return -r.distance;
}

void BM_Sat(benchmark::State& state, const PairSet& (*set)()) {
  const std::vector<Pair>& pairs = set().pairs;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sat(pairs[i]));
    i = (i + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Epa(benchmark::State& state, const PairSet& (*set)()) {
  const std::vector<Pair>& pairs = set().pairs;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(epa(pairs[i]));
    i = (i + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

// Both methods over the whole set per iteration, so the ratio comes from one run.
void BM_Compare(benchmark::State& state, const PairSet& (*set)()) {
  const std::vector<Pair>& pairs = set().pairs;
  double sat_seconds = 0.0, epa_seconds = 0.0;
  for (auto _ : state) {
    const double t0 = bench::threadCpuSeconds();
    for (const Pair& p : pairs) benchmark::DoNotOptimize(sat(p));
    const double t1 = bench::threadCpuSeconds();
    for (const Pair& p : pairs) benchmark::DoNotOptimize(epa(p));
    const double t2 = bench::threadCpuSeconds();
    sat_seconds += t1 - t0;
    epa_seconds += t2 - t1;
  }
  const double queries = static_cast<double>(state.iterations()) * static_cast<double>(pairs.size());
  state.counters["sat_ns"] = 1e9 * sat_seconds / queries;
  state.counters["epa_ns"] = 1e9 * epa_seconds / queries;
  state.counters["epa_over_sat"] = epa_seconds / sat_seconds;
}

#define UNPILE_SAT_BENCH(name)                   \
  BENCHMARK_CAPTURE(BM_Sat, name, &name);        \
  BENCHMARK_CAPTURE(BM_Epa, name, &name);        \
  BENCHMARK_CAPTURE(BM_Compare, name, &name)->Unit(benchmark::kMicrosecond)

UNPILE_SAT_BENCH(boxBox);
UNPILE_SAT_BENCH(cylCyl);
UNPILE_SAT_BENCH(barrelBarrel);
UNPILE_SAT_BENCH(boxCyl);
UNPILE_SAT_BENCH(boxBoxShallow);
UNPILE_SAT_BENCH(cylCylShallow);
UNPILE_SAT_BENCH(barrelBarrelShallow);
UNPILE_SAT_BENCH(boxBoxApart);
UNPILE_SAT_BENCH(barrelBarrelApart);
UNPILE_SAT_BENCH(cylCylUpright);

}  // namespace
}  // namespace unpile
