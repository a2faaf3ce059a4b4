#pragma once
// Python objects <-> nlohmann::json, directly (no text in between), so that a
// NaN in a dict reaches the scene reader, which names the field.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace unpile::python {

// dict, list, tuple, str, bool, int, float, None, and anything with tolist()
// (numpy arrays and scalars). Throws py::type_error for other objects.
nlohmann::json toJson(pybind11::handle object);
pybind11::object toPython(const nlohmann::json& json);

}  // namespace unpile::python
