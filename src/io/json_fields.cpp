#include "json_fields.hpp"

#include <climits>
#include <cstdint>
#include <cmath>
#include <cstdio>

namespace unpile::io {

std::string oneLine(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

void FieldContext::fail(const std::string& field, const std::string& problem) const {
  throw InputError(oneLine(file_), oneLine(object_), oneLine(path(field)), oneLine(problem));
}

const nlohmann::json& FieldContext::required(const nlohmann::json& parent, const std::string& field) const {
  const nlohmann::json* value = optional(parent, field);
  if (!value) fail(field, "missing");
  return *value;
}

const nlohmann::json* FieldContext::optional(const nlohmann::json& parent, const std::string& field) const {
  auto it = parent.find(field);
  return it == parent.end() ? nullptr : &*it;
}

double FieldContext::number(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_number()) fail(field, "expected a number, got " + std::string(value.type_name()));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(field, "not a finite number");
  return x;
}

double FieldContext::positive(const nlohmann::json& value, const std::string& field) const {
  const double x = number(value, field);
  if (x <= 0.0) fail(field, "must be positive, got " + value.dump());
  return x;
}

double FieldContext::within(const nlohmann::json& value, const std::string& field, double lo, double hi,
                            const std::string& unit) const {
  const double x = number(value, field);
  if (x < lo || x > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "must be between %g and %g%s%s, got ", lo, hi, unit.empty() ? "" : " ",
                  unit.c_str());
    fail(field, range + value.dump());
  }
  return x;
}

double FieldContext::extent(const nlohmann::json& value, const std::string& field) const {
  positive(value, field);
  return within(value, field, kMinExtent, kMaxExtent, "m");
}

int FieldContext::integer(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_number_integer()) fail(field, "expected an integer, got " + value.dump());
  if (value.is_number_unsigned() ? value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX)
                                 : value.get<std::int64_t>() < INT_MIN || value.get<std::int64_t>() > INT_MAX)
    fail(field, "integer out of range: " + value.dump());
  return value.get<int>();
}

bool FieldContext::boolean(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_boolean()) fail(field, "expected true or false, got " + std::string(value.type_name()));
  return value.get<bool>();
}

std::string FieldContext::string(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_string()) fail(field, "expected a string, got " + std::string(value.type_name()));
  return value.get<std::string>();
}

Vec3 FieldContext::vec3(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_array() || value.size() != 3) fail(field, "expected an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = number(value[i], field + "[" + std::to_string(i) + "]");
  return v;
}

Vec3 FieldContext::point(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_object()) {
    const Vec3 p = vec3(value, field);
    for (int i = 0; i < 3; ++i) within(value[i], field + "[" + std::to_string(i) + "]", -kMaxCoordinate, kMaxCoordinate, "m");
    return p;
  }
  const FieldContext named = nested(field);
  auto coordinate = [&](const char* axis) {
    return named.within(named.required(value, axis), axis, -kMaxCoordinate, kMaxCoordinate, "m");
  };
  return {coordinate("x"), coordinate("y"), coordinate("z")};
}

Quat FieldContext::quaternion(const nlohmann::json& value, const std::string& field) const {
  Quat q;
  if (value.is_object()) {
    const FieldContext named = nested(field);
    q = Quat(named.number(named.required(value, "w"), "w"), named.number(named.required(value, "x"), "x"),
             named.number(named.required(value, "y"), "y"), named.number(named.required(value, "z"), "z"));
  } else {
    if (!value.is_array() || value.size() != 4) fail(field, "expected [x, y, z, w]");
    q = Quat(number(value[3], field + "[3]"), number(value[0], field + "[0]"), number(value[1], field + "[1]"),
             number(value[2], field + "[2]"));
  }
  // Scaled first, so that [1e200, 0, 0, 1e200] is the rotation it means, not an overflow.
  const double largest = q.coeffs().cwiseAbs().maxCoeff();
  if (largest == 0.0) fail(field, "quaternion has zero length");
  q.coeffs() /= largest;
  return q.normalized();
}

const nlohmann::json& FieldContext::object(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_object()) fail(field, "expected an object, got " + std::string(value.type_name()));
  return value;
}

const nlohmann::json& FieldContext::array(const nlohmann::json& value, const std::string& field) const {
  if (!value.is_array()) fail(field, "expected an array, got " + std::string(value.type_name()));
  return value;
}

}  // namespace unpile::io
