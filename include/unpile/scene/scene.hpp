#pragma once
// The scene model: rigid objects with shapes, poses in unpile's z-up internal
// frame, and the physical bounds the analysis may assume (docs/format.md).
#include <unpile/geometry/shape.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile {

struct SceneObject {
  std::string id;
  Shape shape;
  Isometry3 X_WO = Isometry3::Identity();  // object pose in the (z-up) world
  bool is_static = false;                  // never moves, never removed, may support
  double mass_min = 1.0;                   // kg, bounds of the unknown mass
  double mass_max = 50.0;
  double friction = 0.5;                   // largest friction coefficient mu
  bool from_container = false;             // added by a container preset, not by the file
  // Diffuse reflectivity in [0, 1] at the range sensors' wavelength, from the
  // optional "material" field; unset: the sensor model's default (sensing module).
  std::optional<double> reflectivity;

  Vec3 centreOfMass() const { return X_WO * shape.centroid(); }
  Aabb aabb() const { return shape.aabb(X_WO); }
};

struct Scene {
  std::vector<SceneObject> objects;

  std::optional<int> find(const std::string& id) const;
  int movableCount() const;
  std::vector<int> movableObjects() const;  // indices of the movable objects, in scene order
  std::vector<std::string> idsOf(const std::vector<int>& indices) const;  // the objects' ids, in the same order
};

}  // namespace unpile
