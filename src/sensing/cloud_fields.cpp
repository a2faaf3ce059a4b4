#include "cloud_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace unpile::cloud {

void bad(const std::string& what) { throw std::runtime_error(what); }

void checkType(const Field& f, const std::string& where) {
  const bool ok = f.type == 'F' ? f.size == 4 || f.size == 8
                                : (f.type == 'U' || f.type == 'I') && (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
  if (!ok) bad(where + " field '" + f.name + "': unsupported type " + std::string(1, f.type) + std::to_string(f.size));
  if (f.count < 1) bad(where + " field '" + f.name + "': COUNT must be at least 1");
}

namespace {

template <class T>
T load(const char* p, bool swap_bytes) {
  char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap_bytes) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

double binaryValue(const char* p, const Field& f, bool s) {
  switch (f.type) {
    case 'F': return f.size == 4 ? load<float>(p, s) : load<double>(p, s);
    case 'U':
      switch (f.size) {
        case 1: return load<std::uint8_t>(p, s);
        case 2: return load<std::uint16_t>(p, s);
        case 4: return load<std::uint32_t>(p, s);
        default: return static_cast<double>(load<std::uint64_t>(p, s));
      }
    default:
      switch (f.size) {
        case 1: return load<std::int8_t>(p, s);
        case 2: return load<std::int16_t>(p, s);
        case 4: return load<std::int32_t>(p, s);
        default: return static_cast<double>(load<std::int64_t>(p, s));
      }
  }
}

double textValue(std::string_view token, const Field& f) {
  std::string_view t = token;  // from_chars takes nan and inf (any case), not a leading +
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  std::from_chars_result r{};
  if (f.type == 'F' && f.size == 4) {
    float x = 0;
    r = std::from_chars(t.data(), t.data() + t.size(), x);
    v = x;
  } else {
    r = std::from_chars(t.data(), t.data() + t.size(), v);
  }
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    bad("field '" + f.name + "': bad number '" + std::string(token) + "'");
  return v;
}

Columns findColumns(const std::vector<Field>& fields, const std::string& where) {
  Columns c;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const Field& f = fields[k];
    int* slot = f.name == "x" ? &c.x : f.name == "y" ? &c.y : f.name == "z" ? &c.z : f.name == "label" ? &c.label : nullptr;
    if (!slot) continue;
    if (*slot >= 0) bad(where + " has two fields '" + f.name + "'");
    *slot = static_cast<int>(k);
    if (slot != &c.label && (f.type != 'F' || f.count != 1))
      bad(where + " field '" + f.name + "' must be one float or double");
    if (slot == &c.label && f.type == 'F') bad(where + " field 'label' must be an integer");
  }
  if (c.x < 0 || c.y < 0 || c.z < 0) bad(where + " has no x y z fields");
  return c;
}

LabelledPoint makePoint(const std::vector<double>& values, const Columns& c) {
  LabelledPoint p;
  p.x = static_cast<float>(values[c.x]);
  p.y = static_cast<float>(values[c.y]);
  p.z = static_cast<float>(values[c.z]);
  if (c.label >= 0) {
    const double l = values[c.label];
    if (!(l >= 0 && l <= std::numeric_limits<std::uint32_t>::max()))
      bad("label " + std::to_string(l) + " is not in 0 .. 2^32 - 1");
    p.label = static_cast<std::uint32_t>(l);
  }
  return p;
}

}  // namespace unpile::cloud
