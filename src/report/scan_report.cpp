#include <unpile/report/scan_report.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace unpile {

namespace {

// The bounding box of the movable objects, if there are any.
std::optional<Aabb> pileBox(const Scene& scene) {
  std::optional<Aabb> box;
  for (const SceneObject& o : scene.objects)
    if (!o.is_static) {
      const Aabb b = o.aabb();
      if (box) box->extend(b);
      else box = b;
    }
  return box;
}

}  // namespace

Isometry3 stationPose(const SceneDocument& doc, const ScanStation& station, const SensorModel& sensor) {
  const std::optional<Aabb> pile = pileBox(doc.scene);
  const Vec3 door = doc.container_position.value_or(Vec3::Zero());
  const bool door_station = doc.container_position || station.distance || station.height || !pile;
  const double far = ScanStation::kRangeUse * sensor.max_range;
  Vec3 position;
  if (station.position) {
    position = doc.q_IS * *station.position;
  } else if (door_station) {
    position = doorSensorPose(door, station.distance.value_or(ScanStation::kDoorDistance),
                              station.height.value_or(Iso20::kHeight / 2.0))
                   .translation();
    if (pile && !station.distance && !station.height) position.x() = std::max(position.x(), pile->max.x() - far);
  } else {
    const Vec3 centre = 0.5 * (pile->min + pile->max);
    const double r = 0.5 * (pile->max - pile->min).norm();
    const double half_fov = 0.5 * std::min(sensor.fov_h_deg, sensor.fov_v_deg) * std::numbers::pi / 180.0;
    const double d = std::max(std::min(r / std::sin(half_fov), far - r), sensor.min_range + r);
    position = centre + d * Vec3(-1.0, 0.0, 1.0).normalized();
  }
  Vec3 target = position + Vec3::UnitX();
  if (station.look_at) target = doc.q_IS * *station.look_at;
  else if (pile) target = 0.5 * (pile->min + pile->max);
  if ((target - position).norm() < 1e-9) {
    if (station.look_at) throw std::invalid_argument("coincides with the sensor position");
    target = position + Vec3::UnitX();  // a --position at the pile's centre: look in along +x
  }
  return lookAtPose(position, target);
}

nlohmann::json sensorJson(const SensorModel& s, bool noise, bool dropout) {
  using nlohmann::json;
  json j = {{"name", s.name},
            {"projection", s.projection == Projection::pinhole ? "pinhole" : "tilting"},
            {"fov_deg", {s.fov_h_deg, s.fov_v_deg}},
            {"resolution", {s.cols, s.rows}},
            {"min_range", s.min_range},
            {"max_range", s.max_range}};
  j["noise"] = noise ? json{{"sigma", "a + b d + c d^2"}, {"a", s.noise_a}, {"b", s.noise_b}, {"c", s.noise_c},
                            {"source", s.noise_source}}
                     : json(nullptr);
  j["dropout"] = dropout && s.dropout
                     ? json{{"intensity_lo", s.intensity_lo},
                            {"intensity_hi", s.intensity_hi},
                            {"reference_range", s.reference_range > 0.0 ? s.reference_range : s.max_range},
                            {"default_reflectivity", s.default_reflectivity}}
                     : json(nullptr);
  return j;
}

nlohmann::json scanJson(const SceneDocument& doc, const ScanOptions& options, const ScanResult& result,
                        const std::optional<std::string>& cloud) {
  using nlohmann::json;
  json objects = json::array(), seen = json::array(), layer = json::array();
  for (std::size_t i = 0; i < doc.scene.objects.size(); ++i) {
    const SceneObject& o = doc.scene.objects[i];
    const ObjectView& v = result.objects[i];
    json entry = {{"id", o.id}, {"label", i}, {"static", o.is_static}, {"hits", v.hits}, {"points", v.points}};
    if (o.reflectivity) entry["reflectivity"] = *o.reflectivity;
    if (v.visibility_computed) {
      entry["surface_area"] = v.surface_area;
      entry["visible_area"] = v.visible_area;
      entry["visible_fraction"] = v.visibleFraction();
      if (!o.is_static && v.visible_area > 0.0) layer.push_back(o.id);
    } else {
      entry["visible_fraction"] = nullptr;
    }
    if (!o.is_static && v.points > 0) seen.push_back(o.id);
    objects.push_back(entry);
  }
  const Quat q = (doc.q_IS.conjugate() * Quat(options.X_WS.linear())).normalized();
  const Vec3 p = toFileFrame(doc, options.X_WS.translation());
  return {{"sensor", sensorJson(options.sensor, options.noise, options.dropout)},
          {"pose", {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}}},
          {"seed", options.seed},
          {"cloud", cloud ? json(*cloud) : json(nullptr)},
          {"rays", result.rays},
          {"hits", result.hits},
          {"dropped", result.dropped},
          {"points", result.points.size()},
          {"surface_spacing", options.surface_spacing},
          {"surface_samples", result.samples},
          {"seconds", result.seconds},
          {"visibility_seconds", result.visibility_seconds},
          {"objects", objects},
          {"seen", seen},
          {"visible_layer", layer}};
}

}  // namespace unpile
