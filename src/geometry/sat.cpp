#include <unpile/geometry/sat.hpp>
#include <unpile/geometry/tolerances.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace unpile {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

// Index of a vertex of P maximising u.v: ConvexPolyhedron::support's hill
// climbing (exact on a convex polytope), written to move to the best neighbour
// with conditional moves, so that a climb costs one mispredicted branch, not one
// per neighbour compared.
int climb(const ConvexPolyhedron& P, const Vec3& u, int start) {
  const Vec3List& V = P.vertices();
  const int n = static_cast<int>(V.size());
  if (n <= kSupportScanLimit) {
    int best = 0;
    double best_value = u.dot(V[0]);
    for (int i = 1; i < n; ++i) {
      const double value = u.dot(V[i]);
      best = value > best_value ? i : best;
      best_value = std::max(value, best_value);
    }
    return best;
  }
  int current = start;
  double value = u.dot(V[current]);
  for (;;) {
    int next = current;
    double next_value = value;
    for (const int k : P.neighbours()[current]) {
      const double v = u.dot(V[k]);
      next = v > next_value ? k : next;
      next_value = std::max(v, next_value);
    }
    if (next == current) return current;
    current = next;
    value = next_value;
  }
}

// Radii of the largest balls inside P centred at c + t_k a (P's frame, a unit):
// min over faces of offset - n.c - t_k n.a; negative where the centre is outside.
template <std::size_t N>
void innerRadii(const ConvexPolyhedron& P, const Vec3& a, const std::array<double, N>& t, std::array<double, N>& radii) {
  radii.fill(kInfinity);
  for (const Face& f : P.faces()) {
    const double base = f.offset - f.normal.dot(P.centroid());
    const double slope = f.normal.dot(a);
    for (std::size_t k = 0; k < N; ++k) radii[k] = std::min(radii[k], base - t[k] * slope);
  }
}

// The general test, in A's frame. For a unit direction u,
//   exit(u) = max_B u - min_A u
// is how far A must move along u to leave B; the depth is the least exit over
// both orientations of every candidate axis (face normals, edge cross products),
// each exit from supports found by hill climbing.
//
// Most candidates are skipped without a support, exactly: with balls
// (p_A, rho_A) inside A and (p_B, rho_B) inside B, d = p_B - p_A, rho = rho_A + rho_B,
//   exit(u) >= (u.p_B + rho_B) - (u.p_A - rho_A) = u.d + rho,
// so an orientation with u.d + rho >= best cannot win. What survives is a cone
// of directions about -d (from B towards A); an edge direction e holds an axis
// in it only if |d x e| > rho - best (every axis e x e' is orthogonal to e), and
// a pair e_A x e_B only if |(e_A x e_B).d| = |e_B.(d x e_A)| > (rho - best) |e_A x e_B|.
// Further, the current support hints give exit(u) >= u.v_B - u.v_A for free, so
// hill climbing only runs for directions that may still win.
//
// To make the cone narrow, the balls are placed on the line of centroids (an
// elongated hull's ball is moved towards its end that faces the other hull),
// and the search starts from two good upper bounds: the exit along the line of
// centroids (not itself a candidate axis: it only tightens the pruning, never
// becomes the answer, except as a separating axis in early-exit mode) and the
// face axis most aligned with it.
class GeneralSat {
 public:
  GeneralSat(const ConvexPolyhedron& A, const ConvexPolyhedron& B, const Mat3& R_AB, const Vec3& p_AB, SatMode mode)
      : A_(A), B_(B), R_AB_(R_AB), R_BA_(R_AB.transpose()), p_AB_(p_AB), early_(mode == SatMode::kEarlyExit) {}

  Penetration run(const Mat3& R_WA) {
    auto done = [&] { return Penetration{best_, R_WA * normal_A_}; };
    const Vec3 c_A = A_.centroid();
    const Vec3 c_B = R_AB_ * B_.centroid() + p_AB_;
    const double distance = (c_B - c_A).norm();
    const Vec3 axis = distance > 0.0 ? Vec3((c_B - c_A) / distance) : Vec3::UnitZ();  // A's centroid towards B's
    const Vec3 axis_B = R_BA_ * axis;

    // Upper bound: the exit along -axis, max_A axis - min_B axis.
    const int support_A = climb(A_, axis, 0);
    const int support_B = climb(B_, -axis_B, 0);
    const double max_A = axis.dot(A_.vertices()[support_A]);
    const double min_B = axis_B.dot(B_.vertices()[support_B]) + axis.dot(p_AB_);
    // Hints for the directions against d start there; sectors about the axis keep their own.
    for (int sector = 0; sector < 8; ++sector) {
      setHints(0, sector, support_A, support_B);
      setHints(1, sector, 0, 0);
    }
    const Vec3 t = std::abs(axis_B.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    t1_B_ = axis_B.cross(t).normalized();
    t2_B_ = axis_B.cross(t1_B_);
    // A length scale for the rounding slack of the bounds below.
    const double scale = 1.0 + distance + std::abs(max_A) + std::abs(min_B);
    if (max_A - min_B >= 0.0) {
      // Loosened so that a candidate tying with it (up to rounding) is still evaluated.
      bound_ = max_A - min_B + 1e-12 * scale;
    } else if (early_) {
      return {max_A - min_B, R_WA * Vec3(-axis)};  // the line of centroids separates them
    }

    // Balls along the line of centroids, at fractions of the way to the support planes.
    constexpr std::array<double, 4> kFractions = {0.0, 0.25, 0.5, 0.75};
    const double reach_A = std::max(max_A - axis.dot(c_A), 0.0);
    const double reach_B = std::max(axis.dot(c_B) - min_B, 0.0);
    std::array<double, 4> t_A, t_B, rho_A, rho_B;
    for (int k = 0; k < 4; ++k) {
      t_A[k] = kFractions[k] * reach_A;
      t_B[k] = kFractions[k] * reach_B;
    }
    innerRadii(A_, axis, t_A, rho_A);
    innerRadii(B_, Vec3(-axis_B), t_B, rho_B);
    // Shrunk by a relative 1e-9 and an absolute 1e-12 scale so that rounding never skips an axis that could win.
    auto useBalls = [&](int i, int j) {
      d_ = (distance - t_A[i] - t_B[j]) * axis;
      d_B_ = R_BA_ * d_;
      rho_ = std::max(rho_A[i] + rho_B[j], 0.0) * (1.0 - 1e-9) - 1e-12 * scale;
    };
    useBalls(0, 0);  // the balls about the centroids

    // The face axis most aligned with the line of centroids.
    int seed_A = -1, seed_B = -1;
    double seed_alignment = -1.0;
    for (int k = 0; k < static_cast<int>(A_.faceAxes().size()); ++k) {
      const double alignment = std::abs(A_.faceAxes()[k].dot(axis));
      if (alignment > seed_alignment) { seed_alignment = alignment; seed_A = k; }
    }
    for (int k = 0; k < static_cast<int>(B_.faceAxes().size()); ++k) {
      const double alignment = std::abs(B_.faceAxes()[k].dot(axis_B));
      if (alignment > seed_alignment) { seed_alignment = alignment; seed_A = -1; seed_B = k; }
    }
    if (seed_A >= 0 && !offerAxis(R_BA_ * A_.faceAxes()[seed_A])) return done();
    if (seed_B >= 0 && !offerAxis(B_.faceAxes()[seed_B])) return done();

    // Now the pair of balls that makes the cone narrowest: the largest (rho - threshold) / |d|.
    double best_ratio = -kInfinity;
    int best_i = 0, best_j = 0;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (rho_A[i] < 0.0 || rho_B[j] < 0.0) continue;  // centre outside the hull
        const double gap = std::abs(distance - t_A[i] - t_B[j]);
        const double slack = rho_A[i] + rho_B[j] - threshold();
        const double ratio = gap > 0.0 ? slack / gap : (slack > 0.0 ? kInfinity : -kInfinity);
        if (ratio > best_ratio) { best_ratio = ratio; best_i = i; best_j = j; }
      }
    }
    useBalls(best_i, best_j);
    const Vec3& d_B = d_B_;
    const double d2 = d_.squaredNorm();

    for (int k = 0; k < static_cast<int>(A_.faceAxes().size()); ++k) {
      if (k == seed_A) continue;
      const Vec3& n_A = A_.faceAxes()[k];
      if (std::abs(n_A.dot(d_)) < rho_ - threshold()) continue;  // both orientations skipped
      if (!offerAxis(R_BA_ * n_A)) return done();
    }
    for (int k = 0; k < static_cast<int>(B_.faceAxes().size()); ++k) {
      if (k == seed_B) continue;
      const Vec3& n_B = B_.faceAxes()[k];
      if (std::abs(n_B.dot(d_B)) < rho_ - threshold()) continue;
      if (!offerAxis(n_B)) return done();
    }

    // Edge pairs, over the directions of B that can hold an axis in the cone.
    // (Per-thread scratch: the directions of B as columns, without allocating per query.)
    thread_local std::vector<double> x, y, z, margin;
    thread_local std::vector<int> kept;
    x.clear();
    y.clear();
    z.clear();
    double tau = rho_ - threshold();
    for (const Vec3& e_B : B_.edgeDirections()) {
      const double along = e_B.dot(d_B);
      if (tau > 0.0 && d2 - along * along < tau * tau) continue;
      x.push_back(e_B.x());
      y.push_back(e_B.y());
      z.push_back(e_B.z());
    }
    const int n = static_cast<int>(x.size());
    margin.resize(n);
    kept.resize(n);
    for (const Vec3& e_A : A_.edgeDirections()) {
      tau = rho_ - threshold();
      const double along = e_A.dot(d_);
      if (tau > 0.0 && d2 - along * along < tau * tau) continue;
      const Vec3 e_A_B = R_BA_ * e_A;     // e_A in B's frame
      const Vec3 w_B = d_B.cross(e_A_B);  // (e_A x e_B).d = e_B.(d x e_A)
      // Screen the whole row first (a loop without branches): keep |l.d|^2 >= tau^2 |l|^2,
      // with |l|^2 = 1 - c^2 under-estimated against rounding. tau only grows along the row.
      const double tau2 = tau > 0.0 ? tau * tau : -1.0;
      for (int k = 0; k < n; ++k) {
        const double c = e_A_B.x() * x[k] + e_A_B.y() * y[k] + e_A_B.z() * z[k];
        const double s = w_B.x() * x[k] + w_B.y() * y[k] + w_B.z() * z[k];
        margin[k] = s * s - tau2 * (1.0 - c * c - 1e-15);
      }
      int survivors = 0;
      for (int k = 0; k < n; ++k) {
        kept[survivors] = k;
        survivors += margin[k] >= 0.0 ? 1 : 0;
      }
      for (int m = 0; m < survivors; ++m) {
        const int k = kept[m];
        const Vec3 l_B = e_A_B.cross(Vec3(x[k], y[k], z[k]));
        const double length = l_B.norm();
        if (length < kParallelEdgeSine) continue;  // parallel edges: covered by the face normals
        if (!offerAxis(l_B / length)) return done();
      }
    }
    return done();
  }

 private:
  // Exits above `bound_` cannot win (equal ones may: the bound is no candidate).
  double threshold() const { return std::min(best_, bound_); }
  bool canWin(double lower_bound) const { return lower_bound < best_ && lower_bound <= bound_; }

  // Both orientations of the unit axis l_B (B's frame), the one against d first.
  bool offerAxis(const Vec3& l_B) {
    const double s = l_B.dot(d_B_);
    const double sign = s <= 0.0 ? 1.0 : -1.0;  // u = sign l has u.d = -|s|
    if (canWin(rho_ - std::abs(s)) && !offerDirection(sign * l_B, 0)) return false;
    if (canWin(rho_ + std::abs(s)) && !offerDirection(-sign * l_B, 1)) return false;
    return true;
  }

  // exit(u) from the exact supports (u_B: u in B's frame). Support hints are
  // kept per orientation (towards or away from d) and per 45-degree sector about
  // the line of centroids: the last supports found nearby, so that climbing is
  // short, and their Minkowski point g = v_B - v_A gives exit(u) >= u.g for free.
  bool offerDirection(const Vec3& u_B, int side) {
    const double x = u_B.dot(t1_B_), y = u_B.dot(t2_B_);
    const int sector = (x < 0.0 ? 4 : 0) + (y < 0.0 ? 2 : 0) + (std::abs(x) < std::abs(y) ? 1 : 0);
    if (!canWin(u_B.dot(g_B_[side][sector]))) return true;
    const Vec3 u = R_AB_ * u_B;
    const int support_A = climb(A_, -u, hint_A_[side][sector]);
    const int support_B = climb(B_, u_B, hint_B_[side][sector]);
    setHints(side, sector, support_A, support_B);
    const double exit = u_B.dot(B_.vertices()[support_B]) + u.dot(p_AB_ - A_.vertices()[support_A]);
    if (exit < best_) {
      best_ = exit;
      normal_A_ = u;
    }
    return exit >= 0.0 || !early_;  // exit < 0: u separates
  }

  void setHints(int side, int sector, int support_A, int support_B) {
    hint_A_[side][sector] = support_A;
    hint_B_[side][sector] = support_B;
    g_B_[side][sector] = B_.vertices()[support_B] + R_BA_ * (p_AB_ - A_.vertices()[support_A]);
  }

  const ConvexPolyhedron& A_;
  const ConvexPolyhedron& B_;
  Mat3 R_AB_, R_BA_;
  Vec3 p_AB_;
  bool early_;
  Vec3 d_ = Vec3::Zero();
  double rho_ = 0.0;
  double best_ = kInfinity;
  double bound_ = kInfinity;
  Vec3 normal_A_ = Vec3::UnitZ();
  Vec3 d_B_ = Vec3::Zero();                          // d in B's frame
  Vec3 t1_B_ = Vec3::UnitX(), t2_B_ = Vec3::UnitY();  // B's frame, orthogonal to the line of centroids
  int hint_A_[2][8] = {}, hint_B_[2][8] = {};        // [side][sector]
  Vec3 g_B_[2][8];                                   // their Minkowski points, B's frame
};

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
