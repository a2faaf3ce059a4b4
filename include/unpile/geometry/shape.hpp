#pragma once
// An object's shape: one convex polyhedron, or several that move together
// (a concave object decomposed into convex pieces, thesis §4.2.4).
#include <unpile/geometry/polyhedron.hpp>

#include <memory>
#include <vector>

namespace unpile {

struct ShapePart {
  ConvexPolyhedron hull;
  Isometry3 X_OP = Isometry3::Identity();  // part P in the object frame O
};

class Shape {
 public:
  Shape() = default;
  explicit Shape(std::vector<ShapePart> parts);
  explicit Shape(ConvexPolyhedron hull);

  const std::vector<ShapePart>& parts() const { return parts_; }
  double volume() const { return volume_; }
  // Volume centroid in the object frame: the centre of mass under uniform density.
  const Vec3& centroid() const { return centroid_; }
  Aabb aabb(const Isometry3& X_WO) const;

 private:
  std::vector<ShapePart> parts_;
  double volume_ = 0.0;
  Vec3 centroid_ = Vec3::Zero();
};

}  // namespace unpile
