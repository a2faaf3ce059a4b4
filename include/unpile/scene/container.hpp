#pragma once
// Container presets: static floor, walls and ceiling around a loading space.
#include <unpile/scene/scene.hpp>

#include <vector>

namespace unpile {

// ISO 20-foot dry container, inside dimensions (ISO 668).
struct Iso20 {
  static constexpr double kLength = 5.898;  // along x, door at x = 0
  static constexpr double kWidth = 2.352;   // along y, centred on y = 0
  static constexpr double kHeight = 2.393;  // along z, floor at z = 0
  static constexpr double kWallThickness = 0.1;
};

// The static objects `floor`, `wall_left` (+y), `wall_right` (-y), `wall_back`
// (x = length) and `ceiling`, outside the inside box, shifted by `position`.
std::vector<SceneObject> iso20Container(const Vec3& position, double friction);

}  // namespace unpile
