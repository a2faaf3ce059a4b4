#pragma once
// Inertia tensors of uniform solids, for the formats that carry them (URDF):
// the second moment of volume summed over the tetrahedra that join the centroid
// to the triangulated faces (each is det(A) A C A^T, C the covariance of the
// canonical tetrahedron; Kallay, "Computing the Moment of Inertia of a Solid
// Defined by a Triangle Mesh", J. Graphics Tools 11(2), 2006).
#include <unpile/geometry/shape.hpp>

namespace unpile {

// About the hull's centroid, in its own frame, for density 1 (kg m^2 per kg/m^3).
Mat3 unitDensityInertia(const ConvexPolyhedron& hull);

// About the shape's centroid, in the object frame, for a uniform solid of `mass`
// (kg); overlapping parts count twice, as in Shape::volume.
Mat3 shapeInertia(const Shape& shape, double mass);

}  // namespace unpile
