// Randomised cross-check of contact regions (thesis §5.2.1) against a brute-force
// reference that shares no code with src/contacts or the separating axis test:
//
//  * the separating plane: every face normal of both hulls and every cross product
//    of two hull edges (from ConvexPolyhedron::edges, no de-duplication, no fast
//    path, no early exit), each axis in both orientations, depth = max_B n.b -
//    min_A n.a by a scan over all posed vertices; the normal is the axis of least
//    depth (largest gap when apart);
//  * each object's feature: its vertices within the contact tolerance of its
//    extreme plane, projected with an orthonormal basis of our own; its dimension
//    from the diameter and the largest distance from the diameter's line; a 2D
//    polygon as the half-planes of every vertex pair that has all vertices on one
//    side (O(k^3), no hull algorithm);
//  * the region: polygon against polygon by scanline rasterisation (exact in x,
//    midpoint rule over kRows rows in y), a segment against a polygon by clipping
//    its parameter against every half-plane, two segments by solving for their
//    crossing, a vertex against a polygon by half-plane tests.
//
// Pairs are boxes of random sizes with random yaw and small tilts, placed to touch
// face-to-face (on any face), edge-to-face, vertex-to-face and in random
// orientations pushed together (edge-edge and everything else), and upright or
// lying cylinders and barrels on boxes and on each other; gaps and penetrations
// lie within the tolerance, some pairs are apart by more. Pairs whose answer hinges
// on a rounding-level coincidence (a vertex within kBorderMargin of the tolerance,
// two distinct axes within kTieMargin, a region at the size of the 2D epsilon) are
// counted as ambiguous and not compared; they must stay rare.
#include <unpile/contacts/contacts.hpp>
#include <unpile/geometry/tolerances.hpp>

#include "../common/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace unpile {
namespace {

using std::numbers::pi;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kContactTolerance = ContactOptions{}.tolerance;  // 5 mm, the default
constexpr double kNormalTolerance = 1e-9;   // |n - n_ref| when the reference axis is unique
constexpr double kGapTolerance = 1e-9;      // m, production gap against the reference
constexpr double kTieMargin = 1e-9;         // m: distinct axes closer in depth are tied
constexpr double kBorderMargin = 1e-9;      // m: a vertex this close to the tolerance band's edge is ambiguous
constexpr double kAreaTolerance = 2e-6;     // m^2 (2 mm^2): rasterisation error + the 1e-7 m 2D epsilon
constexpr double kPointTolerance = 1e-6;    // m, region vertices against the reference
constexpr double kClearance = 1e-6;         // m: a region decided by less is ambiguous
constexpr int kRows = 8000;                 // scanlines per polygon-polygon region

Isometry3 pose(const Mat3& R, const Vec3& p) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Vec3List worldVertices(const ConvexPolyhedron& hull, const Isometry3& X) {
  Vec3List v;
  for (const Vec3& p : hull.vertices()) v.push_back(X * p);
  return v;
}

double minAlong(const Vec3List& v, const Vec3& n) {
  double m = kInf;
  for (const Vec3& p : v) m = std::min(m, n.dot(p));
  return m;
}
double maxAlong(const Vec3List& v, const Vec3& n) {
  double m = -kInf;
  for (const Vec3& p : v) m = std::max(m, n.dot(p));
  return m;
}

// ---- reference separating plane -------------------------------------------------

struct ReferenceAxis {
  Vec3 normal;             // from B towards A
  double depth = kInf;     // > 0 overlapping, < 0 apart by -depth
  double runner_up = kInf; // least depth over the axes not parallel to `normal`
};

double depthAlong(const Vec3List& A, const Vec3List& B, const Vec3& n) { return maxAlong(B, n) - minAlong(A, n); }

ReferenceAxis referenceAxis(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                            const Isometry3& X_WB) {
  const Vec3List va = worldVertices(A, X_WA), vb = worldVertices(B, X_WB);
  Vec3List axes;
  for (const Face& f : A.faces()) axes.push_back(X_WA.linear() * f.normal);
  for (const Face& f : B.faces()) axes.push_back(X_WB.linear() * f.normal);
  Vec3List ea, eb;
  for (auto [i, j] : A.edges()) ea.push_back((va[j] - va[i]).normalized());
  for (auto [i, j] : B.edges()) eb.push_back((vb[j] - vb[i]).normalized());
  for (const Vec3& a : ea)
    for (const Vec3& b : eb) {
      const Vec3 c = a.cross(b);
      if (c.norm() > kParallelEdgeSine) axes.push_back(c.normalized());
    }
  std::vector<std::pair<double, Vec3>> scored;
  for (const Vec3& d : axes)
    for (const Vec3& n : {d, Vec3(-d)}) scored.emplace_back(depthAlong(va, vb, n), n);
  ReferenceAxis r;
  for (const auto& [depth, n] : scored)
    if (depth < r.depth) { r.depth = depth; r.normal = n; }
  for (const auto& [depth, n] : scored)
    if (n.cross(r.normal).norm() > 1e-6) r.runner_up = std::min(r.runner_up, depth);
  return r;
}

// ---- reference features and regions in the plane --------------------------------

struct HalfPlane {
  Vec2 a;    // outward normal (not normalised)
  double c;  // inside: a . q <= c
};

struct Feature {
  std::vector<Vec2> points;
  int dim = 0;
  Vec2 p0, p1;                    // dim 0: p0; dim 1: the two ends
  std::vector<HalfPlane> planes;  // dim 2
};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Feature makeFeature(std::vector<Vec2> points) {
  Feature f;
  f.points = std::move(points);
  const auto& P = f.points;
  double diameter = -1.0;
  for (size_t i = 0; i < P.size(); ++i)
    for (size_t j = i; j < P.size(); ++j)
      if ((P[j] - P[i]).norm() > diameter) { diameter = (P[j] - P[i]).norm(); f.p0 = P[i]; f.p1 = P[j]; }
  if (diameter <= 1e-7) { f.dim = 0; return f; }
  double off_line = 0.0;
  for (const Vec2& q : P) off_line = std::max(off_line, std::abs(cross2(f.p1 - f.p0, q - f.p0)) / diameter);
  if (off_line <= 1e-7) { f.dim = 1; return f; }
  f.dim = 2;
  for (size_t i = 0; i < P.size(); ++i)
    for (size_t j = 0; j < P.size(); ++j) {
      const Vec2 d = P[j] - P[i];
      if (d.norm() <= 1e-9) continue;
      bool supporting = true;
      for (const Vec2& q : P)
        if (cross2(d, q - P[i]) / d.norm() < -1e-9) { supporting = false; break; }
      if (!supporting) continue;
      const Vec2 outward(d.y(), -d.x());  // the right-hand side of i -> j is outside
      f.planes.push_back({outward, outward.dot(P[i])});
    }
  return f;
}

// Least slack of q over the polygon's half-planes (m; negative: outside).
double slack(const Feature& f, const Vec2& q) {
  double s = kInf;
  for (const HalfPlane& h : f.planes) s = std::min(s, (h.c - h.a.dot(q)) / h.a.norm());
  return s;
}

std::pair<double, double> yRange(const Feature& f) {
  double lo = kInf, hi = -kInf;
  for (const Vec2& q : f.points) { lo = std::min(lo, q.y()); hi = std::max(hi, q.y()); }
  return {lo, hi};
}

// Area of the intersection of two polygons by scanlines.
double rasterArea(const Feature& f, const Feature& g) {
  const auto [lo_f, hi_f] = yRange(f);
  const auto [lo_g, hi_g] = yRange(g);
  const double lo = std::max(lo_f, lo_g), hi = std::min(hi_f, hi_g);
  if (hi <= lo) return 0.0;
  const double dy = (hi - lo) / kRows;
  double area = 0.0;
  for (int i = 0; i < kRows; ++i) {
    const double y = lo + (i + 0.5) * dy;
    double x_lo = -kInf, x_hi = kInf;
    for (const Feature* set : {&f, &g})
      for (const HalfPlane& h : set->planes) {
        const double rhs = h.c - h.a.y() * y;
        if (std::abs(h.a.x()) < 1e-15) {
          if (rhs < 0) x_hi = -kInf;
        } else if (h.a.x() > 0) {
          x_hi = std::min(x_hi, rhs / h.a.x());
        } else {
          x_lo = std::max(x_lo, rhs / h.a.x());
        }
      }
    if (x_hi > x_lo) area += (x_hi - x_lo) * dy;
  }
  return area;
}

// Two polygons separated by more than kClearance (a supporting line of one has
// the whole other one that far outside: the 2D separating axis theorem).
bool clearlyApart(const Feature& f, const Feature& g) {
  for (const auto& [p, q] : {std::pair{&f, &g}, std::pair{&g, &f}})
    for (const HalfPlane& h : p->planes)
      if (std::all_of(q->points.begin(), q->points.end(),
                      [&](const Vec2& x) { return h.a.dot(x) - h.c > kClearance * h.a.norm(); }))
        return true;
  return false;
}

// The parameter range of p0 + t (p1 - p0), t in [0, 1], inside the polygon grown
// by `margin` (m; negative: shrunk). Empty when first > second.
std::pair<double, double> clipSegment(const Vec2& p0, const Vec2& p1, const Feature& polygon, double margin) {
  double t_lo = 0.0, t_hi = 1.0;
  for (const HalfPlane& h : polygon.planes) {
    const double base = h.c + margin * h.a.norm() - h.a.dot(p0), rate = h.a.dot(p1 - p0);  // inside: rate t <= base
    if (std::abs(rate) < 1e-15) {
      if (base < 0) return {1.0, 0.0};
    } else if (rate > 0) {
      t_hi = std::min(t_hi, base / rate);
    } else {
      t_lo = std::max(t_lo, base / rate);
    }
  }
  return {t_lo, t_hi};
}

// What the reference expects: a type (or no contact), its region in 2D and, for
// polygons, the area; `ambiguous` when a rounding-level margin decides.
struct Expected {
  bool ambiguous = false;
  std::optional<ContactType> type;
  std::vector<Vec2> region;  // segment ends or the point
  double area = 0.0;
  const Feature* polygon_a = nullptr;
  const Feature* polygon_b = nullptr;
};

Expected expectedRegion(const Feature& fa, const Feature& fb) {
  Expected e;
  const Feature* lo = &fa;  // the feature of lower dimension
  const Feature* hi = &fb;
  if (lo->dim > hi->dim) std::swap(lo, hi);
  if (lo->dim == 2) {  // polygon against polygon
    e.area = rasterArea(fa, fb);
    e.polygon_a = &fa;
    e.polygon_b = &fb;
    if (e.area > kAreaTolerance) e.type = ContactType::kFaceFace;
    else if (!clearlyApart(fa, fb)) e.ambiguous = true;  // touching polygons, slivers: the 2D epsilon decides
    return e;
  }
  if (lo->dim == 1 && hi->dim == 2) {  // a segment on a face
    const double length = (lo->p1 - lo->p0).norm();
    const auto [s0, s1] = clipSegment(lo->p0, lo->p1, *hi, -kClearance);  // polygon shrunk by the clearance
    const auto [w0, w1] = clipSegment(lo->p0, lo->p1, *hi, kClearance);   // and grown
    if ((s1 - s0) * length > kClearance) {
      const auto [t0, t1] = clipSegment(lo->p0, lo->p1, *hi, 0.0);
      e.type = ContactType::kEdgeFace;
      e.region = {lo->p0 + t0 * (lo->p1 - lo->p0), lo->p0 + t1 * (lo->p1 - lo->p0)};
    } else if (w1 >= w0) {
      e.ambiguous = true;
    }
    return e;
  }
  if (lo->dim == 1 && hi->dim == 1) {  // two edges
    const Vec2 d1 = lo->p1 - lo->p0, d2 = hi->p1 - hi->p0;
    const double denominator = cross2(d1, d2);
    if (std::abs(denominator) <= 1e-6 * d1.norm() * d2.norm()) {
      e.ambiguous = true;  // (anti)parallel edges in the plane: too rare to model here
      return e;
    }
    const double t = cross2(hi->p0 - lo->p0, d2) / denominator, s = cross2(hi->p0 - lo->p0, d1) / denominator;
    const double margin_t = kClearance / d1.norm(), margin_s = kClearance / d2.norm();
    const bool inside = t > margin_t && t < 1 - margin_t && s > margin_s && s < 1 - margin_s;
    const bool outside = t < -margin_t || t > 1 + margin_t || s < -margin_s || s > 1 + margin_s;
    if (inside) {
      e.type = ContactType::kEdgeEdge;
      e.region = {lo->p0 + t * d1};
    } else if (!outside) {
      e.ambiguous = true;
    }
    return e;
  }
  if (lo->dim == 0 && hi->dim == 2) {  // a vertex on a face
    const double s = slack(*hi, lo->p0);
    if (s > kClearance) {
      e.type = ContactType::kVertexFace;
      e.region = {lo->p0};
    } else if (s > -kClearance) {
      e.ambiguous = true;
    }
    return e;
  }
  return e;  // vertex-vertex, vertex-edge: unstable, no contact
}

double polygonArea(const Vec3List& points, const Vec3& normal) {
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < points.size(); ++i) sum += points[i].cross(points[(i + 1) % points.size()]);
  return 0.5 * sum.dot(normal);
}

// ---- the comparison ---------------------------------------------------------------

struct Tally {
  std::map<std::string, int> by_outcome;  // production type or "none"
  std::map<std::string, int> by_scenario;
  int compared = 0, ambiguous = 0;
};

// Compares contactBetween(A, B) with the reference; returns false when ambiguous.
bool check(const std::string& scenario, const ConvexPolyhedron& A, const Isometry3& X_WA,
           const ConvexPolyhedron& B, const Isometry3& X_WB, Tally& tally) {
  SCOPED_TRACE(scenario + " #" + std::to_string(tally.by_scenario[scenario]));
  ++tally.by_scenario[scenario];
  const ContactOptions options;
  const double tol = options.tolerance;
  const std::optional<Contact> c = contactBetween(A, X_WA, B, X_WB, options);
  const ReferenceAxis axis = referenceAxis(A, X_WA, B, X_WB);
  const Vec3List va = worldVertices(A, X_WA), vb = worldVertices(B, X_WB);
  auto ambiguous = [&] { ++tally.ambiguous; return false; };

  if (std::abs(-axis.depth - tol) < kBorderMargin) return ambiguous();
  if (-axis.depth > tol) {  // apart by more than the tolerance
    EXPECT_FALSE(c.has_value()) << "gap " << -axis.depth;
    ++tally.compared;
    ++tally.by_outcome["none"];
    return true;
  }

  // The normal: equal to the reference axis when that one is unique, otherwise
  // one of the tied optimal axes.
  Vec3 n = axis.normal;
  const bool unique = axis.runner_up - axis.depth >= kTieMargin;
  if (c) {
    if (unique) {
      EXPECT_LE((c->normal - axis.normal).norm(), kNormalTolerance)
          << "normal " << c->normal.transpose() << " reference " << axis.normal.transpose();
    } else {
      EXPECT_LE(std::abs(depthAlong(va, vb, c->normal) - axis.depth), kTieMargin);
      n = c->normal;
    }
  } else if (!unique) {
    return ambiguous();
  }

  // Features along n.
  const double min_A = minAlong(va, n), max_B = maxAlong(vb, n);
  const Vec3 helper = std::abs(n.z()) < 0.5 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 t1 = (helper - helper.dot(n) * n).normalized(), t2 = n.cross(t1);
  std::vector<Vec2> pa, pb;
  for (const Vec3& p : va) {
    const double h = n.dot(p) - min_A;
    if (std::abs(h - tol) < kBorderMargin) return ambiguous();
    if (h <= tol) pa.emplace_back(t1.dot(p), t2.dot(p));
  }
  for (const Vec3& p : vb) {
    const double h = max_B - n.dot(p);
    if (std::abs(h - tol) < kBorderMargin) return ambiguous();
    if (h <= tol) pb.emplace_back(t1.dot(p), t2.dot(p));
  }
  const Feature fa = makeFeature(pa), fb = makeFeature(pb);
  const Expected e = expectedRegion(fa, fb);
  if (e.ambiguous) return ambiguous();

  ++tally.compared;
  ++tally.by_outcome[c ? toString(c->type) : "none"];
  if (!e.type) {
    EXPECT_FALSE(c.has_value()) << "unexpected " << toString(c->type) << " contact";
    return true;
  }
  if (!c) {
    ADD_FAILURE() << "missing " << toString(*e.type) << " contact";
    return true;
  }
  EXPECT_EQ(c->type, *e.type);
  EXPECT_NEAR(c->gap, min_A - max_B, kGapTolerance);
  const double offset = 0.5 * (min_A + max_B);
  for (const Vec3& p : c->points) EXPECT_NEAR(n.dot(p), offset, 1e-9) << "region point off the mid plane";
  auto to3d = [&](const Vec2& q) -> Vec3 { return offset * n + q.x() * t1 + q.y() * t2; };
  auto to2d = [&](const Vec3& p) { return Vec2(t1.dot(p), t2.dot(p)); };

  if (*e.type == ContactType::kFaceFace) {
    if (c->points.size() < 3) {
      ADD_FAILURE() << "polygon with " << c->points.size() << " points";
      return true;
    }
    const double area = polygonArea(c->points, n);
    EXPECT_GT(area, 0.0) << "polygon not counter-clockwise about the normal";
    EXPECT_NEAR(area, e.area, kAreaTolerance);
    for (const Vec3& p : c->points) {  // every region vertex lies in both features
      EXPECT_GE(slack(*e.polygon_a, to2d(p)), -kPointTolerance);
      EXPECT_GE(slack(*e.polygon_b, to2d(p)), -kPointTolerance);
    }
  } else {
    if (c->points.size() != e.region.size()) {
      ADD_FAILURE() << c->points.size() << " region points, reference " << e.region.size();
      return true;
    }
    if (e.region.size() == 2) {
      const Vec3 r0 = to3d(e.region[0]), r1 = to3d(e.region[1]);
      const bool same = (c->points[0] - r0).norm() <= kPointTolerance && (c->points[1] - r1).norm() <= kPointTolerance;
      const bool swapped =
          (c->points[0] - r1).norm() <= kPointTolerance && (c->points[1] - r0).norm() <= kPointTolerance;
      EXPECT_TRUE(same || swapped) << "segment " << c->points[0].transpose() << " | " << c->points[1].transpose()
                                   << " reference " << r0.transpose() << " | " << r1.transpose();
    } else {
      EXPECT_LE((c->points[0] - to3d(e.region[0])).norm(), kPointTolerance);
    }
  }
  return true;
}

// ---- scenarios ----------------------------------------------------------------

// A posed at rotation R_A, its centroid at `anchor`, then moved along n so that its
// lowest vertex along n is `gap` above B's highest.
Isometry3 placeAgainst(const ConvexPolyhedron& A, const Mat3& R_A, const ConvexPolyhedron& B, const Isometry3& X_WB,
                       const Vec3& n, const Vec3& anchor, double gap) {
  Isometry3 X = pose(R_A, anchor - R_A * A.centroid());
  const double shift = gap - (minAlong(worldVertices(A, X), n) - maxAlong(worldVertices(B, X_WB), n));
  X.translation() += shift * n;
  return X;
}

double gapTarget(test::Random& rng) {
  if (rng.chance(0.12)) return rng.uniform(1.05, 2.0) * kContactTolerance;  // apart: no contact
  if (rng.chance(0.1)) return 0.0;                                           // exactly touching
  return rng.uniform(-0.9, 0.9) * kContactTolerance;
}

ConvexPolyhedron randomBox(test::Random& rng) {
  return ConvexPolyhedron::box(Vec3(rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8)));
}

ConvexPolyhedron randomRound(test::Random& rng, bool& barrel, double& radius, double& height) {
  const int segments = std::vector<int>{12, 24, 36, 36}[rng.index(4)];
  radius = rng.uniform(0.12, 0.35);
  height = rng.uniform(0.3, 0.9);
  barrel = rng.chance(0.5);
  if (barrel) return ConvexPolyhedron::barrel(radius, radius * rng.uniform(1.1, 1.3), height, segments);
  return ConvexPolyhedron::cylinder(radius, height, segments);
}

Isometry3 lowerBox(test::Random& rng) { return pose(rng.tilt(3 * pi / 180) * rng.yaw(), Vec3(rng.uniform(-1, 1), 0, 0)); }

TEST(ContactReference, RandomTouchingPairsMatchBruteForce) {
  test::Random rng(20160517);
  Tally tally;

  // Box on any face of a box, aligned up to a tiny tilt, overlapping fully or partly.
  for (int i = 0; i < 160; ++i) {
    const ConvexPolyhedron B = randomBox(rng), A = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const int k = rng.index(3);
    const double sign = rng.chance(0.5) ? 1.0 : -1.0;
    const Vec3 half_B = B.localAabb().max;
    const Vec3 n_local = sign * Vec3::Unit(k);
    const Vec3 n = X_WB.linear() * n_local;
    Vec3 face_point = half_B.cwiseProduct(n_local);
    for (int j = 0; j < 3; ++j)
      if (j != k) face_point[j] = rng.uniform(-1.0, 1.0) * (half_B[j] + 0.3);
    // A's local z onto -n_local, then a spin about n and a tiny tilt.
    const Mat3 onto = Quat::FromTwoVectors(Vec3::UnitZ(), n_local).toRotationMatrix();
    const Mat3 spin = Eigen::AngleAxisd(rng.chance(0.15) ? 0.0 : rng.uniform(0, 2 * pi), Vec3::UnitZ()).toRotationMatrix();
    const Mat3 R_A = X_WB.linear() * onto * spin * rng.tilt(rng.chance(0.3) ? 0.0 : 0.004);
    const Isometry3 X_WA = placeAgainst(A, R_A, B, X_WB, n, X_WB * face_point, gapTarget(rng));
    check("box-face-on-box", A, X_WA, B, X_WB, tally);
  }

  // Box on one of its bottom edges on a box's top face.
  for (int i = 0; i < 90; ++i) {
    const ConvexPolyhedron B = randomBox(rng), A = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 half_B = B.localAabb().max;
    const Vec3 top(rng.uniform(-1.2, 1.2) * half_B.x(), rng.uniform(-1.2, 1.2) * half_B.y(), half_B.z());
    const Mat3 edge_down = Eigen::AngleAxisd(rng.uniform(4, 40) * pi / 180, Vec3::UnitX()).toRotationMatrix();
    const Mat3 R_A = X_WB.linear() * rng.yaw() * edge_down * rng.tilt(rng.chance(0.5) ? 0.0 : 0.002);
    const Isometry3 X_WA = placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng));
    check("box-edge-on-box", A, X_WA, B, X_WB, tally);
  }

  // Box on one corner on a box's top face.
  for (int i = 0; i < 60; ++i) {
    const ConvexPolyhedron B = randomBox(rng), A = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 half_B = B.localAabb().max;
    const Vec3 top(rng.uniform(-1.1, 1.1) * half_B.x(), rng.uniform(-1.1, 1.1) * half_B.y(), half_B.z());
    const Mat3 corner_down = Eigen::AngleAxisd(rng.uniform(5, 40) * pi / 180, Vec3::UnitX()).toRotationMatrix() *
                             Eigen::AngleAxisd(rng.uniform(5, 40) * pi / 180, Vec3::UnitY()).toRotationMatrix();
    const Mat3 R_A = X_WB.linear() * rng.yaw() * corner_down;
    const Isometry3 X_WA = placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng));
    check("box-corner-on-box", A, X_WA, B, X_WB, tally);
  }

  // Boxes in random orientations, A pushed towards B along a random direction
  // (biased towards B's top edges) until the reference gap is the target.
  for (int i = 0; i < 140; ++i) {
    const ConvexPolyhedron B = randomBox(rng), A = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const Mat3 R_A = rng.rotation();
    Vec3 u = rng.unit();
    if (rng.chance(0.6)) {
      const Vec3 half_B = B.localAabb().max;
      const Vec3 towards_edge = rng.chance(0.5) ? Vec3(rng.uniform(-1, 1) * half_B.x(), (rng.chance(0.5) ? 1 : -1) * half_B.y(), half_B.z())
                                               : Vec3((rng.chance(0.5) ? 1 : -1) * half_B.x(), rng.uniform(-1, 1) * half_B.y(), half_B.z());
      u = (X_WB.linear() * towards_edge).normalized();
    }
    const double target = gapTarget(rng);
    auto gapAt = [&](double t) {
      const Isometry3 X = pose(R_A, X_WB.translation() + t * u);
      return -referenceAxis(A, X, B, X_WB).depth;
    };
    double lo = 0.0, hi = 2.0;  // gap(0) < 0 (centres together), gap(2) > target
    for (int it = 0; it < 60; ++it) (gapAt(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
    check("box-box-pushed", A, pose(R_A, X_WB.translation() + 0.5 * (lo + hi) * u), B, X_WB, tally);
  }

  // Upright cylinder or barrel on a box, possibly overhanging, possibly tilted.
  for (int i = 0; i < 70; ++i) {
    bool barrel;
    double r, h;
    const ConvexPolyhedron A = randomRound(rng, barrel, r, h), B = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 half_B = B.localAabb().max;
    const Vec3 top(rng.uniform(-1, 1) * (half_B.x() + 0.5 * r), rng.uniform(-1, 1) * (half_B.y() + 0.5 * r), half_B.z());
    const Mat3 R_A = X_WB.linear() * rng.yaw() * rng.tilt(rng.chance(0.4) ? 0.0 : 0.03);
    check(barrel ? "barrel-on-box" : "cylinder-on-box", A,
          placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng)), B, X_WB, tally);
  }

  // A box on an upright cylinder or barrel.
  for (int i = 0; i < 40; ++i) {
    bool barrel;
    double r, h;
    const ConvexPolyhedron B = randomRound(rng, barrel, r, h), A = randomBox(rng);
    const Isometry3 X_WB = pose(rng.tilt(0.02) * rng.yaw(), Vec3::Zero());
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 top(rng.uniform(-1, 1) * r, rng.uniform(-1, 1) * r, 0.5 * h);
    const Mat3 R_A = X_WB.linear() * rng.yaw() * rng.tilt(rng.chance(0.4) ? 0.0 : 0.004);
    check(barrel ? "box-on-barrel" : "box-on-cylinder", A,
          placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng)), B, X_WB, tally);
  }

  // A lying cylinder or barrel (random roll about its axis) on a box.
  for (int i = 0; i < 70; ++i) {
    bool barrel;
    double r, h;
    const ConvexPolyhedron A = randomRound(rng, barrel, r, h), B = randomBox(rng);
    const Isometry3 X_WB = lowerBox(rng);
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 half_B = B.localAabb().max;
    const Vec3 top(rng.uniform(-1, 1) * half_B.x(), rng.uniform(-1, 1) * half_B.y(), half_B.z());
    const Mat3 lying = Eigen::AngleAxisd(0.5 * pi, Vec3::UnitX()).toRotationMatrix() *
                       Eigen::AngleAxisd(rng.uniform(0, 2 * pi), Vec3::UnitZ()).toRotationMatrix();
    const Mat3 R_A = X_WB.linear() * rng.yaw() * rng.tilt(rng.chance(0.5) ? 0.0 : 0.004) * lying;
    check(barrel ? "lying-barrel-on-box" : "lying-cylinder-on-box", A,
          placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng)), B, X_WB, tally);
  }

  // Upright round objects stacked on each other, and a box on a lying cylinder.
  for (int i = 0; i < 40; ++i) {
    bool barrel_a, barrel_b;
    double ra, ha, rb, hb;
    const ConvexPolyhedron A = randomRound(rng, barrel_a, ra, ha), B = randomRound(rng, barrel_b, rb, hb);
    const Isometry3 X_WB = pose(rng.tilt(0.02) * rng.yaw(), Vec3::Zero());
    const Vec3 n = X_WB.linear() * Vec3::UnitZ();
    const Vec3 top(rng.uniform(-1, 1) * rb, rng.uniform(-1, 1) * rb, 0.5 * hb);
    const Mat3 R_A = X_WB.linear() * rng.yaw() * rng.tilt(rng.chance(0.4) ? 0.0 : 0.02);
    check("round-on-round", A, placeAgainst(A, R_A, B, X_WB, n, X_WB * top, gapTarget(rng)), B, X_WB, tally);
  }
  for (int i = 0; i < 30; ++i) {
    bool barrel;
    double r, h;
    const ConvexPolyhedron B = randomRound(rng, barrel, r, h), A = randomBox(rng);
    const Mat3 lying = Eigen::AngleAxisd(0.5 * pi, Vec3::UnitX()).toRotationMatrix() *
                       Eigen::AngleAxisd(rng.uniform(0, 2 * pi), Vec3::UnitZ()).toRotationMatrix();
    const Isometry3 X_WB = pose(rng.yaw() * lying, Vec3::Zero());
    const Vec3 n = Vec3::UnitZ();
    const Vec3 top(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.0);
    const Mat3 R_A = rng.yaw() * rng.tilt(rng.chance(0.4) ? 0.0 : 0.004);
    check(barrel ? "box-on-lying-barrel" : "box-on-lying-cylinder", A,
          placeAgainst(A, R_A, B, X_WB, n, top, gapTarget(rng)), B, X_WB, tally);
  }

  const int total = tally.compared + tally.ambiguous;
  std::string summary = "compared " + std::to_string(tally.compared) + " of " + std::to_string(total) + " pairs;";
  for (const auto& [outcome, count] : tally.by_outcome) summary += " " + outcome + " " + std::to_string(count);
  std::printf("[ reference ] %s\n", summary.c_str());
  RecordProperty("summary", summary);

  EXPECT_GE(tally.compared, 600);
  EXPECT_LE(tally.ambiguous, total / 20) << "too many pairs decided by rounding-level margins";
  for (const char* outcome : {"face-face", "edge-face", "vertex-face", "edge-edge", "none"})
    EXPECT_GE(tally.by_outcome[outcome], 15) << outcome << " contacts are under-sampled";
}

}  // namespace
}  // namespace unpile
