#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/container.hpp>

#include <cerrno>
#include <csignal>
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
    if (pose["position"].is_object()) {  // the geometry_msgs/Pose form stays named
      pose["position"] = {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}};
      pose["orientation"] = {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
    } else {
      pose["position"] = {p.x(), p.y(), p.z()};
      pose["orientation"] = {q.x(), q.y(), q.z(), q.w()};
    }
  }
  return out;
}

std::filesystem::path sceneFolder(const std::string& scene_name) {
  const std::filesystem::path folder =
      scene_name.empty() || scene_name == "-" ? std::filesystem::path() : std::filesystem::path(scene_name).parent_path();
  return folder.empty() ? std::filesystem::path(".") : folder;
}

nlohmann::json relocated(nlohmann::json scene_json, const SceneDocument& doc, const std::string& destination) {
  namespace fs = std::filesystem;
  auto folderOf = [](const std::string& file) { return fs::absolute(sceneFolder(file)).lexically_normal(); };
  const fs::path from = folderOf(doc.name), to = folderOf(destination);
  if (from == to) return scene_json;  // names stay as the author wrote them
  auto rename = [&](nlohmann::json& holder, const char* field) {
    if (!holder.is_object() || !holder.contains(field) || !holder[field].is_string()) return;
    const fs::path file = holder[field].get<std::string>();
    if (file.is_relative()) holder[field] = (from / file).lexically_normal().lexically_relative(to).generic_string();
  };
  rename(scene_json, "cloud");
  if (scene_json.contains("objects") && scene_json["objects"].is_array())
    for (nlohmann::json& object : scene_json["objects"]) {
      if (!object.is_object() || !object.contains("shape")) continue;
      nlohmann::json& shape = object["shape"];
      rename(shape, "file");
      if (shape.is_object() && shape.contains("parts") && shape["parts"].is_array())
        for (nlohmann::json& part : shape["parts"]) rename(part, "file");
    }
  return scene_json;
}

namespace {

nlohmann::json positionJson(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

nlohmann::json poseJson(const Isometry3& X) {
  const Quat q(X.linear());
  return {{"position", positionJson(X.translation())}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

nlohmann::json convexJson(const ConvexPolyhedron& hull) {
  if (hull.boxHalfExtents()) return {{"type", "box"}, {"size", positionJson(2.0 * *hull.boxHalfExtents())}};
  nlohmann::json vertices = nlohmann::json::array();
  for (const Vec3& v : hull.vertices()) vertices.push_back(positionJson(v));
  return {{"type", "convex"}, {"vertices", vertices}};
}

}  // namespace

nlohmann::json newSceneJson(const Scene& scene, bool iso20_container) {
  nlohmann::json out = {{"up", {0, 0, 1}}, {"objects", nlohmann::json::array()}};
  if (iso20_container) {
    // The preset's position, recovered from where its floor is (a shifted container stays shifted).
    // The walls take their friction from the defaults; every other object states its own.
    Vec3 position = Vec3::Zero();
    for (const SceneObject& o : scene.objects)
      if (o.from_container && o.id == "floor") {
        position = o.X_WO.translation() - iso20Container(Vec3::Zero(), o.friction).front().X_WO.translation();
        out["defaults"] = {{"friction", o.friction}};
      }
    out["container"] = {{"type", "iso20"}, {"position", positionJson(position)}};
  }
  for (const SceneObject& o : scene.objects) {
    if (iso20_container && o.from_container) continue;
    nlohmann::json shape;
    const auto& parts = o.shape.parts();
    if (parts.size() == 1 && parts[0].X_OP.matrix().isIdentity()) {
      shape = convexJson(parts[0].hull);
    } else {
      shape = {{"type", "compound"}, {"parts", nlohmann::json::array()}};
      for (const ShapePart& part : parts) {
        nlohmann::json p = convexJson(part.hull);
        p["pose"] = poseJson(part.X_OP);
        shape["parts"].push_back(p);
      }
    }
    nlohmann::json entry = {{"id", o.id}, {"shape", shape}, {"pose", poseJson(o.X_WO)}};
    if (o.is_static) entry["static"] = true;
    if (o.mass_min == o.mass_max) entry["mass"] = o.mass_min;
    else entry["mass"] = {o.mass_min, o.mass_max};
    entry["friction"] = o.friction;
    out["objects"].push_back(entry);
  }
  return out;
}

void writeJson(const nlohmann::json& json, const std::string& path) { writeText(json.dump(2) + "\n", path); }

namespace {

namespace fs = std::filesystem;

// What `path` finally names: symbolic links followed, even to a file not yet there.
fs::path throughLinks(fs::path path) {
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(path, error))) return path;
    const fs::path next = fs::read_symlink(path, error);
    if (error) throw std::runtime_error("cannot write " + path.string() + ": " + error.message());
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  throw std::runtime_error("cannot write " + path.string() + ": too many levels of symbolic links");
}

// writeText's temporary beside `target`: .NAME.unpile-tmp.PID, hidden and marked
// as unpile's, so that writers in two processes never share one, a leftover names
// the process that left it, and no file of the user's is taken for one.
const std::string kTemporaryMark = ".unpile-tmp.";

fs::path temporaryOf(const fs::path& target) {
  return target.parent_path() / ("." + target.filename().string() + kTemporaryMark + std::to_string(::getpid()));
}

bool running(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

// Removes the temporaries in `folder` of dead processes: of the file named
// `of_file`, or of any file when it is empty.
void removeStale(const fs::path& folder, const std::string& of_file) {
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const size_t mark = name.rfind(kTemporaryMark);
    if (name[0] != '.' || mark == std::string::npos || mark < 2) continue;
    if (!of_file.empty() && name.compare(1, mark - 1, of_file) != 0) continue;
    const std::string digits = name.substr(mark + kTemporaryMark.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    std::error_code ignored;
    if (pid > 0 && !running(pid) && it->is_regular_file(ignored)) fs::remove(it->path(), ignored);
  }
}

void writeOrFail(const fs::path& file, const std::string& text, const std::string& path) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace

void checkWritable(const std::string& path) {
  if (path.empty() || path == "-") return;
  const fs::path target = throughLinks(path);
  std::error_code error;
  if (fs::is_directory(fs::status(target, error))) throw std::runtime_error("cannot write " + path + ": it is a folder");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(fs::status(folder, error)))
    throw std::runtime_error("cannot write " + path + ": no folder " + folder.string());
  if (::access(fs::exists(target, error) ? target.c_str() : folder.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write " + path + ": permission denied");
}

void writeText(const std::string& text, const std::string& path) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  // A link is written through (the link stays), a FIFO or a device is written
  // into, never replaced; a regular file is replaced whole by renaming a
  // finished temporary beside it onto it.
  const fs::path target = throughLinks(path);
  std::error_code error;
  const fs::file_status status = fs::status(target, error);
  if (fs::is_directory(status)) throw std::runtime_error("cannot write " + path + ": it is a folder");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    writeOrFail(target, text, path);
    return;
  }
  const fs::path temp = temporaryOf(target);
  try {
    writeOrFail(temp, text, path);
    fs::rename(temp, target);
  } catch (...) {
    fs::remove(temp, error);
    throw;
  }
}

void removeStaleTemporaries(const std::string& path) {
  if (path.empty() || path == "-") return;
  const fs::path target = throughLinks(path);
  removeStale(target.has_parent_path() ? target.parent_path() : fs::path("."), target.filename().string());
}

void removeStaleTemporariesIn(const std::string& folder) { removeStale(folder, ""); }

}  // namespace unpile
