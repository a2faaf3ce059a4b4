#pragma once
// Small scenes built in tests: boxes as SceneObjects, and scene JSON for tests
// that go through the reader (tests/data/analysis holds the larger ones).
#include <unpile/scene/scene.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>
#include <string>

namespace unpile::test {

// An axis-aligned box of 10 kg centred at `centre`.
inline SceneObject box(const std::string& id, const Vec3& size, const Vec3& centre, bool is_static = false) {
  SceneObject o;
  o.id = id;
  o.shape = Shape(ConvexPolyhedron::box(size));
  o.X_WO.translation() = centre;
  o.is_static = is_static;
  o.mass_min = o.mass_max = 10.0;
  return o;
}

inline std::string analysisDataPath(const std::string& name) {
  return std::string(UNPILE_TEST_DATA) + "/analysis/" + name;
}

inline std::string ioDataPath(const std::string& name) { return std::string(UNPILE_TEST_DATA) + "/io/" + name; }

inline nlohmann::json readAnalysisJson(const std::string& name) {
  std::ifstream in(analysisDataPath(name));
  return nlohmann::json::parse(in);
}

// The entry of object `id` in a scene's "objects".
inline nlohmann::json& entry(nlohmann::json& scene, const std::string& id) {
  for (nlohmann::json& o : scene["objects"])
    if (o["id"] == id) return o;
  throw std::runtime_error("no object " + id);
}

inline nlohmann::json quatJson(const Quat& q) { return nlohmann::json::array({q.x(), q.y(), q.z(), q.w()}); }

inline nlohmann::json boxJson(const std::string& id, const Vec3& size, const Vec3& p,
                              const Quat& q = Quat::Identity()) {
  return {{"id", id},
          {"shape", {{"type", "box"}, {"size", {size.x(), size.y(), size.z()}}}},
          {"pose", {{"position", {p.x(), p.y(), p.z()}}, {"orientation", quatJson(q)}}}};
}

// A static 4 m x 4 m slab whose top is z = 0.
inline nlohmann::json floorJson() {
  nlohmann::json f = boxJson("floor", {4, 4, 0.1}, {0, 0, -0.05});
  f["static"] = true;
  return f;
}

}  // namespace unpile::test
