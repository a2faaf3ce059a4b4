#pragma once
// Where a scan is taken from and what its report says (docs/format.md, "scan
// report"), shared by the CLI and the Python module.
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/sensing/scan.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace unpile {

// The default station is the thesis' nearest sensor distance (§3.2.3, 0.5 m
// outside the container's front edge) at the container's mid height, centred,
// looking in. `position` and `look_at` are in the scene file's frame.
struct ScanStation {
  double distance = 0.5;
  double height = Iso20::kHeight / 2.0;
  std::optional<Vec3> position;  // replaces the door station's position
  std::optional<Vec3> look_at;   // turns the sensor towards this point
};

// The sensor pose in the internal frame; std::invalid_argument when look_at is the position.
Isometry3 stationPose(const SceneDocument& doc, const ScanStation& station);

nlohmann::json sensorJson(const SensorModel& sensor, bool noise, bool dropout);

// The whole report; `cloud` is the file the points were written to, if any.
nlohmann::json scanJson(const SceneDocument& doc, const ScanOptions& options, const ScanResult& result,
                        const std::optional<std::string>& cloud);

}  // namespace unpile
