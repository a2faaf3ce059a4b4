#include <unpile/io/scene_io.hpp>
#include <unpile/scene/container.hpp>

#include "backend_plugin.hpp"
#include "field_typos.hpp"
#include "json_fields.hpp"
#include "mesh_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

namespace unpile {
namespace {

using io::FieldContext;
using io::oneLine;
using nlohmann::json;

constexpr int kDefaultSegments = 36;

struct Defaults {
  double mass_min = 1.0, mass_max = 50.0;
  double friction = 0.5;
};

double mass(const FieldContext& ctx, const json& value, const std::string& field) {
  ctx.positive(value, field);
  return ctx.within(value, field, kMinMass, kMaxMass, "kg");
}

void readMass(const FieldContext& ctx, const json& value, double& min, double& max) {
  if (value.is_array()) {
    if (value.size() != 2) ctx.fail("mass", "expected a number or [min, max]");
    min = mass(ctx, value[0], "mass[0]");
    max = mass(ctx, value[1], "mass[1]");
    if (min > max) ctx.fail("mass", "min " + value[0].dump() + " exceeds max " + value[1].dump());
  } else {
    min = max = mass(ctx, value, "mass");
  }
}

double readFriction(const FieldContext& ctx, const json& value) {
  const double mu = ctx.number(value, "friction");
  if (mu < 0.0) ctx.fail("friction", "must not be negative");
  return ctx.within(value, "friction", 0.0, kMaxFriction, "");
}

int readSegments(const FieldContext& ctx, const json& shape) {
  const json* s = ctx.optional(shape, "segments");
  if (!s) return kDefaultSegments;
  const int segments = ctx.integer(*s, "segments");
  if (segments < 3 || segments > kMaxSegments)
    ctx.fail("segments", "must be between 3 and " + std::to_string(kMaxSegments));
  return segments;
}

// Pose fields: position, and orientation [x, y, z, w] or rpy (fixed-axis roll,
// pitch, yaw); position and orientation may also be named as in geometry_msgs/Pose.
Isometry3 readPose(const FieldContext& ctx, const json& pose) {
  ctx.object(pose, "");
  Isometry3 X = Isometry3::Identity();
  X.translation() = ctx.point(ctx.required(pose, "position"), "position");
  const json* q = ctx.optional(pose, "orientation");
  const json* rpy = ctx.optional(pose, "rpy");
  if (q && rpy) ctx.fail("orientation", "give either orientation or rpy, not both");
  if (q) {
    X.linear() = ctx.quaternion(*q, "orientation").toRotationMatrix();
  } else if (rpy) {
    const Vec3 a = ctx.vec3(*rpy, "rpy");
    X.linear() = (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

// A "mesh" shape's vertices, one list per mesh in the file: the file relative to the
// scene's folder, its units scaled by "scale" (default 1: metres).
std::vector<Vec3List> readMesh(const FieldContext& ctx, const json& shape, const std::filesystem::path& folder) {
  std::filesystem::path file = ctx.string(ctx.required(shape, "file"), "file");
  if (file.empty()) ctx.fail("file", "must name a mesh file");
  if (file.is_relative()) file = (folder / file).lexically_normal();
  double scale = 1.0;
  if (const json* s = ctx.optional(shape, "scale")) scale = ctx.positive(*s, "scale");
  if (!std::filesystem::is_regular_file(file)) ctx.fail("file", "no such file: " + file.string());
  std::vector<Vec3List> meshes;
  try {
    meshes = io::readMeshFile(file.string());
  } catch (const MissingBackend&) {
    throw;
  } catch (const std::runtime_error& e) {
    ctx.fail("file", file.string() + ": " + e.what());
  }
  for (Vec3List& mesh : meshes)
    for (Vec3& v : mesh) {
      v *= scale;
      if (!v.allFinite() || v.cwiseAbs().maxCoeff() > kMaxExtent)
        ctx.fail("file", file.string() + ": a vertex beyond " + std::to_string(kMaxExtent) + " m of the origin");
    }
  return meshes;
}

ConvexPolyhedron readConvexPart(const FieldContext& ctx, const json& shape, const std::string& type,
                                const std::filesystem::path& folder) {
  try {
    if (type == "box") {
      const json& size_json = ctx.required(shape, "size");
      const Vec3 size = ctx.vec3(size_json, "size");
      if ((size.array() <= 0.0).any()) ctx.fail("size", "extents must be positive");
      for (int i = 0; i < 3; ++i) ctx.extent(size_json[i], "size[" + std::to_string(i) + "]");
      return ConvexPolyhedron::box(size);
    }
    if (type == "cylinder") {
      const double r = ctx.extent(ctx.required(shape, "radius"), "radius");
      const double h = ctx.extent(ctx.required(shape, "height"), "height");
      return ConvexPolyhedron::cylinder(r, h, readSegments(ctx, shape));
    }
    if (type == "barrel") {
      const double r = ctx.extent(ctx.required(shape, "radius"), "radius");
      const double r_mid = ctx.extent(ctx.required(shape, "radius_mid"), "radius_mid");
      const double h = ctx.extent(ctx.required(shape, "height"), "height");
      if (r_mid < r) ctx.fail("radius_mid", "must be at least radius (the barrel is widest at mid height)");
      return ConvexPolyhedron::barrel(r, r_mid, h, readSegments(ctx, shape));
    }
    if (type == "convex") {
      const json& list = ctx.array(ctx.required(shape, "vertices"), "vertices");
      if (list.size() > static_cast<size_t>(kMaxConvexVertices))
        ctx.fail("vertices", "at most " + std::to_string(kMaxConvexVertices) + " vertices, got " +
                                 std::to_string(list.size()));
      Vec3List points;
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string field = "vertices[" + std::to_string(i) + "]";
        points.push_back(ctx.vec3(list[i], field));
        for (int j = 0; j < 3; ++j)
          ctx.within(list[i][j], field + "[" + std::to_string(j) + "]", -kMaxExtent, kMaxExtent, "m");
      }
      if (points.size() < 4) ctx.fail("vertices", "fewer than 4 vertices");
      return ConvexPolyhedron::hull(points);
    }
    if (type == "mesh") {  // the hull of every vertex in the file
      Vec3List points;
      for (const Vec3List& mesh : readMesh(ctx, shape, folder)) points.insert(points.end(), mesh.begin(), mesh.end());
      return ConvexPolyhedron::hull(points);
    }
  } catch (const std::invalid_argument& e) {
    ctx.fail(type == "convex" ? "vertices" : type == "mesh" ? "file" : "type", e.what());
  }
  ctx.fail("type", "unknown shape type '" + type + "' (box, cylinder, barrel, convex, mesh, compound)");
}

Shape readShape(const FieldContext& ctx, const json& shape, const std::filesystem::path& folder) {
  ctx.object(shape, "");
  const std::string type = ctx.string(ctx.required(shape, "type"), "type");
  const json* convex_parts = type == "mesh" ? ctx.optional(shape, "convex_parts") : nullptr;
  if (convex_parts && ctx.boolean(*convex_parts, "convex_parts")) {  // one convex part per mesh in the file
    std::vector<ShapePart> parts;
    for (const Vec3List& mesh : readMesh(ctx, shape, folder)) {
      try {
        parts.push_back({ConvexPolyhedron::hull(mesh)});
      } catch (const std::invalid_argument& e) {
        ctx.fail("file", "part " + std::to_string(parts.size()) + ": " + e.what());
      }
    }
    return Shape(std::move(parts));
  }
  if (type != "compound") return Shape(readConvexPart(ctx, shape, type, folder));
  const json& parts = ctx.array(ctx.required(shape, "parts"), "parts");
  if (parts.empty()) ctx.fail("parts", "a compound needs at least one part");
  std::vector<ShapePart> result;
  for (size_t i = 0; i < parts.size(); ++i) {
    const FieldContext part_ctx = ctx.nested("parts[" + std::to_string(i) + "]");
    part_ctx.object(parts[i], "");
    const std::string part_type = part_ctx.string(part_ctx.required(parts[i], "type"), "type");
    if (part_type == "compound") part_ctx.fail("type", "compound parts must be convex shapes");
    ShapePart part{readConvexPart(part_ctx, parts[i], part_type, folder)};
    if (const json* pose = part_ctx.optional(parts[i], "pose")) part.X_OP = readPose(part_ctx.nested("pose"), *pose);
    result.push_back(std::move(part));
  }
  return Shape(std::move(result));
}

// "material": a name ("black", ...) or {"reflectivity": r} with r in [0, 1]
// (an object may carry more fields there; they are kept on rewrite). Unset
// reflectivity: the sensor model's default.
std::optional<double> readMaterial(const FieldContext& ctx, const json& value) {
  static const std::pair<const char*, double> kNamed[] = {
      {"white", 0.9}, {"cardboard", 0.7}, {"wood", 0.5}, {"grey", 0.4}, {"gray", 0.4},
      {"dark", 0.15}, {"black", 0.05}};
  if (value.is_string()) {
    const std::string name = ctx.string(value, "material");
    for (const auto& [known, r] : kNamed)
      if (name == known) return r;
    ctx.fail("material", "unknown material '" + name +
                             "' (white, cardboard, wood, grey, dark, black, or {\"reflectivity\": r})");
  }
  ctx.object(value, "material");
  const json* reflectivity = ctx.nested("material").optional(value, "reflectivity");
  if (!reflectivity) return std::nullopt;  // other material properties: kept, not used
  const double r = ctx.number(*reflectivity, "material.reflectivity");
  if (r < 0.0 || r > 1.0) ctx.fail("material.reflectivity", "must be between 0 and 1");
  return r;
}

SceneObject readObject(const std::string& file, const json& entry, size_t index, const Defaults& defaults,
                       const Isometry3& X_IS, const std::filesystem::path& folder) {
  const FieldContext root(file, "");
  const std::string where = "objects[" + std::to_string(index) + "]";
  root.object(entry, where);
  SceneObject o;
  o.id = root.string(root.nested(where).required(entry, "id"), where + ".id");
  if (o.id.empty()) root.fail(where + ".id", "id must not be empty");
  const FieldContext ctx(file, o.id);
  o.shape = readShape(ctx.nested("shape"), ctx.required(entry, "shape"), folder);
  o.X_WO = X_IS * readPose(ctx.nested("pose"), ctx.required(entry, "pose"));
  if (const json* s = ctx.optional(entry, "static")) o.is_static = ctx.boolean(*s, "static");
  o.mass_min = defaults.mass_min;
  o.mass_max = defaults.mass_max;
  if (const json* m = ctx.optional(entry, "mass")) readMass(ctx, *m, o.mass_min, o.mass_max);
  o.friction = defaults.friction;
  if (const json* f = ctx.optional(entry, "friction")) o.friction = readFriction(ctx, *f);
  if (const json* m = ctx.optional(entry, "material")) o.reflectivity = readMaterial(ctx, *m);
  return o;
}

// A field's path in the document: keys and array indices from the top level.
struct Step {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};
using Path = std::vector<Step>;

std::string pathString(Path::const_iterator begin, Path::const_iterator end) {
  std::string s;
  for (auto it = begin; it != end; ++it) {
    if (it->is_index) {
      s += '[';
      s += std::to_string(it->index);
      s += ']';
    } else {
      if (!s.empty()) s += '.';
      s += it->key;
    }
  }
  return s;
}

// Rejects the value at `path`, naming the object when the path lies in objects[k]
// and that entry has an id, and the field relative to the object.
[[noreturn]] void failAt(const std::string& file, const json& doc, const Path& path, const std::string& problem) {
  if (path.size() > 2 && !path[0].is_index && path[0].key == "objects" && path[1].is_index && doc.is_object()) {
    const auto objects = doc.find("objects");
    if (objects != doc.end() && objects->is_array() && path[1].index < objects->size()) {
      const json& entry = (*objects)[path[1].index];
      const auto id = entry.is_object() ? entry.find("id") : entry.end();
      if (entry.is_object() && id != entry.end() && id->is_string() && !id->get_ref<const std::string&>().empty())
        FieldContext(file, id->get<std::string>()).fail(pathString(path.begin() + 2, path.end()), problem);
    }
  }
  FieldContext(file, "").fail(pathString(path.begin(), path.end()), problem);
}

// True, with `path` naming it, when `value` holds a NaN or an infinity anywhere
// (also in fields the reader does not know, which would be written as null).
bool findNonFinite(const json& value, Path& path) {
  if (value.is_number_float()) return !std::isfinite(value.get<double>());
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) {
      path.push_back({key});
      if (findNonFinite(item, path)) return true;
      path.pop_back();
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      path.push_back({"", i, true});
      if (findNonFinite(value[i], path)) return true;
      path.pop_back();
    }
  }
  return false;
}

// nlohmann rejects a number too large for a double (1e999) with out_of_range 406,
// not a parse error, and without saying where. This SAX pass finds its path.
class OverflowLocator : public nlohmann::json_sax<json> {
 public:
  Path path;               // of the value being parsed when parsing stopped
  std::string token;       // the offending number as written
  std::size_t position = 0;
  bool overflow = false;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { path.push_back({}); return true; }
  bool key(string_t& key) override { path.back().key = key; return true; }
  bool end_object() override { path.pop_back(); return value(); }
  bool start_array(std::size_t) override { path.push_back({"", 0, true}); return true; }
  bool end_array() override { path.pop_back(); return value(); }
  bool parse_error(std::size_t pos, const std::string& last_token, const nlohmann::detail::exception& e) override {
    overflow = e.id == 406;
    position = pos;
    token = last_token;
    return false;
  }

 private:
  bool value() {
    if (!path.empty() && path.back().is_index) ++path.back().index;
    return true;
  }
};

[[noreturn]] void failOverflow(std::string text, const std::string& name) {
  OverflowLocator first;
  json::sax_parse(text, &first);
  if (!first.overflow) throw InputError(oneLine(name), "", "", "unreadable JSON: number out of range");
  // Parse a copy with the overflowing numbers replaced, so that the object's id is
  // known even when it comes after the bad number.
  json repaired;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    OverflowLocator next;
    if (json::sax_parse(text, &next)) {
      repaired = json::parse(text, nullptr, false);
      break;
    }
    const std::size_t at = next.overflow ? text.rfind(next.token, next.position) : std::string::npos;
    if (at == std::string::npos) break;
    text.replace(at, next.token.size(), "0");
  }
  failAt(name, repaired, first.path, "number out of range (not finite): " + first.token);
}

// nlohmann's parser and the json destructor recurse once per level, so a file of
// 40,000 nested arrays would overflow the stack: such nesting is refused first.
bool nestedTooDeep(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

json parseText(const std::string& text, const std::string& name) {
  if (nestedTooDeep(text))
    throw InputError(oneLine(name), "", "",
                     "unreadable JSON: nested deeper than " + std::to_string(kMaxNesting) + " levels");
  try {
    return json::parse(text);
  } catch (const json::out_of_range&) {
    failOverflow(text, name);
  } catch (const json::exception& e) {
    throw InputError(oneLine(name), "", "", std::string("unreadable JSON: ") + e.what());
  }
}

}  // namespace

SceneDocument parseScene(const json& input, const std::string& name) {
  const FieldContext ctx(name, "");
  SceneDocument doc;
  doc.name = name;
  doc.json = input;
  ctx.object(input, "(top level)");
  Path bad;
  if (findNonFinite(input, bad)) failAt(name, input, bad, "not a finite number");
  doc.warnings = io::likelyTypos(input, name);

  if (const json* up = ctx.optional(input, "up")) {
    const Vec3 u = ctx.vec3(*up, "up");
    const double largest = u.cwiseAbs().maxCoeff();  // scaled first: [0, 1e200, 0] is y up
    if (largest == 0.0) ctx.fail("up", "must not be the zero vector");
    doc.q_IS = Quat::FromTwoVectors((u / largest).normalized(), kUp);
  }
  const Isometry3 X_IS(doc.q_IS);

  Defaults defaults;
  if (const json* d = ctx.optional(input, "defaults")) {
    const FieldContext dctx = ctx.nested("defaults");
    ctx.object(*d, "defaults");
    if (const json* m = dctx.optional(*d, "mass")) readMass(dctx, *m, defaults.mass_min, defaults.mass_max);
    if (const json* f = dctx.optional(*d, "friction")) defaults.friction = readFriction(dctx, *f);
  }

  const json& objects = ctx.array(ctx.required(input, "objects"), "objects");
  if (objects.size() > static_cast<size_t>(kMaxObjects))
    ctx.fail("objects", "at most " + std::to_string(kMaxObjects) + " objects, got " + std::to_string(objects.size()));
  std::set<std::string> ids;
  for (size_t k = 0; k < objects.size(); ++k) {
    SceneObject o = readObject(name, objects[k], k, defaults, X_IS, sceneFolder(name));
    if (!ids.insert(o.id).second) FieldContext(name, o.id).fail("id", "duplicate id");
    doc.object_of_entry.push_back(static_cast<int>(doc.scene.objects.size()));
    doc.scene.objects.push_back(std::move(o));
  }

  if (const json* c = ctx.optional(input, "container")) {
    const FieldContext cctx = ctx.nested("container");
    ctx.object(*c, "container");
    const std::string type = cctx.string(cctx.required(*c, "type"), "type");
    if (type != "iso20") cctx.fail("type", "unknown container type '" + type + "' (iso20)");
    Vec3 position = Vec3::Zero();
    if (const json* p = cctx.optional(*c, "position")) position = cctx.point(*p, "position");
    doc.container_position = doc.q_IS * position;
    for (SceneObject& wall : iso20Container(doc.q_IS * position, defaults.friction)) {
      if (!ids.insert(wall.id).second)
        FieldContext(name, wall.id).fail("id", "duplicate id: the iso20 container adds an object of this id");
      doc.scene.objects.push_back(std::move(wall));
    }
  }
  return doc;
}

namespace {

json readJsonText(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), {});
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(oneLine(path), "", "", "cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  return parseText(text, path);
}

}  // namespace

SceneDocument readScene(const std::string& path) { return parseScene(readJsonText(path), path); }

SceneDocument parseSceneText(const std::string& text, const std::string& name) {
  return parseScene(parseText(text, name), name);
}

nlohmann::json readJsonFile(const std::string& path) { return readJsonText(path); }

}  // namespace unpile
