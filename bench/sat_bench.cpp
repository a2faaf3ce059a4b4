// Penetration queries: our SAT depth of penetration (thesis Alg. 4.1) next to
// Bullet's GJK/EPA (btGjkEpaSolver2::Penetration, double build, margin 0) on
// the SAME fixed sets of 1024 random pose pairs, in the same run.
//
//   BM_Sat/<set>      one SAT query per iteration (Time = ns per query)
//   BM_Epa/<set>      one Bullet query per iteration on the same pairs
//   BM_Compare/<set>  both over all 1024 pairs per iteration, interleaved, with
//                     counters sat_ns, epa_ns (per query) and epa_over_sat (> 1: SAT faster)
//
// Sets: overlapping box-box, cylinder-cylinder, barrel-barrel (36-gons) and
// box-cylinder; separated box-box and barrel-barrel (early exit; Bullet stops after GJK).
// Bullet's boxes are btBoxShape (its fastest box support); the 36-gons are
// btConvexHullShape of exactly our vertices. Results: docs/benchmarks.md.
#include <unpile/geometry/sat.hpp>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace unpile {
namespace {

constexpr int kPairs = 1024;

// Deterministic random numbers (the standard distributions are implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int index(int n) { return static_cast<int>(uniform() * n); }
  double gaussian() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  Mat3 rotation() {
    Quat q(gaussian(), gaussian(), gaussian(), gaussian());
    q.normalize();
    return q.toRotationMatrix();
  }
  Vec3 inBall(double radius) {
    for (;;) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.squaredNorm() <= 1.0) return radius * v;
    }
  }

 private:
  std::mt19937_64 engine_;
};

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

// 1024 pose pairs drawn from 16 random shapes of each kind, all overlapping or all apart.
PairSet makeSet(Kind kind_A, Kind kind_B, bool overlapping, std::uint64_t seed) {
  Random random(seed);
  PairSet set;
  set.bodies_A = makeBodies(kind_A, random, 16);
  set.bodies_B = makeBodies(kind_B, random, 16);
  while (static_cast<int>(set.pairs.size()) < kPairs) {
    const Body& a = set.bodies_A[random.index(16)];
    const Body& b = set.bodies_B[random.index(16)];
    Isometry3 X_WA = Isometry3::Identity(), X_WB = Isometry3::Identity();
    X_WA.linear() = random.rotation();
    X_WB.linear() = random.rotation();
    X_WA.translation() = random.inBall(1.0);
    const double reach = a.radius + b.radius;
    X_WB.translation() = X_WA.translation() + random.inBall(overlapping ? 0.9 * reach : 1.5 * reach);
    // Separated pairs: apart, but with overlapping bounding boxes (no trivial AABB reject).
    const Penetration p = penetration(a.hull, X_WA, b.hull, X_WB);
    if (p.overlapping() != overlapping) continue;
    if (!overlapping && !a.hull.aabb(X_WA).overlaps(b.hull.aabb(X_WB))) continue;
    const Vec3 g = X_WA.linear().transpose() * (X_WB.translation() - X_WA.translation());
    set.pairs.push_back({&a, &b, X_WA, X_WB, toBullet(X_WA), toBullet(X_WB), btVector3(g.x(), g.y(), g.z())});
  }
  return set;
}

const PairSet& boxBox() { static const PairSet s = makeSet(Kind::kBox, Kind::kBox, true, 1); return s; }
const PairSet& cylCyl() { static const PairSet s = makeSet(Kind::kCylinder, Kind::kCylinder, true, 2); return s; }
const PairSet& barrelBarrel() { static const PairSet s = makeSet(Kind::kBarrel, Kind::kBarrel, true, 3); return s; }
const PairSet& boxCyl() { static const PairSet s = makeSet(Kind::kBox, Kind::kCylinder, true, 4); return s; }
const PairSet& boxBoxApart() { static const PairSet s = makeSet(Kind::kBox, Kind::kBox, false, 5); return s; }
const PairSet& barrelBarrelApart() { static const PairSet s = makeSet(Kind::kBarrel, Kind::kBarrel, false, 6); return s; }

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
  using Clock = std::chrono::steady_clock;
  const std::vector<Pair>& pairs = set().pairs;
  double sat_seconds = 0.0, epa_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (const Pair& p : pairs) benchmark::DoNotOptimize(sat(p));
    const auto t1 = Clock::now();
    for (const Pair& p : pairs) benchmark::DoNotOptimize(epa(p));
    const auto t2 = Clock::now();
    sat_seconds += std::chrono::duration<double>(t1 - t0).count();
    epa_seconds += std::chrono::duration<double>(t2 - t1).count();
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
UNPILE_SAT_BENCH(boxBoxApart);
UNPILE_SAT_BENCH(barrelBarrelApart);

}  // namespace
}  // namespace unpile
