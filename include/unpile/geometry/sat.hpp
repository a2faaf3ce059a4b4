#pragma once
// Exact depth of penetration (DOP) and minimum translation vector (MTV) of two
// convex polyhedra by the separating axis theorem (thesis §4.1.1, Algorithm 4.1).
//
// The candidate axes are the facet normals of the Minkowski difference A - B:
// the face normals of both hulls and the cross products of those pairs of
// edges whose arcs on the Gauss map cross (Gregorius, "The Separating Axis Test
// between Convex Polyhedra", GDC 2013). The overlap of the projections along
// any unit axis is the support of A - B in that direction, so the smallest
// overlap over the facet normals is the exact distance from the origin to the
// boundary of A - B: the translational depth of penetration (Zhang et al.,
// cited as [61]).
#include <unpile/geometry/shape.hpp>

namespace unpile {

struct Penetration {
  // Signed overlap along `normal`: > 0 the interiors intersect and translating A
  // by depth * normal separates them with the least motion; <= 0 the hulls are
  // apart (or touching) and `normal` is a separating axis with a gap of -depth.
  double depth = 0.0;
  Vec3 normal = Vec3::UnitZ();  // unit, world frame, pointing from B towards A
  bool overlapping() const { return depth > 0.0; }
};

enum class SatMode {
  kEarlyExit,  // stop at the first separating axis (collision queries)
  kAllAxes,    // test every facet normal: for apart hulls, the one of largest gap
};

Penetration penetration(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                        const Isometry3& X_WB, SatMode mode = SatMode::kEarlyExit);

// Object-level query over the parts of two shapes: the deepest overlapping part
// pair, or when none overlaps, the part pair with the smallest gap found.
Penetration penetration(const Shape& A, const Isometry3& X_WA, const Shape& B, const Isometry3& X_WB,
                        SatMode mode = SatMode::kEarlyExit);

}  // namespace unpile
