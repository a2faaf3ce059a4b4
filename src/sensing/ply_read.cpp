// PLY (paulbourke.net/dataformats/ply) with its elements in any order: every
// element is read through, the vertex element's x y z (label) kept, PCL's
// camera element (view_p*, *_axis*, viewport*) taken as the viewpoint.
#include "cloud_fields.hpp"

#include <algorithm>
#include <array>
#include <sstream>

namespace unpile::cloud {
namespace {

struct Property {
  Field field;
  bool list = false;
  Field count;  // type of a list's length
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

Field plyType(const std::string& type, const std::string& name) {
  static const std::pair<const char*, Field> kTypes[] = {
      {"float", {"", 'F', 4}},  {"float32", {"", 'F', 4}}, {"double", {"", 'F', 8}}, {"float64", {"", 'F', 8}},
      {"uint", {"", 'U', 4}},   {"uint32", {"", 'U', 4}},  {"int", {"", 'I', 4}},    {"int32", {"", 'I', 4}},
      {"uchar", {"", 'U', 1}},  {"uint8", {"", 'U', 1}},   {"char", {"", 'I', 1}},   {"int8", {"", 'I', 1}},
      {"ushort", {"", 'U', 2}}, {"uint16", {"", 'U', 2}},  {"short", {"", 'I', 2}},  {"int16", {"", 'I', 2}}};
  for (const auto& [t, field] : kTypes)
    if (type == t) {
      Field f = field;
      f.name = name;
      return f;
    }
  bad("PLY property '" + name + "' has unknown type '" + type + "'");
}

// The data after end_header, one value at a time.
class Values {
 public:
  Values(std::string_view bytes, std::size_t pos, const std::string& format)
      : bytes_(bytes), pos_(pos), binary_(format != "ascii"), swap_(format == "binary_big_endian"),
        text_(binary_ ? std::string() : std::string(bytes.substr(pos))) {}

  double next(const Field& f, const std::string& element) {
    if (binary_) {
      if (bytes_.size() - pos_ < static_cast<std::size_t>(f.size))
        bad("PLY data ends in element '" + element + "' property '" + f.name + "'");
      const double v = binaryValue(bytes_.data() + pos_, f, swap_);
      pos_ += f.size;
      return v;
    }
    std::string token;
    if (!(text_ >> token)) bad("PLY data ends in element '" + element + "' property '" + f.name + "'");
    return textValue(token, f);
  }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  bool binary_, swap_;
  std::istringstream text_;
};

// PCL's PLYWriter camera element: the sensor origin, the rows of its rotation
// and the organized cloud's size (viewportx columns, viewporty rows).
constexpr std::array<const char*, 14> kCamera = {"view_px", "view_py", "view_pz", "x_axisx", "x_axisy",
                                                 "x_axisz", "y_axisx", "y_axisy", "y_axisz", "z_axisx",
                                                 "z_axisy", "z_axisz", "viewportx", "viewporty"};

}  // namespace

Cloud decodePly(std::string_view bytes) {
  if (bytes.rfind("ply", 0) != 0) bad("not a PLY file (no 'ply' first line)");
  std::size_t pos = 0;
  std::string format;
  std::vector<Element> elements;
  std::size_t cols = 0, rows = 0;
  Cloud cloud;
  for (;;) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) bad("PLY header without end_header");
    std::istringstream line(std::string(bytes.substr(pos, eol - pos)));
    pos = eol + 1;
    std::string key;
    if (!(line >> key)) continue;
    if (key == "end_header") break;
    if (key == "format") {
      line >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        bad("PLY format '" + format + "' is not ascii, binary_little_endian or binary_big_endian");
    } else if (key == "element") {
      Element e;
      if (!(line >> e.name >> e.count)) bad("PLY element line needs a name and a count");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) bad("PLY property before any element");
      Property p;
      std::string type, name;
      line >> type;
      if (type == "list") {
        std::string count_type;
        line >> count_type >> type >> name;
        p.list = true;
        p.count = plyType(count_type, name);
        if (p.count.type == 'F') bad("PLY list '" + name + "' has a float length");
      } else {
        line >> name;
      }
      p.field = plyType(type, name);
      elements.back().properties.push_back(p);
    } else if (key == "obj_info") {  // PCL: obj_info num_cols W / num_rows H
      std::string what;
      std::size_t n = 0;
      if (line >> what >> n) (what == "num_cols" ? cols : what == "num_rows" ? rows : n) = n;
    } else if (key == "comment") {  // unpile before the camera element: comment viewpoint tx ty tz qw qx qy qz
      std::string what;
      double v[7];
      if (line >> what && what == "viewpoint" && line >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6]) {
        cloud.header.viewpoint_position = Vec3(v[0], v[1], v[2]);
        cloud.header.viewpoint_orientation = Quat(v[3], v[4], v[5], v[6]);
      }
    }
  }
  if (format.empty()) bad("PLY header without format");
  int vertex_count = 0;
  for (const Element& e : elements) vertex_count += e.name == "vertex";
  if (vertex_count != 1) bad("PLY file needs one vertex element, it has " + std::to_string(vertex_count));

  Values values(bytes, pos, format);
  std::array<double, kCamera.size()> camera{};
  std::array<bool, kCamera.size()> has{};
  for (const Element& e : elements) {
    if (e.properties.empty() && e.name != "vertex") continue;  // nothing to read, whatever its count says
    std::vector<Field> fields;
    for (const Property& p : e.properties) fields.push_back(p.field);
    Columns columns;
    if (e.name == "vertex") {
      for (const Property& p : e.properties)
        if (p.list && (p.field.name == "x" || p.field.name == "y" || p.field.name == "z" || p.field.name == "label"))
          bad("PLY vertex property '" + p.field.name + "' is a list");
      columns = findColumns(fields, "PLY vertex element");
      if (e.count > bytes.size()) bad("PLY vertex count " + std::to_string(e.count) + " exceeds the file size");
      cloud.points.reserve(e.count);
    }
    std::vector<double> first(fields.size());
    for (std::size_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.list) {
          first[k] = values.next(p.field, e.name);
          continue;
        }
        const double n = values.next(p.count, e.name);
        if (!(n >= 0 && n <= static_cast<double>(bytes.size())))
          bad("PLY element '" + e.name + "' list '" + p.field.name + "' has length " + std::to_string(n));
        for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) values.next(p.field, e.name);
      }
      if (e.name == "vertex") cloud.points.push_back(makePoint(first, columns));
      if (e.name == "camera" && i == 0)
        for (std::size_t k = 0; k < fields.size(); ++k)
          for (std::size_t c = 0; c < kCamera.size(); ++c)
            if (fields[k].name == kCamera[c]) camera[c] = first[k], has[c] = true;
    }
  }
  auto all = [&](std::size_t from, std::size_t to) { return std::all_of(&has[from], &has[to], [](bool b) { return b; }); };
  if (all(0, 3)) cloud.header.viewpoint_position = Vec3(camera[0], camera[1], camera[2]);
  if (all(3, 12)) {
    Mat3 rows_of_r;
    rows_of_r << camera[3], camera[4], camera[5], camera[6], camera[7], camera[8], camera[9], camera[10], camera[11];
    if (!((rows_of_r * rows_of_r.transpose() - Mat3::Identity()).norm() < 1e-3 && rows_of_r.determinant() > 0))
      bad("PLY camera axes are not a rotation");
    cloud.header.viewpoint_orientation = Quat(rows_of_r).normalized();
  }
  if (all(12, 14) && camera[12] >= 1 && camera[13] > 1 && camera[12] * camera[13] <= 1e18)
    cols = static_cast<std::size_t>(camera[12]), rows = static_cast<std::size_t>(camera[13]);
  if (rows > 1) {
    if (cols * rows != cloud.points.size())
      bad("PLY organized size " + std::to_string(cols) + " x " + std::to_string(rows) + " is not its " +
          std::to_string(cloud.points.size()) + " vertices");
    cloud.header.width = cols;
    cloud.header.height = rows;
  }
  return cloud;
}

}  // namespace unpile::cloud
