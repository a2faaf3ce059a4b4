#include <unpile/geometry/sat.hpp>
#include <unpile/geometry/tolerances.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace unpile {
namespace {

// Support values closer than this (m) count as tied (parallel faces); an arc
// skipped on a tie can miss a facet only by about this much.
constexpr double kTieTolerance = 1e-13;

// 15 axes with analytic projection radii (Gottschalk's OBB test, made exact:
// cross axes are normalised so the overlap is a true distance). In A's frame
// B's axes are the columns of R = R_AB, so the cross axis e_i x R.col(j) has
// the two components +-R(i1, j), +-R(i2, j) and the radii need only |R|'s
// entries; its overlap is only normalised (a square root) when it can win.
Penetration boxBox(const Vec3& a, const Vec3& b, const Mat3& R, const Vec3& t, const Mat3& R_WA, SatMode mode) {
  const bool early = mode == SatMode::kEarlyExit;
  double best = kInfinity;
  Vec3 normal_A = Vec3::UnitZ();
  auto done = [&] { return Penetration{best, R_WA * normal_A}; };
  // Overlap r_A + r_B - |s| along unit l; A leaves along -sign(s) l.
  auto offer = [&](const Vec3& l, double overlap, double s) {
    if (overlap < best) {
      best = overlap;
      normal_A = s < 0.0 ? l : Vec3(-l);
    }
    return overlap >= 0.0 || !early;
  };
  const Mat3 absR = R.cwiseAbs();
  for (int i = 0; i < 3; ++i)
    if (!offer(Vec3::Unit(i), a[i] + absR.row(i).dot(b) - std::abs(t[i]), t[i])) return done();
  for (int j = 0; j < 3; ++j) {
    const double s = R.col(j).dot(t);
    if (!offer(R.col(j), absR.col(j).dot(a) + b[j] - std::abs(s), s)) return done();
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // l = e_i x R.col(j): l[i1] = -R(i2, j), l[i2] = R(i1, j), l[i] = 0.
      const double length2 = R(i1, j) * R(i1, j) + R(i2, j) * R(i2, j);
      if (length2 < kParallelEdgeSine * kParallelEdgeSine) continue;  // parallel edges: a face axis covers it
      const double s = R(i1, j) * t[i2] - R(i2, j) * t[i1];
      const double r_A = a[i1] * absR(i2, j) + a[i2] * absR(i1, j);
      // |R^T l|_k = |e_i . (R.col(j) x R.col(k))| = |R(i, m)|, m the third index.
      const double r_B = b[j1] * absR(i, j2) + b[j2] * absR(i, j1);
      const double raw = r_A + r_B - std::abs(s);  // overlap * |l|
      if (raw >= 0.0 && best >= 0.0 && raw * raw >= best * best * length2) continue;  // cannot win
      const double length = std::sqrt(length2);
      Vec3 l = Vec3::Zero();
      l[i1] = -R(i2, j) / length;
      l[i2] = R(i1, j) / length;
      if (!offer(l, raw / length, s)) return done();
    }
  }
  return done();
}

// The least value of u.w over the great-circle arc from unit p to unit q (less
// than half a turn, counter-clockwise about the unit `axis`): at an end, or at
// the trough, the direction of -w projected onto the arc's plane, if it lies
// on the arc.
double minOnArc(const Vec3& p, const Vec3& q, const Vec3& axis, const Vec3& w) {
  const bool trough_on_arc = w.dot(axis.cross(p)) <= 0.0 && w.dot(q.cross(axis)) <= 0.0;
  if (!trough_on_arc) return std::min(p.dot(w), q.dot(w));
  const double along = w.dot(axis);
  return -std::sqrt(std::max(w.squaredNorm() - along * along, 0.0));
}

// The general test, in A's frame. For a unit direction u,
//   exit(u) = max_B u - min_A u
// is how far A must move along u to leave B; the depth is the least exit over
// the facet normals of the Minkowski difference B - A (along any other
// direction the exit is longer). These are B's face normals, A's reflected,
// and the points where an edge arc of B crosses a reflected edge arc of A on
// the Gauss map, whose supports are the two edges (Gregorius 2013).
//
// Most of these directions cannot win, and are dropped by lower bounds of the
// exit before any support is searched: A contains the ball of radius
// A.innerRadius() about its centroid c_A, so min_A u <= u.c_A - innerRadius,
// and likewise for B. For one of B's faces (max_B known) or edges (max_B =
// u.x_b along its arc), and one of A's faces, that bound is a dot product in
// the frame the feature lives in. The best exit is seeded at the face of each
// hull that this bound favours, so that the rest can be dropped from the start;
// only the edges of B's faces whose bound leaves them or their arcs a chance
// (findActiveFacesOfB) are visited at all.
//
// Faces: a face not dropped by the ball bound gets the vertex that A's (or
// B's) support table gives for its normal, z, and is climbed from there only
// if the bound min_A u <= u.z still leaves it a chance.
//
// Edges: along the arc of an edge b of B, from its face normal m1 to m2, the
// support y of A (its minimum along u) changes exactly where the arc crosses
// an arc of A, i.e. at the facets that b spans. So an arc with the same
// support y1 = y2 at both ends spans none (the region of y is convex), and the
// others are walked through A's vertex graph from y1 to y2. Before walking, an
// arc is skipped when no direction on it can beat the best exit found: by the
// ball bound, then by
//   exit(u) = u.x_b - min_A u >= max(u.(x_b - y1), u.(x_b - y2))
// (x_b on the edge), whose least value on the arc has a closed form. The
// supports at an arc's ends are climbed only when the ball bound lets it pass.
class GeneralSat {
 public:
  GeneralSat(const ConvexPolyhedron& A, const ConvexPolyhedron& B, const Mat3& R_AB, const Vec3& p_AB, SatMode mode)
      : A_(A), B_(B), R_AB_(R_AB), R_BA_(R_AB.transpose()), p_AB_(p_AB), early_(mode == SatMode::kEarlyExit),
        centroid_B_(R_AB * B.centroid() + p_AB), centroid_A_in_B_(R_BA_ * (A.centroid() - p_AB)) {}

  Penetration run(const Mat3& R_WA) {
    if (early_ && separatedAlongCentroids()) return {best_, R_WA * normal_A_};
    // Each returns false at a separating axis in early-exit mode.
    if (!seedBest()) return {best_, R_WA * normal_A_};
    findActiveFacesOfB();
    if (offerFacesOfB() && offerFacesOfA()) offerEdgesOfB();
    return {best_, R_WA * normal_A_};
  }

 private:
  // B's arc of one edge in A's frame, with a point of the edge.
  struct Arc {
    Vec3 m1, m2, axis, x_b;
  };

  // Apart hulls are usually apart along the line of centroids: one pair of supports.
  bool separatedAlongCentroids() {
    const Vec3 axis = (centroid_B_ - A_.centroid()).normalized();  // A's centroid towards B's
    if (!axis.allFinite()) return false;  // one centroid: the hulls overlap
    const double max_A = axis.dot(A_.vertices()[A_.support(axis)]);
    const double min_B = axis.dot(R_AB_ * B_.vertices()[B_.support(-(R_BA_ * axis))] + p_AB_);
    if (max_A - min_B >= 0.0) return false;
    best_ = max_A - min_B;  // not a facet normal: only ever the answer as a separating axis
    normal_A_ = -axis;
    return true;
  }

  // The ball bounds of every face's exit; the exit at the least of each hull.
  bool seedBest() {
    const int faces_B = static_cast<int>(B_.faces().size()), faces_A = static_cast<int>(A_.faces().size());
    normal_B_.resize(faces_B);
    support_A_.assign(faces_B, -1);
    exit_B_.resize(faces_B);
    bound_B_.resize(faces_B);
    bound_A_.resize(faces_A);
    const int least_B = ballBounds(B_, centroid_A_in_B_, A_.innerRadius(), bound_B_.data());
    const int least_A = ballBounds(A_, centroid_B_, B_.innerRadius(), bound_A_.data());
    return climbFaceOfB(least_B) && offerFaceOfA(least_A, /*climb=*/true);
  }

  // Per face of P, offset - normal.c + inner: the ball bound of the exit along
  // its normal (for B's faces) or reflected normal (for A's), the other hull's
  // centroid c given in P's frame. Returns the face of the least.
  static int ballBounds(const ConvexPolyhedron& P, const Vec3& c, double inner, double* bounds) {
    int least = 0;
    double least_bound = kInfinity;
    for (int f = 0; f < static_cast<int>(P.faces().size()); ++f) {
      const Face& face = P.faces()[f];
      const double bound = face.offset - face.normal.dot(c) + inner;
      bounds[f] = bound;
      least = bound < least_bound ? f : least;
      least_bound = std::min(bound, least_bound);
    }
    return least;
  }

  // The faces of B whose normal or edge arcs may still beat the best exit,
  // by the ball bounds. A face's exit is at least its bound b_f; so is its
  // arcs' where b_f >= c = A.innerRadius(), and otherwise (see offerEdgeOfB)
  // at least c + (b_f - c) * secant, secant <= B.largestHalfAngleSecant().
  // So with both faces' bounds at least
  //   T = best                         if best >= c,
  //   T = c + (best - c) / secant_max  otherwise (then T >= best),
  // neither the faces nor the arc between them can win.
  void findActiveFacesOfB() {
    const double inner = A_.innerRadius();
    active_threshold_ = best_ >= inner ? best_ : inner + (best_ - inner) / B_.largestHalfAngleSecant();
    active_B_.resize(B_.faces().size());
    int count = 0;
    for (int f = 0; f < static_cast<int>(B_.faces().size()); ++f) {
      active_B_[count] = f;
      count += isActive(f) ? 1 : 0;
    }
    active_B_.resize(count);
  }

  bool isActive(int f) const { return bound_B_[f] < active_threshold_; }

  // B's face normals u = m, keeping A's supports there for the edge arcs.
  bool offerFacesOfB() {
    for (const int f : active_B_) {
      if (support_A_[f] >= 0 || bound_B_[f] >= best_) continue;  // the seed, or cannot win
      const Face& face = B_.faces()[f];
      const Vec3 m = R_AB_ * face.normal;
      const int z = A_.supportStart(-m);
      if (face.offset + m.dot(p_AB_ - A_.vertices()[z]) >= best_) continue;  // min_A m <= m.z
      if (!climbFaceOfB(f, m, z)) return false;
    }
    return true;
  }

  bool climbFaceOfB(int f) {
    const Vec3 m = R_AB_ * B_.faces()[f].normal;
    return climbFaceOfB(f, m, A_.supportStart(-m));
  }

  bool climbFaceOfB(int f, const Vec3& m, int start) {
    const int y = A_.support(-m, start);
    normal_B_[f] = m;
    support_A_[f] = y;
    exit_B_[f] = B_.faces()[f].offset + m.dot(p_AB_ - A_.vertices()[y]);
    return offer(m, exit_B_[f]);
  }

  // A's face normals n, reflected: u = -n, exit = offset - min_B n, bounded
  // by offset - n.z with z from B's support table before climbing.
  bool offerFacesOfA() {
    for (int g = 0; g < static_cast<int>(A_.faces().size()); ++g)
      if (bound_A_[g] < best_ && !offerFaceOfA(g, /*climb=*/false)) return false;
    return true;
  }

  bool offerFaceOfA(int g, bool climb) {
    const Face& face = A_.faces()[g];
    const Vec3 n_B = R_BA_ * face.normal;
    const double offset = face.offset - face.normal.dot(p_AB_);  // in B's frame: exit = offset - min_B n_B
    int z = B_.supportStart(-n_B);
    if (!climb && offset - n_B.dot(B_.vertices()[z]) >= best_) return true;
    z = B_.support(-n_B, z);
    return offer(-face.normal, offset - n_B.dot(B_.vertices()[z]));
  }

  // The edges of the active faces of B, each once: from the first of its
  // faces in active_B_, which lists them in index order.
  bool offerEdgesOfB() {
    for (const int f : active_B_)
      for (const int b : B_.faceEdges()[f]) {
        const EdgeArc& edge_arc = B_.edgeArcs()[b];
        const int other = edge_arc.face1 == f ? edge_arc.face2 : edge_arc.face1;
        if (other < f && isActive(other)) continue;  // offered from `other`
        if (!offerEdgeOfB(b)) return false;
      }
    return true;
  }

  bool offerEdgeOfB(int b) {
    const EdgeArc& edge_arc = B_.edgeArcs()[b];
    const int f1 = edge_arc.face1, f2 = edge_arc.face2;
    if (support_A_[f1] >= 0 && support_A_[f1] == support_A_[f2]) return true;  // spans no facet
    // The ball bound, in B's frame: exit(u) >= u.(x_b - c_A) + A.innerRadius()
    // on the arc, where the faces' bounds are its values at the ends. First
    // the chord bound (EdgeArc::half_angle_secant), then the exact least value.
    const double inner = A_.innerRadius(), at_ends = std::min(bound_B_[f1], bound_B_[f2]) - inner;
    if (inner + std::min(at_ends, at_ends * edge_arc.half_angle_secant) >= best_) return true;  // secant >= 1
    const Vec3& x_b = B_.vertices()[B_.edges()[b].first];
    if (minOnArc(B_.faces()[f1].normal, B_.faces()[f2].normal, edge_arc.axis, x_b - centroid_A_in_B_) + inner >=
        best_)
      return true;
    if (support_A_[f1] < 0 && !climbFaceOfB(f1)) return false;
    if (support_A_[f2] < 0 && !climbFaceOfB(f2)) return false;
    const int y1 = support_A_[f1], y2 = support_A_[f2];
    if (y1 == y2) return true;
    const Arc arc{normal_B_[f1], normal_B_[f2], R_AB_ * edge_arc.axis, R_AB_ * x_b + p_AB_};
    return !mayWin(arc, exit_B_[f1], exit_B_[f2], y1, y2) || walk(b, arc, y1, y2);
  }

  // Among the vertices of A tied (to kTieTolerance) with y as least along m,
  // the least along m + e t + e^2 s (e -> 0): a climb over the tied face.
  int breakTie(int y, const Vec3& m, const Vec3& t, const Vec3& s) const {
    const Vec3List& V = A_.vertices();
    const double limit = m.dot(V[y]) + kTieTolerance;
    auto lower = [&](int k, int j) {  // k before j in the perturbed order
      const double dt = t.dot(V[k] - V[j]);
      return dt < -kTieTolerance || (dt <= kTieTolerance && s.dot(V[k] - V[j]) < -kTieTolerance);
    };
    // Each step strictly lowers the perturbed value; the bound only guards
    // against tolerance-sized cycles on nearly degenerate hulls.
    for (int steps = 0, n = static_cast<int>(V.size()); steps < n; ++steps) {
      bool moved = false;
      for (const int k : A_.neighbours(y))
        if (m.dot(V[k]) <= limit && lower(k, y)) {
          y = k;
          moved = true;
          break;
        }
      if (!moved) break;
    }
    return y;
  }

  // Whether some direction on the arc may exit less than the best: the least
  // of max(u.(x_b - y1), u.(x_b - y2)) on it (exit_1, exit_2 at its ends). The
  // two are equal where u.(y2 - y1) = 0, at c; the first is the larger before c.
  bool mayWin(const Arc& arc, double exit_1, double exit_2, int y1, int y2) const {
    if (std::min(exit_1, exit_2) < best_) return true;
    const Vec3& p1 = A_.vertices()[y1];
    const Vec3& p2 = A_.vertices()[y2];
    const Vec3 delta = p2 - p1;
    const Vec3 t1 = arc.axis.cross(arc.m1);  // the tangent at m1, towards m2
    const double along_m1 = arc.m1.dot(delta), along_t1 = t1.dot(delta);  // along_m1 >= 0: y1 is the minimum at m1
    const Vec3 c = along_m1 * t1 - along_t1 * arc.m1;                   // |c| = r
    const double r2 = along_m1 * along_m1 + along_t1 * along_t1;
    const Vec3 w1 = arc.x_b - p1;
    // Positive at both ends of a part (under half a turn), u.w is least at an
    // end: then the arc can win only if c.w1 / r < best (tested without a root).
    const double c_w1 = c.dot(w1);
    if (r2 > 0.0 && c_w1 > 0.0 && best_ > 0.0) return c_w1 * c_w1 < best_ * best_ * r2;
    const Vec3 c_unit = r2 > 0.0 ? Vec3(c / std::sqrt(r2)) : arc.m1;
    return std::min(minOnArc(arc.m1, c_unit, arc.axis, w1), minOnArc(c_unit, arc.m2, arc.axis, arc.x_b - p2)) < best_;
  }

  // Walks b's arc through A's vertex graph from y1 to y2, offering the facet of
  // each edge of A it crosses. Should a degenerate crossing (an arc through a
  // vertex of the other map) lose the way, tries again from tied supports
  // broken along the arc, then screens every arc of A.
  bool walk(int b, const Arc& arc, int y1, int y2) {
    const Way way = follow(b, arc, y1, y2);
    return way == Way::kLost ? walkFromBrokenTies(b, arc, y1, y2) : way == Way::kArrived;
  }

  enum class Way { kArrived, kLost, kSeparated };

  Way follow(int b, const Arc& arc, int y1, int y2) {
    int y = y1, entry = -1;
    for (int steps = 0; y != y2; ++steps) {
      int next = -1;
      if (steps < static_cast<int>(A_.edges().size()))
        for (const int a : A_.vertexEdges()[y])
          if (a != entry && crosses(a, arc)) { next = a; break; }
      if (next < 0) return Way::kLost;
      if (!offerEdgeFacet(next, b, arc)) return Way::kSeparated;
      entry = next;
      const auto [v1, v2] = A_.edges()[next];
      y = v1 == y ? v2 : v1;
    }
    return Way::kArrived;
  }

  // A support that is a whole face of A (parallel caps) may start or end the
  // walk at a vertex off the arc's way: takes instead the supports just inside
  // the arc, along m1 + e t1 and m2 - e t2 (then + e^2 axis at both, for arcs
  // along an edge arc of A). Facets offered by the lost walk stay offered:
  // any direction's exit bounds the depth. Out of line (rare), so that the
  // common walk stays inlined.
  [[gnu::noinline]] bool walkFromBrokenTies(int b, const Arc& arc, int y1, int y2) {
    const int z1 = breakTie(y1, arc.m1, arc.axis.cross(arc.m1), arc.axis);
    const int z2 = breakTie(y2, arc.m2, -arc.axis.cross(arc.m2), arc.axis);
    // One vertex z supporting both ends (to the tolerance) supports the whole
    // arc (its region is convex), where the exit is then u.(x_b - z), least
    // at an end (positive, a sine): no facet on it beats the face pass.
    if (z1 == z2) return true;
    const Way way = z1 == y1 && z2 == y2 ? Way::kLost : follow(b, arc, z1, z2);  // no tie: truly lost
    return way == Way::kLost ? screen(b, arc) : way == Way::kArrived;
  }

  bool screen(int b, const Arc& arc) {
    for (int a = 0; a < static_cast<int>(A_.edges().size()); ++a)
      if (crosses(a, arc) && !offerEdgeFacet(a, b, arc)) return false;
    return true;
  }

  // Gregorius' test: the arc (m1, m2) of B and the reflected arc (-n1, -n2) of
  // edge a cross when each crosses the other's great circle, on the same side.
  bool crosses(int a, const Arc& arc) const {
    const EdgeArc& arc_A = A_.edgeArcs()[a];
    const double n1 = A_.faces()[arc_A.face1].normal.dot(arc.axis), n2 = A_.faces()[arc_A.face2].normal.dot(arc.axis);
    const double m1 = arc.m1.dot(arc_A.axis), m2 = arc.m2.dot(arc_A.axis);
    return n1 * n2 < 0.0 && m1 * m2 < 0.0 && n1 * m2 < 0.0;
  }

  // The facet of B - A spanned by edge a of A and edge b of B, whose arcs cross.
  bool offerEdgeFacet(int a, int b, const Arc& arc) {
    Vec3 l = A_.edgeArcs()[a].axis.cross(arc.axis);
    // Onto b's arc: towards its midpoint, along m1 + m2 for a short arc and
    // along axis x (m1 - m2) for one of nearly half a turn (a sliver's), where
    // m1 + m2 is rounding noise; both point there whatever the arc's length.
    if (l.dot(arc.m1 + arc.m2 + arc.axis.cross(arc.m1 - arc.m2)) < 0.0) l = -l;
    const double length = l.norm();
    if (length < kParallelEdgeSine) return true;  // parallel edges: covered by the face normals
    // The exit from a point of each edge: exact when u lies on both arcs, a lower bound anyway.
    if (l.dot(arc.x_b - A_.vertices()[A_.edges()[a].first]) >= best_ * length) return true;
    // It may win: the exact supports, in case rounding put u just off an arc's
    // end (ill-conditioned for nearly parallel edges), so that depth and normal agree.
    const Vec3 u = l / length, u_B = R_BA_ * u;
    const int support_B = B_.support(u_B, B_.edges()[b].first), support_A = A_.support(-u, A_.edges()[a].first);
    return offer(u, u_B.dot(B_.vertices()[support_B]) + u.dot(p_AB_ - A_.vertices()[support_A]));
  }

  // Keeps the least exit; false when u separates (exit < 0) in early-exit mode.
  bool offer(const Vec3& u, double exit) {
    if (exit < best_) {
      best_ = exit;
      normal_A_ = u;
    }
    return exit >= 0.0 || !early_;
  }

  const ConvexPolyhedron& A_;
  const ConvexPolyhedron& B_;
  Mat3 R_AB_, R_BA_;
  Vec3 p_AB_;
  bool early_;
  Vec3 centroid_B_, centroid_A_in_B_;  // each in the other's frame
  double active_threshold_ = kInfinity;
  double best_ = kInfinity;
  Vec3 normal_A_ = Vec3::UnitZ();
  // Per face, per thread (no allocation per query): the ball bounds of the
  // exits; for B's faces, A's support (-1 until climbed) with the normal in A's
  // frame and the exit.
  static thread_local std::vector<double> bound_B_, bound_A_, exit_B_;
  static thread_local Vec3List normal_B_;
  static thread_local std::vector<int> support_A_, active_B_;
};

thread_local std::vector<double> GeneralSat::bound_B_, GeneralSat::bound_A_, GeneralSat::exit_B_;
thread_local Vec3List GeneralSat::normal_B_;
thread_local std::vector<int> GeneralSat::support_A_, GeneralSat::active_B_;

}  // namespace

Penetration penetration(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                        const Isometry3& X_WB, SatMode mode) {
  // Work in A's frame: only directions are rotated, never vertices.
  const Mat3 R_WA = X_WA.linear();
  const Mat3 R_AB = R_WA.transpose() * X_WB.linear();
  const Vec3 p_AB = R_WA.transpose() * (X_WB.translation() - X_WA.translation());
  if (A.boxHalfExtents() && B.boxHalfExtents())
    return boxBox(*A.boxHalfExtents(), *B.boxHalfExtents(), R_AB, p_AB, R_WA, mode);
  return GeneralSat(A, B, R_AB, p_AB, mode).run(R_WA);
}

Penetration penetration(const Shape& A, const Isometry3& X_WA, const Shape& B, const Isometry3& X_WB,
                        SatMode mode) {
  Penetration result{-kInfinity, Vec3::UnitZ()};
  bool have_overlap = false;
  for (const ShapePart& part_A : A.parts()) {
    const Isometry3 X_WPa = X_WA * part_A.X_OP;
    const Aabb box_A = part_A.hull.aabb(X_WPa);
    for (const ShapePart& part_B : B.parts()) {
      const Isometry3 X_WPb = X_WB * part_B.X_OP;
      const Aabb box_B = part_B.hull.aabb(X_WPb);
      Penetration p;
      if (mode == SatMode::kEarlyExit && !box_A.overlaps(box_B)) {
        // A world axis on which the boxes are apart is a separating axis.
        const Vec3 gap_up = box_A.min - box_B.max;    // A above B along +axis
        const Vec3 gap_down = box_B.min - box_A.max;  // A below B
        double gap = -kInfinity;
        Vec3 normal = Vec3::UnitZ();
        for (int k = 0; k < 3; ++k) {
          if (gap_up[k] > gap) { gap = gap_up[k]; normal = Vec3::Unit(k); }
          if (gap_down[k] > gap) { gap = gap_down[k]; normal = -Vec3::Unit(k); }
        }
        p = Penetration{-gap, normal};
      } else {
        p = penetration(part_A.hull, X_WPa, part_B.hull, X_WPb, mode);
      }
      // Deepest overlap wins; among apart pairs, the one closest to touching.
      if (p.overlapping()) {
        if (!have_overlap || p.depth > result.depth) result = p;
        have_overlap = true;
      } else if (!have_overlap && p.depth > result.depth) {
        result = p;
      }
    }
  }
  return result;
}

}  // namespace unpile
