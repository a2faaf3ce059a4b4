#include "json_convert.hpp"

#include <string>

namespace py = pybind11;

namespace unpile::python {

nlohmann::json toJson(py::handle object) {
  if (object.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(object)) return object.cast<bool>();  // before int: bool is an int in Python
  if (py::isinstance<py::int_>(object)) {
    try {
      return object.cast<long long>();
    } catch (const py::cast_error&) {
    }
    try {
      return object.cast<unsigned long long>();  // seeds up to 2^64 - 1
    } catch (const py::cast_error&) {
      return object.cast<double>();  // beyond 64 bits
    }
  }
  if (py::isinstance<py::float_>(object)) return object.cast<double>();
  if (py::isinstance<py::str>(object)) return object.cast<std::string>();
  if (py::isinstance<py::dict>(object)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : object.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw py::type_error("JSON object keys must be strings, got " + py::repr(key).cast<std::string>());
      out[key.cast<std::string>()] = toJson(value);
    }
    return out;
  }
  if (py::isinstance<py::list>(object) || py::isinstance<py::tuple>(object)) {
    nlohmann::json out = nlohmann::json::array();
    for (py::handle item : object) out.push_back(toJson(item));
    return out;
  }
  if (py::hasattr(object, "tolist")) return toJson(object.attr("tolist")());
  throw py::type_error("cannot write " + py::repr(object).cast<std::string>() + " as JSON");
}

py::object toPython(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const nlohmann::json& item : json) out.append(toPython(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : json.items()) out[py::str(key)] = toPython(value);
      return out;
    }
    default:
      throw py::type_error("JSON value of unsupported type (binary)");
  }
}

}  // namespace unpile::python
