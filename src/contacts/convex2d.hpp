#pragma once
// Small convex sets in a plane: hulls and their intersection, for contact regions.
// A set is given by its hull's vertices: 1 (a point), 2 (a segment) or >= 3
// (a polygon, counter-clockwise).
#include <unpile/core/types.hpp>

#include <vector>

namespace unpile::contacts_detail {

using Vec2List = std::vector<Vec2, Eigen::aligned_allocator<Vec2>>;

// Hull of the points with duplicates and collinear points (within eps metres) removed.
Vec2List convexHull(Vec2List points, double eps);

// Intersection of two convex sets as a hull. Point-point and point-segment
// touches give an empty set (they carry no stable contact).
Vec2List intersect(const Vec2List& p, const Vec2List& q, double eps);

}  // namespace unpile::contacts_detail
