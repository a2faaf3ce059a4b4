#include <unpile/sensing/cloud_io.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace unpile {
namespace {

static_assert(std::endian::native == std::endian::little, "binary clouds are written little endian");

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void appendFloat(std::string& out, float v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

void appendDouble(std::string& out, double v) {
  char buffer[40];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

template <class T>
void appendRaw(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

[[noreturn]] void bad(const std::string& what) { throw std::runtime_error("point cloud: " + what); }

// A whole-number header item within [lo, hi], or bad input naming it.
std::uint64_t headerNumber(const std::string& item, const std::string& what, std::uint64_t lo, std::uint64_t hi) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
  if (ec != std::errc() || end != item.data() + item.size() || v < lo || v > hi)
    bad(what + " must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
        oneLine(item) + "'");
  return v;
}

struct Field {
  std::string name;
  char type = 'F';  // F, U, I
  int size = 4;
  int count = 1;
};

double readValue(const char* p, const Field& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      if (f.size == 8) { double v; std::memcpy(&v, p, 8); return v; }
      break;
    case 'U':
      if (f.size == 1) return static_cast<unsigned char>(*p);
      if (f.size == 2) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      break;
    case 'I':
      if (f.size == 1) return static_cast<signed char>(*p);
      if (f.size == 2) { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      break;
  }
  bad("unsupported field type " + std::string(1, f.type) + std::to_string(f.size));
}

// Points from rows of fields, ascii (whitespace separated) or packed binary.
std::vector<LabelledPoint> readRows(const std::string& bytes, std::size_t pos, const std::vector<Field>& fields,
                                    std::size_t count, bool binary) {
  int ix = -1, iy = -1, iz = -1, il = -1;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (fields[k].name == "x") ix = static_cast<int>(k);
    if (fields[k].name == "y") iy = static_cast<int>(k);
    if (fields[k].name == "z") iz = static_cast<int>(k);
    if (fields[k].name == "label") il = static_cast<int>(k);
  }
  if (ix < 0 || iy < 0 || iz < 0) bad("no x y z fields");
  std::vector<LabelledPoint> points;
  points.reserve(std::min(count, bytes.size()));  // the header's count is only believed as far as the bytes go
  std::vector<double> values;
  std::istringstream text(binary ? std::string() : bytes.substr(pos));
  std::size_t row_size = 0;
  for (const Field& f : fields) row_size += static_cast<std::size_t>(f.size) * f.count;
  if (binary && bytes.size() < pos + row_size * count) bad("truncated binary data");
  for (std::size_t i = 0; i < count; ++i) {
    values.clear();
    const char* row = bytes.data() + pos + i * row_size;
    for (const Field& f : fields)
      for (int c = 0; c < f.count; ++c) {
        if (binary) {
          values.push_back(readValue(row, f));
          row += f.size;
        } else {
          double v;
          std::string token;
          if (!(text >> token)) bad("truncated ascii data");
          if (token == "nan" || token == "NaN") v = std::numeric_limits<double>::quiet_NaN();
          else
            try { v = std::stod(token); } catch (const std::exception&) { bad("bad number '" + token + "'"); }
          values.push_back(v);
        }
      }
    auto at = [&](int k) {  // first value of field k
      std::size_t offset = 0;
      for (int j = 0; j < k; ++j) offset += fields[j].count;
      return values[offset];
    };
    LabelledPoint p;
    p.x = static_cast<float>(at(ix));
    p.y = static_cast<float>(at(iy));
    p.z = static_cast<float>(at(iz));
    if (il >= 0 && !(at(il) >= 0.0 && at(il) <= std::numeric_limits<std::uint32_t>::max()))
      bad("label out of range (0 to 2^32 - 1)");
    p.label = il >= 0 ? static_cast<std::uint32_t>(at(il)) : 0u;
    points.push_back(p);
  }
  return points;
}

std::vector<LabelledPoint> decodePcd(const std::string& bytes) {
  std::size_t pos = 0;
  std::vector<Field> fields;
  std::size_t points = 0;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) bad("PCD header without DATA");
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    std::vector<std::string> items;
    for (std::string s; line >> s;) items.push_back(s);
    if (key == "FIELDS") {
      for (const std::string& s : items) fields.push_back({s});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (items.size() != fields.size()) bad("PCD " + key + " does not match FIELDS");
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (key == "SIZE") fields[k].size = static_cast<int>(headerNumber(items[k], "PCD SIZE", 1, 8));
        if (key == "TYPE") fields[k].type = items[k].empty() ? '?' : items[k][0];
        if (key == "COUNT") fields[k].count = static_cast<int>(headerNumber(items[k], "PCD COUNT", 1, 65536));
      }
    } else if (key == "POINTS" && !items.empty()) {
      points = headerNumber(items[0], "PCD POINTS", 0, std::numeric_limits<std::uint32_t>::max());
    } else if (key == "DATA") {
      if (items.empty()) bad("PCD DATA without a kind");
      if (items[0] == "ascii") return readRows(bytes, pos, fields, points, false);
      if (items[0] == "binary") return readRows(bytes, pos, fields, points, true);
      bad("PCD DATA " + items[0] + " is not supported (ascii, binary)");
    }
  }
  bad("PCD header without DATA");
}

std::vector<LabelledPoint> decodePly(const std::string& bytes) {
  if (bytes.rfind("ply", 0) != 0) bad("not a PLY file");
  std::size_t pos = 0;
  std::vector<Field> fields;
  std::size_t vertices = 0;
  bool binary = false, in_vertex = false;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) bad("PLY header without end_header");
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    if (!(line >> key)) continue;
    if (key == "format") {
      std::string kind;
      line >> kind;
      if (kind == "binary_little_endian") binary = true;
      else if (kind != "ascii") bad("PLY format " + kind + " is not supported");
    } else if (key == "element") {
      std::string name;
      std::size_t n = 0;
      line >> name >> n;
      if (in_vertex || !fields.empty()) in_vertex = false;  // later elements follow the vertices
      if (name == "vertex" && fields.empty()) {
        in_vertex = true;
        vertices = n;
      }
    } else if (key == "property" && in_vertex) {
      std::string type, name;
      line >> type >> name;
      if (type == "list") bad("PLY vertex list properties are not supported");
      static const std::pair<const char*, Field> kTypes[] = {
          {"float", {"", 'F', 4}}, {"float32", {"", 'F', 4}}, {"double", {"", 'F', 8}}, {"float64", {"", 'F', 8}},
          {"uint", {"", 'U', 4}},  {"uint32", {"", 'U', 4}},  {"int", {"", 'I', 4}},    {"int32", {"", 'I', 4}},
          {"uchar", {"", 'U', 1}}, {"uint8", {"", 'U', 1}},   {"char", {"", 'I', 1}},   {"int8", {"", 'I', 1}},
          {"ushort", {"", 'U', 2}}, {"uint16", {"", 'U', 2}}, {"short", {"", 'I', 2}},  {"int16", {"", 'I', 2}}};
      Field f{"", '?', 0};
      for (const auto& [t, field] : kTypes)
        if (type == t) f = field;
      if (f.size == 0) bad("PLY property type " + type + " is not supported");
      f.name = name;
      fields.push_back(f);
    } else if (key == "end_header") {
      return readRows(bytes, pos, fields, vertices, binary);
    }
  }
  bad("PLY header without end_header");
}

}  // namespace

CloudFormat cloudFormatFromPath(const std::string& path) {
  const std::string p = lower(path);
  auto ends = [&](const std::string& s) { return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0; };
  if (ends(".pcd")) return CloudFormat::pcd;
  if (ends(".ply")) return CloudFormat::ply;
  throw std::invalid_argument("the cloud file name must end in .pcd or .ply");
}

std::string encodeCloud(const std::vector<LabelledPoint>& points, CloudFormat format, bool binary,
                        const CloudHeader& header) {
  std::string out;
  out.reserve(128 + points.size() * (binary ? 16 : 40));
  const Vec3& t = header.viewpoint_position;
  const Quat q = header.viewpoint_orientation.normalized();
  auto numbers = [&](std::initializer_list<double> values) {
    bool first = true;
    for (double v : values) {
      if (!first) out += ' ';
      first = false;
      appendDouble(out, v);
    }
  };
  if (format == CloudFormat::pcd) {
    out += "# .PCD v0.7 - Point Cloud Data file format\n";
    for (const std::string& c : header.comments) out += "# " + oneLine(c) + "\n";
    out += "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";
    out += "WIDTH " + std::to_string(points.size()) + "\nHEIGHT 1\nVIEWPOINT ";
    numbers({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
    out += "\nPOINTS " + std::to_string(points.size()) + "\nDATA " + (binary ? "binary" : "ascii") + "\n";
  } else {
    out += std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") + " 1.0\n";
    for (const std::string& c : header.comments) out += "comment " + oneLine(c) + "\n";
    out += "comment viewpoint ";
    numbers({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
    out += "\nelement vertex " + std::to_string(points.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\nproperty uint label\nend_header\n";
  }
  for (const LabelledPoint& p : points) {
    if (binary) {
      appendRaw(out, p.x);
      appendRaw(out, p.y);
      appendRaw(out, p.z);
      appendRaw(out, p.label);
    } else {
      appendFloat(out, p.x);
      out += ' ';
      appendFloat(out, p.y);
      out += ' ';
      appendFloat(out, p.z);
      out += ' ';
      out += std::to_string(p.label);
      out += '\n';
    }
  }
  return out;
}

std::vector<LabelledPoint> decodeCloud(const std::string& bytes, CloudFormat format) {
  return format == CloudFormat::pcd ? decodePcd(bytes) : decodePly(bytes);
}

std::vector<LabelledPoint> readCloud(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return decodeCloud(s.str(), cloudFormatFromPath(path));
}

}  // namespace unpile
