// PCD v0.7 (pointclouds.org/documentation/tutorials/pcd_file_format.html) as
// PCL writes it: ascii, binary (packed rows) and binary_compressed (LZF of the
// data field by field).
#include "cloud_fields.hpp"
#include "lzf.hpp"

#include "core/huge_pages.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace unpile::cloud {
namespace {

std::size_t count(const std::string& s, const std::string& key) {
  std::size_t n = 0;
  std::size_t used = 0;
  try {
    n = std::stoull(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s[0] == '-') bad("PCD " + key + " '" + s + "' is not a count");
  return n;
}

struct PcdHeader {
  std::vector<Field> fields;
  std::size_t width = 0, height = 1, points = 0;
  bool has_points = false;
  std::string data;
  CloudHeader cloud;
};

std::size_t rowSize(const std::vector<Field>& fields) {
  std::size_t n = 0;
  for (const Field& f : fields) n += static_cast<std::size_t>(f.size) * f.count;
  return n;
}

// Rows laid out as LabelledPoint is: x y z float32 and label uint32, as unpile
// writes them. Copied whole, they are read 5-10 times faster than field by field.
bool rowsAreLabelledPoints(const std::vector<Field>& fields) {
  static_assert(sizeof(LabelledPoint) == 16 && std::endian::native == std::endian::little);
  const char* names[] = {"x", "y", "z", "label"};
  if (fields.size() != 4) return false;
  for (int k = 0; k < 4; ++k)
    if (fields[k].name != names[k] || fields[k].size != 4 || fields[k].count != 1 || fields[k].type != (k < 3 ? 'F' : 'U'))
      return false;
  return true;
}

// Points from packed little-endian rows.
std::vector<LabelledPoint> binaryRows(const char* data, const std::vector<Field>& fields, const Columns& columns,
                                      std::size_t n) {
  std::vector<LabelledPoint> points;
  if (rowsAreLabelledPoints(fields)) {
    reserveOnHugePages(points, n);
    points.resize(n);
    if (n > 0) std::memcpy(points.data(), data, n * sizeof(LabelledPoint));  // an empty cloud may have no data pointer
    return points;
  }
  points.reserve(n);
  std::vector<double> values(fields.size());
  const char* p = data;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      values[k] = binaryValue(p, fields[k], false);
      p += static_cast<std::size_t>(fields[k].size) * fields[k].count;
    }
    points.push_back(makePoint(values, columns));
  }
  return points;
}

std::vector<LabelledPoint> asciiRows(const std::string& text, const std::vector<Field>& fields, const Columns& columns,
                                     std::size_t n) {
  std::vector<LabelledPoint> points;
  points.reserve(std::min(n, text.size() / 2));  // at least two characters a point: POINTS cannot make it huge
  std::vector<double> values(fields.size());
  std::istringstream in(text);
  std::string token;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < fields.size(); ++k)
      for (int c = 0; c < fields[k].count; ++c) {
        if (!(in >> token)) bad("PCD ascii data ends at point " + std::to_string(i) + " of " + std::to_string(n));
        if (c == 0) values[k] = textValue(token, fields[k]);
      }
    points.push_back(makePoint(values, columns));
  }
  return points;
}

// binary_compressed: uint32 compressed size, uint32 size, then LZF of every
// point's first field, every point's second field, ...
std::string uncompressedRows(std::string_view bytes, std::size_t pos, const std::vector<Field>& fields,
                             std::size_t n) {
  if (bytes.size() < pos + 8) bad("PCD binary_compressed data ends before its sizes");
  std::uint32_t packed = 0, unpacked = 0;
  std::memcpy(&packed, bytes.data() + pos, 4);
  std::memcpy(&unpacked, bytes.data() + pos + 4, 4);
  const std::size_t row = rowSize(fields);
  if (unpacked != row * n)
    bad("PCD binary_compressed holds " + std::to_string(unpacked) + " bytes, " + std::to_string(n) + " points of " +
        std::to_string(row) + " need " + std::to_string(row * n));
  if (bytes.size() - pos - 8 < packed) bad("PCD binary_compressed data is truncated");
  const std::string columns = lzfDecompress(bytes.data() + pos + 8, packed, unpacked);
  std::string rows(columns.size(), '\0');
  std::size_t column_start = 0, row_offset = 0;
  for (const Field& f : fields) {
    const std::size_t w = static_cast<std::size_t>(f.size) * f.count;
    for (std::size_t i = 0; i < n; ++i) std::memcpy(&rows[i * row + row_offset], &columns[column_start + i * w], w);
    column_start += w * n;
    row_offset += w;
  }
  return rows;
}

// The header lines up to DATA; `pos` is left at the first data byte.
PcdHeader readHeader(std::string_view bytes, std::size_t& pos) {
  PcdHeader h;
  std::vector<std::string> counts;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) bad("PCD header without DATA");
    std::istringstream line(std::string(bytes.substr(pos, eol - pos)));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    std::vector<std::string> items;
    for (std::string s; line >> s;) items.push_back(s);
    auto one = [&] {
      if (items.size() != 1) bad("PCD " + key + " needs one value");
      return count(items[0], key);
    };
    if (key == "FIELDS") {
      for (const std::string& s : items) h.fields.push_back({s});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (items.size() != h.fields.size())
        bad("PCD " + key + " has " + std::to_string(items.size()) + " entries for " + std::to_string(h.fields.size()) +
            " FIELDS");
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (key == "SIZE") h.fields[k].size = static_cast<int>(std::min<std::size_t>(count(items[k], key), 1024));
        if (key == "TYPE") h.fields[k].type = items[k].size() == 1 ? items[k][0] : '?';
        if (key == "COUNT") h.fields[k].count = static_cast<int>(std::min<std::size_t>(count(items[k], key), 1 << 20));
      }
    } else if (key == "WIDTH") {
      h.width = one();
    } else if (key == "HEIGHT") {
      h.height = one();
    } else if (key == "POINTS") {
      h.points = one();
      h.has_points = true;
    } else if (key == "VIEWPOINT") {
      if (items.size() != 7) bad("PCD VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz)");
      double v[7];
      for (int k = 0; k < 7; ++k) v[k] = textValue(items[k], {"VIEWPOINT", 'F', 8});
      h.cloud.viewpoint_position = Vec3(v[0], v[1], v[2]);
      h.cloud.viewpoint_orientation = Quat(v[3], v[4], v[5], v[6]);
    } else if (key == "DATA") {
      if (items.size() != 1) bad("PCD DATA needs one kind (ascii, binary, binary_compressed)");
      h.data = items[0];
      return h;
    }
  }
  bad("PCD header without DATA");
}

}  // namespace

Cloud decodePcd(std::string_view bytes) {
  std::size_t pos = 0;
  PcdHeader h = readHeader(bytes, pos);
  for (const Field& f : h.fields) checkType(f, "PCD");
  const Columns columns = findColumns(h.fields, "PCD");
  const std::size_t n = h.has_points ? h.points : h.width * h.height;
  if (h.width > 0 && h.height > 0 && h.width * h.height != n)
    bad("PCD WIDTH x HEIGHT is " + std::to_string(h.width) + " x " + std::to_string(h.height) + " but POINTS is " +
        std::to_string(n));
  const std::size_t row = rowSize(h.fields);
  Cloud cloud;
  cloud.header = h.cloud;
  if (h.height > 1) {
    cloud.header.width = h.width;
    cloud.header.height = h.height;
  }
  if (h.data == "ascii") {
    cloud.points = asciiRows(std::string(bytes.substr(pos)), h.fields, columns, n);
  } else if (h.data == "binary") {
    if ((bytes.size() - pos) / row < n) bad("PCD binary data holds fewer than POINTS " + std::to_string(n) + " points");
    cloud.points = binaryRows(bytes.data() + pos, h.fields, columns, n);
  } else if (h.data == "binary_compressed") {
    if (n > (std::size_t{1} << 32) / row) bad("PCD binary_compressed cloud larger than 4 GB");
    cloud.points = binaryRows(uncompressedRows(bytes, pos, h.fields, n).data(), h.fields, columns, n);
  } else {
    bad("PCD DATA " + h.data + " is not ascii, binary or binary_compressed");
  }
  return cloud;
}

}  // namespace unpile::cloud
