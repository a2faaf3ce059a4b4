#pragma once
// Typed access to JSON fields that turns every bad value into an InputError
// naming the file, the object and the field's path.
#include <unpile/core/error.hpp>
#include <unpile/core/types.hpp>
#include <unpile/io/limits.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace unpile::io {

// `text` with control characters escaped, so that an error message stays one line
// whatever strings the file holds (ids, type names, file names).
std::string oneLine(const std::string& text);

class FieldContext {
 public:
  FieldContext(std::string file, std::string object, std::string prefix = "")
      : file_(std::move(file)), object_(std::move(object)), prefix_(std::move(prefix)) {}

  FieldContext nested(const std::string& field) const { return {file_, object_, path(field)}; }
  // The empty field names the prefix itself (the object or array being checked).
  std::string path(const std::string& field) const {
    return prefix_.empty() ? field : field.empty() ? prefix_ : prefix_ + "." + field;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

  const nlohmann::json& required(const nlohmann::json& parent, const std::string& field) const;
  const nlohmann::json* optional(const nlohmann::json& parent, const std::string& field) const;

  double number(const nlohmann::json& value, const std::string& field) const;
  double positive(const nlohmann::json& value, const std::string& field) const;
  // A number in [lo, hi]; the message names the range and its unit.
  double within(const nlohmann::json& value, const std::string& field, double lo, double hi,
                const std::string& unit) const;
  // A positive length within [kMinExtent, kMaxExtent].
  double extent(const nlohmann::json& value, const std::string& field) const;
  int integer(const nlohmann::json& value, const std::string& field) const;
  bool boolean(const nlohmann::json& value, const std::string& field) const;
  std::string string(const nlohmann::json& value, const std::string& field) const;
  Vec3 vec3(const nlohmann::json& value, const std::string& field) const;
  // A position as [x, y, z] or, as in geometry_msgs/Point, {"x": …, "y": …, "z": …}.
  Vec3 point(const nlohmann::json& value, const std::string& field) const;
  // [x, y, z, w] or, as in geometry_msgs/Quaternion, {"x": …, "y": …, "z": …, "w": …}; normalised.
  Quat quaternion(const nlohmann::json& value, const std::string& field) const;
  const nlohmann::json& object(const nlohmann::json& value, const std::string& field) const;
  const nlohmann::json& array(const nlohmann::json& value, const std::string& field) const;

 private:
  std::string file_, object_, prefix_;
};

}  // namespace unpile::io
