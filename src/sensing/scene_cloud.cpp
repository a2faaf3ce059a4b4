// The cloud a scene file names, read and turned into the internal frame.
#include <unpile/core/error.hpp>
#include <unpile/sensing/scene_cloud.hpp>

#include <cmath>
#include <filesystem>

namespace unpile {

Vec3List cloudInWorld(const SceneDocument& doc, const std::vector<LabelledPoint>& cloud) {
  const Mat3 R_IS = doc.q_IS.toRotationMatrix();  // once, not a quaternion product per point
  Vec3List points(cloud.size());
  for (std::size_t k = 0; k < cloud.size(); ++k) points[k] = rotatedPoint(R_IS, cloud[k]);
  return points;
}

std::optional<std::vector<LabelledPoint>> readSceneScan(const SceneDocument& doc) {
  const auto field = doc.json.find("cloud");
  if (field == doc.json.end() || field->is_null()) return std::nullopt;
  if (!field->is_string() || field->get<std::string>().empty())
    throw InputError(doc.name, "", "cloud", "must be the path of a PCD or PLY file");
  std::filesystem::path path = field->get<std::string>();
  if (path.is_relative()) path = (sceneFolder(doc.name) / path).lexically_normal();
  if (!std::filesystem::is_regular_file(path)) throw InputError(doc.name, "", "cloud", "no such file: " + path.string());
  std::vector<LabelledPoint> points;
  try {
    points = readCloud(path.string()).points;
  } catch (const std::exception& e) {
    throw InputError(doc.name, "", "cloud", path.string() + ": " + e.what());
  }
  std::erase_if(points, [](const LabelledPoint& p) {
    return !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z);
  });
  return points;
}

std::optional<Vec3List> readSceneCloud(const SceneDocument& doc) {
  std::optional<std::vector<LabelledPoint>> scan = readSceneScan(doc);
  if (!scan) return std::nullopt;
  return cloudInWorld(doc, *scan);
}

}  // namespace unpile
