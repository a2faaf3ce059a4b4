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

// Where the sensor stands and what it looks at (docs/format.md, "unpile scan").
// Position: `position` if given; else with `distance` or `height` given, the
// door station: `distance` (default 0.5 m, the thesis' nearest sensor distance,
// §3.2.3) outside the door, `height` (default mid height) above the floor,
// centred. Else the default: in an iso20 container (the scene's "container"
// preset), that door station moved in along +x, if need be, until the far end
// of the movable objects' bounding box is within 0.9 of the sensor's maximum
// range (a robot driving in); on a floor or a pallet, 45 degrees above the
// box's centre on its -x side, as far as the whole box needs to be within the
// sensor's narrower field of view (r / sin(fov / 2), r the box's half diagonal)
// but with its near side beyond the minimum range and its far side within 0.9 of
// the maximum range. It looks at `look_at` if given, else at the box's centre
// (straight along +x without movable objects). `position` and `look_at` are in
// the scene file's frame.
struct ScanStation {
  std::optional<double> distance;
  std::optional<double> height;
  std::optional<Vec3> position;
  std::optional<Vec3> look_at;
  static constexpr double kDoorDistance = 0.5;
  static constexpr double kRangeUse = 0.9;  // of the maximum range, for the pile's far side
};

// The sensor pose in the internal frame; std::invalid_argument when look_at is the position.
Isometry3 stationPose(const SceneDocument& doc, const ScanStation& station, const SensorModel& sensor);

nlohmann::json sensorJson(const SensorModel& sensor, bool noise, bool dropout);

// The whole report; `cloud` is the file the points were written to, if any.
nlohmann::json scanJson(const SceneDocument& doc, const ScanOptions& options, const ScanResult& result,
                        const std::optional<std::string>& cloud);

}  // namespace unpile
