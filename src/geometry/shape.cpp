#include <unpile/geometry/shape.hpp>

namespace unpile {

Shape::Shape(ConvexPolyhedron hull) : Shape(std::vector<ShapePart>{ShapePart{std::move(hull)}}) {}

Shape::Shape(std::vector<ShapePart> parts) : parts_(std::move(parts)) {
  Vec3 moment = Vec3::Zero();
  for (const ShapePart& part : parts_) {
    volume_ += part.hull.volume();
    moment += part.hull.volume() * (part.X_OP * part.hull.centroid());
  }
  // Overlapping parts are counted twice; compounds are expected to be disjoint pieces.
  if (volume_ > 0.0) centroid_ = moment / volume_;
}

Aabb Shape::aabb(const Isometry3& X_WO) const {
  Aabb box;
  for (const ShapePart& part : parts_) box.extend(part.hull.aabb(X_WO * part.X_OP));
  return box;
}

}  // namespace unpile
