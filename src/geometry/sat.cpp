#include <unpile/geometry/sat.hpp>
#include <unpile/geometry/tolerances.hpp>

#include <cmath>
#include <limits>

namespace unpile {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Keeps the axis of least overlap. Both signs of an axis are one candidate: A can
// leave B along +l (moving by maxB - minA) or along -l (moving by maxA - minB).
struct BestAxis {
  double depth = kInfinity;
  Vec3 normal_A = Vec3::UnitZ();
  // Returns false when the axis separates the hulls.
  bool offer(const Vec3& l, double min_A, double max_A, double min_B, double max_B) {
    const double push_positive = max_B - min_A;
    const double push_negative = max_A - min_B;
    const double overlap = std::min(push_positive, push_negative);
    if (overlap < depth) {
      depth = overlap;
      normal_A = push_positive < push_negative ? l : Vec3(-l);
    }
    return overlap >= 0.0;
  }
};

// 15 axes with analytic projection radii (Gottschalk's OBB test, made exact:
// cross axes are normalised so the overlap is a true distance).
Penetration boxBox(const Vec3& a, const Vec3& b, const Mat3& R_AB, const Vec3& p_AB, const Mat3& R_WA,
                   SatMode mode) {
  BestAxis best;
  const bool early = mode == SatMode::kEarlyExit;
  auto offer = [&](const Vec3& l, double r_A, double r_B) {
    const double s = l.dot(p_AB);
    return best.offer(l, -r_A, r_A, s - r_B, s + r_B) || !early;
  };
  const Mat3 absR = R_AB.cwiseAbs();
  for (int i = 0; i < 3; ++i)
    if (!offer(Vec3::Unit(i), a[i], absR.row(i).dot(b))) return {best.depth, R_WA * best.normal_A};
  for (int j = 0; j < 3; ++j)
    if (!offer(R_AB.col(j), absR.col(j).dot(a), b[j])) return {best.depth, R_WA * best.normal_A};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Vec3 l = Vec3::Unit(i).cross(R_AB.col(j));
      const double length = l.norm();
      if (length < kParallelEdgeSine) continue;
      l /= length;
      if (!offer(l, l.cwiseAbs().dot(a), (R_AB.transpose() * l).cwiseAbs().dot(b)))
        return {best.depth, R_WA * best.normal_A};
    }
  }
  return {best.depth, R_WA * best.normal_A};
}

// Projects both hulls on axes given in A's frame. Support hints are kept per
// hull and direction: consecutive axes are close, so hill climbing is short.
class AxisProjector {
 public:
  AxisProjector(const ConvexPolyhedron& A, const ConvexPolyhedron& B, const Mat3& R_AB, const Vec3& p_AB)
      : A_(A), B_(B), R_BA_(R_AB.transpose()), p_AB_(p_AB) {}

  bool offer(const Vec3& l, BestAxis& best) {
    hint_A_max_ = A_.support(l, hint_A_max_);
    hint_A_min_ = A_.support(-l, hint_A_min_);
    const Vec3 l_B = R_BA_ * l;
    hint_B_max_ = B_.support(l_B, hint_B_max_);
    hint_B_min_ = B_.support(-l_B, hint_B_min_);
    const double shift = l.dot(p_AB_);
    return best.offer(l, l.dot(A_.vertices()[hint_A_min_]), l.dot(A_.vertices()[hint_A_max_]),
                      l_B.dot(B_.vertices()[hint_B_min_]) + shift, l_B.dot(B_.vertices()[hint_B_max_]) + shift);
  }

 private:
  const ConvexPolyhedron& A_;
  const ConvexPolyhedron& B_;
  Mat3 R_BA_;
  Vec3 p_AB_;
  int hint_A_max_ = 0, hint_A_min_ = 0, hint_B_max_ = 0, hint_B_min_ = 0;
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

  BestAxis best;
  AxisProjector projector(A, B, R_AB, p_AB);
  const bool early = mode == SatMode::kEarlyExit;
  auto done = [&] { return Penetration{best.depth, R_WA * best.normal_A}; };

  for (const Vec3& n : A.faceAxes())
    if (!projector.offer(n, best) && early) return done();
  Vec3List edges_B;
  edges_B.reserve(B.edgeDirections().size());
  for (const Vec3& e : B.edgeDirections()) edges_B.push_back(R_AB * e);
  for (const Vec3& n : B.faceAxes())
    if (!projector.offer(R_AB * n, best) && early) return done();
  for (const Vec3& e_A : A.edgeDirections()) {
    for (const Vec3& e_B : edges_B) {
      Vec3 l = e_A.cross(e_B);
      const double length = l.norm();
      if (length < kParallelEdgeSine) continue;  // covered by the face normals
      if (!projector.offer(l / length, best) && early) return done();
    }
  }
  return done();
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
