// Scenes: loading, saving, JSON, and building one in code through the scene reader.
#include "json_convert.hpp"
#include "bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

namespace py = pybind11;
using nlohmann::json;

namespace unpile::python {
namespace {

// One object of a scene, in the scene file's frame.
struct ObjectInfo {
  std::string id;
  bool is_static = false;
  bool from_container = false;  // a wall or floor of the "container" preset
  py::object shape;             // the "shape" entry as in a scene file
  std::vector<double> position, orientation;  // [x, y, z], [x, y, z, w]
  std::pair<double, double> mass;             // kg, [min, max]
  double friction = 0.0;
  double volume = 0.0;                        // m^3
  std::vector<double> centre_of_mass;
};

// Shapes of container walls are boxes; everything else is as the file says.
json shapeJson(const SceneDocument& doc, int index) {
  for (size_t k = 0; k < doc.object_of_entry.size(); ++k)
    if (doc.object_of_entry[k] == index) return doc.json["objects"][k]["shape"];
  const Vec3 size = 2.0 * *doc.scene.objects[index].shape.parts().front().hull.boxHalfExtents();
  return {{"type", "box"}, {"size", {size.x(), size.y(), size.z()}}};
}

ObjectInfo objectInfo(const SceneDocument& doc, const std::string& id) {
  const int i = indexOf(doc.scene, id);
  const SceneObject& o = doc.scene.objects[i];
  const Quat q = (doc.q_IS.conjugate() * Quat(o.X_WO.linear())).normalized();
  return {o.id,
          o.is_static,
          o.from_container,
          toPython(shapeJson(doc, i)),
          fileFrameList(doc, o.X_WO.translation()),
          {q.x(), q.y(), q.z(), q.w()},
          {o.mass_min, o.mass_max},
          o.friction,
          o.shape.volume(),
          fileFrameList(doc, o.centreOfMass())};
}

PyScene emptyScene() { return PyScene(parseScene({{"up", {0, 0, 1}}, {"objects", json::array()}}, "<scene>")); }

PyScene sceneFromJson(py::object value, const std::string& name) {
  if (py::isinstance<py::str>(value)) {
    try {
      value = py::module_::import("json").attr("loads")(value);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_ValueError)) throw;
      throw py::value_error(name + ": unreadable JSON: " + py::str(e.value()).cast<std::string>());
    }
  }
  return PyScene(parseScene(toJson(value), name));
}

// A scene file's object entry; fields left as None are left out (the file's defaults apply).
json objectEntry(const std::string& id, json shape, py::handle position, py::handle orientation, py::handle mass,
                 py::handle friction, bool is_static) {
  json entry = {{"id", id}, {"shape", std::move(shape)}, {"pose", {{"position", toJson(position)}}}};
  if (!orientation.is_none()) entry["pose"]["orientation"] = toJson(orientation);
  if (!mass.is_none()) entry["mass"] = toJson(mass);
  if (!friction.is_none()) entry["friction"] = toJson(friction);
  if (is_static) entry["static"] = true;
  return entry;
}

void addObject(PyScene& scene, json entry) {
  json next = scene.doc().json;
  next["objects"].push_back(std::move(entry));
  scene.reread(next);
}

void setSegments(json& shape, const std::optional<int>& segments) {
  if (segments) shape["segments"] = *segments;
}

// The keyword arguments every add_* method shares, after its shape's own.
template <typename... Shape>
auto withPose(Shape... shape) {
  return std::make_tuple(py::arg("id"), shape..., py::arg("position"), py::arg("orientation") = py::none(),
                         py::arg("mass") = py::none(), py::arg("friction") = py::none(),
                         py::arg("static") = false);
}

template <typename Class, typename Fn, typename Args>
void defAdd(Class& cls, const char* name, Fn fn, const char* doc, const Args& args) {
  std::apply([&](const auto&... arg) { cls.def(name, fn, arg..., doc); }, args);
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<ObjectInfo>(m, "SceneObject", "One object of a scene, in the scene file's frame.")
      .def_readonly("id", &ObjectInfo::id)
      .def_readonly("static", &ObjectInfo::is_static)
      .def_readonly("from_container", &ObjectInfo::from_container)
      .def_readonly("shape", &ObjectInfo::shape, "the shape as a scene-file dict")
      .def_readonly("position", &ObjectInfo::position, "[x, y, z], m")
      .def_readonly("orientation", &ObjectInfo::orientation, "quaternion [x, y, z, w]")
      .def_readonly("mass", &ObjectInfo::mass, "(min, max), kg")
      .def_readonly("friction", &ObjectInfo::friction)
      .def_readonly("volume", &ObjectInfo::volume, "m^3")
      .def_readonly("centre_of_mass", &ObjectInfo::centre_of_mass, "volume centroid [x, y, z], m")
      .def("__repr__", [](const ObjectInfo& o) {
        return "<unpile.SceneObject '" + o.id + "' " + py::str(o.shape["type"]).cast<std::string>() +
               (o.is_static ? " static>" : ">");
      });

  py::class_<PyScene> scene(m, "Scene", "A scene (docs/format.md, \"Scene file\"): objects, poses, masses, friction.");
  scene.def(py::init(&emptyScene), "An empty z-up scene, to fill with the add_* methods.")
      .def_property_readonly("name", [](const PyScene& s) { return s.doc().name; }, "the file it was read from")
      .def_property_readonly("ids", [](const PyScene& s) {
        std::vector<std::string> ids;
        for (const SceneObject& o : s.doc().scene.objects) ids.push_back(o.id);
        return ids;
      }, "every object's id, container walls included, in scene order")
      .def_property_readonly("movable_ids", [](const PyScene& s) {
        return s.doc().scene.idsOf(s.doc().scene.movableObjects());
      })
      .def("__len__", [](const PyScene& s) { return s.doc().scene.objects.size(); })
      .def("__contains__", [](const PyScene& s, const std::string& id) { return s.doc().scene.find(id).has_value(); })
      .def("object", [](const PyScene& s, const std::string& id) { return objectInfo(s.doc(), id); }, py::arg("id"),
           "The object of this id (KeyError when there is none).")
      .def("to_json", [](const PyScene& s) { return toPython(sceneJson(s.doc(), s.doc().scene)); },
           "The scene file as a dict (unknown fields kept).")
      .def("save", [](const PyScene& s, const std::filesystem::path& path) {
        writeJson(relocated(sceneJson(s.doc(), s.doc().scene), s.doc(), path.string()), path.string());
      }, py::arg("path"), "Write the scene file (whole or not at all).")
      .def("add_container", [](PyScene& s, const std::string& type, py::handle position) {
        json next = s.doc().json;
        next["container"] = {{"type", type}, {"position", toJson(position)}};
        s.reread(next);
      }, py::arg("type") = "iso20", py::arg("position") = std::vector<double>{0, 0, 0},
         "Add the static floor, walls and ceiling of a container preset (iso20).")
      .def("__repr__", [](const PyScene& s) {
        return "<unpile.Scene '" + s.doc().name + "': " + std::to_string(s.doc().scene.objects.size()) +
               " objects, " + std::to_string(s.doc().scene.movableCount()) + " movable>";
      });

  defAdd(scene, "add_box", [](PyScene& s, const std::string& id, py::handle size, py::handle position,
                              py::handle orientation, py::handle mass, py::handle friction, bool is_static) {
    addObject(s, objectEntry(id, {{"type", "box"}, {"size", toJson(size)}}, position, orientation, mass, friction,
                             is_static));
  }, "A box of full extents size = [x, y, z] (m).", withPose(py::arg("size")));
  defAdd(scene, "add_cylinder", [](PyScene& s, const std::string& id, double radius, double height,
                                   std::optional<int> segments, py::handle position, py::handle orientation,
                                   py::handle mass, py::handle friction, bool is_static) {
    json shape = {{"type", "cylinder"}, {"radius", radius}, {"height", height}};
    setSegments(shape, segments);
    addObject(s, objectEntry(id, shape, position, orientation, mass, friction, is_static));
  }, "A cylinder along its local z.", withPose(py::arg("radius"), py::arg("height"), py::arg("segments") = py::none()));
  defAdd(scene, "add_barrel", [](PyScene& s, const std::string& id, double radius, double radius_mid, double height,
                                 std::optional<int> segments, py::handle position, py::handle orientation,
                                 py::handle mass, py::handle friction, bool is_static) {
    json shape = {{"type", "barrel"}, {"radius", radius}, {"radius_mid", radius_mid}, {"height", height}};
    setSegments(shape, segments);
    addObject(s, objectEntry(id, shape, position, orientation, mass, friction, is_static));
  }, "A barrel: two frustums joined at mid height, axis local z.",
     withPose(py::arg("radius"), py::arg("radius_mid"), py::arg("height"), py::arg("segments") = py::none()));
  defAdd(scene, "add_convex", [](PyScene& s, const std::string& id, py::handle vertices, py::handle position,
                                 py::handle orientation, py::handle mass, py::handle friction, bool is_static) {
    addObject(s, objectEntry(id, {{"type", "convex"}, {"vertices", toJson(vertices)}}, position, orientation, mass,
                             friction, is_static));
  }, "The convex hull of vertices (N x 3, object frame).", withPose(py::arg("vertices")));
  defAdd(scene, "add_compound", [](PyScene& s, const std::string& id, py::handle parts, py::handle position,
                                   py::handle orientation, py::handle mass, py::handle friction, bool is_static) {
    addObject(s, objectEntry(id, {{"type", "compound"}, {"parts", toJson(parts)}}, position, orientation, mass,
                             friction, is_static));
  }, "Convex parts that move together: a list of scene-file shape dicts, each with an optional \"pose\".",
     withPose(py::arg("parts")));

  m.def("load_scene", [](const std::filesystem::path& path) { return PyScene(readScene(path.string())); },
        py::arg("path"), "Read a scene file; ValueError names the file, object and field of bad input.");
  m.def("scene_from_json", &sceneFromJson, py::arg("json"), py::arg("name") = "<json>",
        "A scene from a scene-file dict or its JSON text; `name` stands for the file in error messages.");
}

}  // namespace unpile::python
