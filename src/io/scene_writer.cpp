#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace unpile {

Vec3 toFileFrame(const SceneDocument& doc, const Vec3& v_I) { return doc.q_IS.conjugate() * v_I; }

nlohmann::json sceneJson(const SceneDocument& doc, const Scene& scene) {
  nlohmann::json out = doc.json;
  const Quat q_SI = doc.q_IS.conjugate();
  for (size_t k = 0; k < doc.object_of_entry.size(); ++k) {
    const int i = doc.object_of_entry[k];
    const Isometry3& moved = scene.objects[i].X_WO;
    if (moved.matrix() == doc.scene.objects[i].X_WO.matrix()) continue;  // keep the author's notation
    const Vec3 p = q_SI * moved.translation();
    const Quat q = (q_SI * Quat(moved.linear())).normalized();
    nlohmann::json& pose = out["objects"][k]["pose"];
    pose.erase("rpy");
    pose["position"] = {p.x(), p.y(), p.z()};
    pose["orientation"] = {q.x(), q.y(), q.z(), q.w()};
  }
  return out;
}

void writeJson(const nlohmann::json& json, const std::string& path) {
  const std::string text = json.dump(2) + "\n";
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  const std::filesystem::path target(path);
  const std::filesystem::path temp = target.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text) || !out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::filesystem::rename(temp, target);
}

}  // namespace unpile
