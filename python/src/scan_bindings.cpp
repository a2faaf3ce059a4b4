// scan: a simulated range scan (unpile scan) as numpy arrays, in the scene file's frame,
// and the CLI's report.
#include "bindings.hpp"
#include "json_convert.hpp"

#include <unpile/report/scan_report.hpp>
#include <unpile/sensing/scan.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>

namespace py = pybind11;

namespace unpile::python {
namespace {

struct ScanReport {
  py::array_t<double> points;       // N x 3, m
  py::array_t<std::int32_t> labels;  // N, index into label_ids
  std::vector<std::string> label_ids;
  int rays = 0, hits = 0, dropped = 0;
  std::map<std::string, std::optional<double>> visible_fraction;  // None: not estimated
  std::vector<std::string> seen, visible_layer;                   // movable objects
  std::vector<double> sensor_position, sensor_orientation;
  nlohmann::json json;  // the CLI's scan report, without a cloud file
};

std::optional<Vec3> point(const std::optional<std::vector<double>>& v, const char* option) {
  if (!v) return std::nullopt;
  if (v->size() != 3) badOption("scan", option, "expected [x, y, z]");
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

SensorModel sensorOf(const std::string& name, std::optional<double> resolution_scale) {
  SensorModel s;
  try {
    s = sensorModel(name);
  } catch (const std::invalid_argument& e) {
    badOption("scan", "sensor", e.what());
  }
  if (resolution_scale) {
    if (!(*resolution_scale > 0.0)) badOption("scan", "resolution_scale", "must be positive");
    scaleResolution(s, *resolution_scale);
  }
  return s;
}

ScanReport report(const SceneDocument& doc, const ScanOptions& options, const ScanResult& result) {
  ScanReport r;
  r.json = scanJson(doc, options, result, std::nullopt);
  const auto n = static_cast<py::ssize_t>(result.points.size());
  r.points = py::array_t<double>({n, py::ssize_t{3}});
  r.labels = py::array_t<std::int32_t>(n);
  auto points = r.points.mutable_unchecked<2>();
  auto labels = r.labels.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const Vec3 p = toFileFrame(doc, result.points[k].p_W);
    for (int j = 0; j < 3; ++j) points(k, j) = p[j];
    labels(k) = result.points[k].object;
  }
  for (std::size_t i = 0; i < doc.scene.objects.size(); ++i) {
    const SceneObject& o = doc.scene.objects[i];
    const ObjectView& v = result.objects[i];
    r.label_ids.push_back(o.id);
    r.visible_fraction[o.id] = v.visibility_computed ? std::optional<double>(v.visibleFraction()) : std::nullopt;
    if (!o.is_static && v.points > 0) r.seen.push_back(o.id);
    if (!o.is_static && v.visibility_computed && v.visible_area > 0.0) r.visible_layer.push_back(o.id);
  }
  r.rays = result.rays;
  r.hits = result.hits;
  r.dropped = result.dropped;
  r.sensor_position = r.json["pose"]["position"].get<std::vector<double>>();
  r.sensor_orientation = r.json["pose"]["orientation"].get<std::vector<double>>();
  return r;
}

}  // namespace

void bindScan(py::module_& m) {
  py::class_<ScanReport>(m, "Scan", "A simulated range scan: points with the object each one hit.")
      .def_readonly("points", &ScanReport::points, "N x 3 float64, m, in the scene file's frame")
      .def_readonly("labels", &ScanReport::labels, "N int32: label_ids[label] is the object a point lies on")
      .def_readonly("label_ids", &ScanReport::label_ids, "object id of each label (scene order)")
      .def_readonly("rays", &ScanReport::rays)
      .def_readonly("hits", &ScanReport::hits, "rays that hit within the range window")
      .def_readonly("dropped", &ScanReport::dropped, "hits lost to dropout")
      .def_readonly("visible_fraction", &ScanReport::visible_fraction,
                    "id -> fraction of its surface the sensor sees (None: not estimated)")
      .def_readonly("seen", &ScanReport::seen, "movable objects with at least one point")
      .def_readonly("visible_layer", &ScanReport::visible_layer, "movable objects with a visible fraction > 0")
      .def_readonly("sensor_position", &ScanReport::sensor_position)
      .def_readonly("sensor_orientation", &ScanReport::sensor_orientation, "[x, y, z, w]; sensor x looks ahead")
      .def("__len__", [](const ScanReport& r) { return r.labels.size(); })
      .def("to_json", [](const ScanReport& r) { return toPython(r.json); },
           "the report `unpile scan` writes (\"cloud\": None: the points are in .points)");

  const ScanOptions d;
  m.def("scan", [](const PyScene& scene, const std::string& sensor, std::uint64_t seed, bool noise, bool dropout,
                   std::optional<double> distance, std::optional<double> height,
                   std::optional<std::vector<double>> position,
                   std::optional<std::vector<double>> look_at, std::optional<double> resolution_scale,
                   bool visibility, bool static_visibility, double surface_spacing, int threads) {
    const auto held = scene.shared();  // kept alive while the GIL is released, whatever other threads edit
    const SceneDocument& doc = *held;
    ScanOptions options;
    options.sensor = sensorOf(sensor, resolution_scale);
    try {
      options.X_WS = stationPose(doc, {distance, height, point(position, "position"), point(look_at, "look_at")},
                                options.sensor);
    } catch (const std::invalid_argument& e) {
      badOption("scan", "look_at", e.what());
    }
    options.seed = seed;
    options.noise = noise;
    options.dropout = dropout;
    options.visibility = visibility;
    options.static_visibility = static_visibility;
    if (!(surface_spacing > 0.0)) badOption("scan", "surface_spacing", "must be positive");
    if (threads < 0) badOption("scan", "threads", "must not be negative");
    options.surface_spacing = surface_spacing;
    options.threads = threads;
    ScanResult result;
    try {
      py::gil_scoped_release released;
      result = scan(doc.scene, options);
    } catch (const std::invalid_argument& e) {
      badOption("scan", "sensor", e.what());
    }
    return report(doc, options, result);
  }, py::arg("scene"), py::arg("sensor") = "ideal", py::arg("seed") = d.seed, py::arg("noise") = d.noise,
     py::arg("dropout") = d.dropout, py::arg("distance") = py::none(), py::arg("height") = py::none(),
     py::arg("position") = py::none(), py::arg("look_at") = py::none(), py::arg("resolution_scale") = py::none(),
     py::arg("visibility") = d.visibility, py::arg("static_visibility") = d.static_visibility,
     py::arg("surface_spacing") = d.surface_spacing, py::arg("threads") = d.threads,
     "A simulated range scan (unpile scan): sensor ideal, kinect, sr4000, fotonic-b70 or lms200-tilt, at "
     "the scan command's default station (the door of an iso20 container, above the front of a pile on a floor "
     "or pallet), or `distance` (m, default 0.5) outside the container door and `height` above its floor, or "
     "at `position`; looking at the pile's centre or at `look_at` (scene frame).");
}

}  // namespace unpile::python
