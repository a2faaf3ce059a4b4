#include "field_typos.hpp"

#include "json_fields.hpp"

#include <algorithm>
#include <span>
#include <string_view>

namespace unpile::io {
namespace {

using nlohmann::json;
using Names = std::span<const std::string_view>;

constexpr std::string_view kTop[] = {"up", "defaults", "container", "objects", "cloud"};
constexpr std::string_view kDefaults[] = {"mass", "friction"};
constexpr std::string_view kContainer[] = {"type", "position"};
constexpr std::string_view kObject[] = {"id", "shape", "pose", "static", "mass", "friction", "material"};
constexpr std::string_view kShape[] = {"type",     "size", "radius", "radius_mid", "height",      "segments",
                                       "vertices", "parts", "file", "scale",     "convex_parts"};
constexpr std::string_view kPart[] = {"type", "size", "radius", "radius_mid", "height", "segments", "vertices", "pose",
                                      "file", "scale"};
constexpr std::string_view kPose[] = {"position", "orientation", "rpy"};
constexpr std::string_view kMaterial[] = {"reflectivity"};

class TypoFinder {
 public:
  TypoFinder(std::string file, std::vector<std::string>& out) : file_(std::move(file)), out_(out) {}

  void check(const json& value, Names known, const std::string& object, const std::string& where) const {
    if (!value.is_object()) return;
    for (const auto& [key, item] : value.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      for (std::string_view name : known) {
        // Names of one or two letters are one edit from too much to be telling.
        if (name.size() < 3 || editDistance(key, std::string(name)) != 1) continue;
        const std::string field = where.empty() ? key : where + "." + key;
        out_.push_back(oneLine(file_) + (object.empty() ? "" : ": object '" + oneLine(object) + "'") +
                       ": field '" + oneLine(field) + "': unknown, kept as is; did you mean '" +
                       std::string(name) + "'?");
        break;
      }
    }
  }

  void checkPose(const json& entry, const std::string& object, const std::string& where) const {
    if (entry.is_object() && entry.contains("pose")) check(entry["pose"], kPose, object, where + "pose");
  }

 private:
  std::string file_;
  std::vector<std::string>& out_;
};

}  // namespace

int editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::vector<std::string> likelyTypos(const json& scene, const std::string& file) {
  std::vector<std::string> out;
  const TypoFinder finder(file, out);
  finder.check(scene, kTop, "", "");
  if (!scene.is_object()) return out;
  if (scene.contains("defaults")) finder.check(scene["defaults"], kDefaults, "", "defaults");
  if (scene.contains("container")) finder.check(scene["container"], kContainer, "", "container");
  if (!scene.contains("objects") || !scene["objects"].is_array()) return out;
  for (const json& entry : scene["objects"]) {
    if (!entry.is_object()) continue;
    const std::string id = entry.contains("id") && entry["id"].is_string() ? entry["id"].get<std::string>() : "";
    finder.check(entry, kObject, id, "");
    finder.checkPose(entry, id, "");
    if (entry.contains("material")) finder.check(entry["material"], kMaterial, id, "material");
    if (!entry.contains("shape")) continue;
    const json& shape = entry["shape"];
    finder.check(shape, kShape, id, "shape");
    if (!shape.is_object() || !shape.contains("parts") || !shape["parts"].is_array()) continue;
    for (std::size_t i = 0; i < shape["parts"].size(); ++i) {
      const std::string where = "shape.parts[" + std::to_string(i) + "]";
      finder.check(shape["parts"][i], kPart, id, where);
      finder.checkPose(shape["parts"][i], id, where + ".");
    }
  }
  return out;
}

}  // namespace unpile::io
