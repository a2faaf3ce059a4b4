#include <unpile/scene/container.hpp>

namespace unpile {
namespace {

SceneObject slab(const std::string& id, const Vec3& min, const Vec3& max, const Vec3& offset, double friction) {
  SceneObject o;
  o.id = id;
  o.shape = Shape(ConvexPolyhedron::box(max - min));
  o.X_WO.translation() = offset + 0.5 * (min + max);
  o.is_static = true;
  o.friction = friction;
  o.from_container = true;
  return o;
}

}  // namespace

std::vector<SceneObject> iso20Container(const Vec3& position, double friction) {
  constexpr double L = Iso20::kLength, W = 0.5 * Iso20::kWidth, H = Iso20::kHeight, t = Iso20::kWallThickness;
  // Floor and ceiling reach under and over the walls so the corners are closed.
  return {
      slab("floor", {0, -W - t, -t}, {L + t, W + t, 0}, position, friction),
      slab("wall_left", {0, W, 0}, {L, W + t, H}, position, friction),
      slab("wall_right", {0, -W - t, 0}, {L, -W, H}, position, friction),
      slab("wall_back", {L, -W - t, 0}, {L + t, W + t, H}, position, friction),
      slab("ceiling", {0, -W - t, H}, {L + t, W + t, H + t}, position, friction),
  };
}

}  // namespace unpile
