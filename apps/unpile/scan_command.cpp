// scan: a simulated range scan of a scene (thesis Table 3.1 sensors, Embree ray casting).
#include "commands.hpp"
#include "option_checks.hpp"

#include <unpile/core/error.hpp>
#include <unpile/io/limits.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/report/scan_report.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/sensing/cloud_io.hpp>
#include <unpile/sensing/scan.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace unpile::cli {
namespace {

using nlohmann::json;

constexpr std::uint32_t kNoObject = std::numeric_limits<std::uint32_t>::max();  // label of an organized cloud's misses

struct ScanArgs {
  std::string scene, out, report, scene_out;
  std::string sensor = "ideal";
  std::uint64_t seed = 1;
  bool ascii = false, organized = false, no_noise = false, no_dropout = false, no_visibility = false, static_visibility = false;
  ScanStation station;
  std::vector<double> position, look_at, fov, resolution, noise, dropout_intensity;
  std::optional<double> max_range, min_range, reflectivity, resolution_scale;
  std::string projection;
  double surface_spacing = 0.01;
  int threads = 0;
};

[[noreturn]] void optionError(const std::string& option, const std::string& problem) {
  throw InputError("unpile scan", "", option, problem);
}

SensorModel buildSensor(const ScanArgs& a) {
  SensorModel s;
  try {
    s = sensorModel(a.sensor);
  } catch (const std::invalid_argument& e) {
    optionError("--sensor", e.what());
  }
  if (!a.projection.empty()) s.projection = a.projection == "tilting" ? Projection::tilting : Projection::pinhole;
  if (!a.fov.empty()) {
    s.fov_h_deg = a.fov[0];
    s.fov_v_deg = a.fov[1];
  }
  if (!a.resolution.empty()) {
    for (double r : a.resolution)
      if (r < 1 || r != std::floor(r)) optionError("--resolution", "expected two positive integers");
    s.cols = static_cast<int>(a.resolution[0]);
    s.rows = static_cast<int>(a.resolution[1]);
  }
  if (a.resolution_scale) scaleResolution(s, *a.resolution_scale);
  if (a.max_range) s.max_range = *a.max_range;
  if (a.min_range) s.min_range = *a.min_range;
  if (!a.noise.empty()) {
    s.noise_a = a.noise[0];
    s.noise_b = a.noise.size() > 1 ? a.noise[1] : 0.0;
    s.noise_c = a.noise.size() > 2 ? a.noise[2] : 0.0;
    s.noise_source = "--noise";
  }
  if (!a.dropout_intensity.empty()) {
    s.dropout = true;
    s.intensity_lo = a.dropout_intensity[0];
    s.intensity_hi = a.dropout_intensity[1];
  }
  if (a.reflectivity) s.default_reflectivity = *a.reflectivity;
  return s;
}

}  // namespace

Action addScan(CLI::App& app) {
  auto a = std::make_shared<ScanArgs>();
  app.add_option("scene", a->scene, "scene file, or - for stdin")->required();
  app.add_option("--sensor", a->sensor,
                 "ideal (default), kinect, sr4000, fotonic-b70, lms200-tilt (thesis Table 3.1), or custom");
  app.add_option("--out", a->out, "write the point cloud here: .pcd or .ply (fields x y z label)");
  app.add_option("--report", a->report, "write the JSON report here instead of stdout");
  app.add_option("--scene-out", a->scene_out, "also write the scene with its \"cloud\" field set to --out");
  app.add_flag("--ascii", a->ascii, "ASCII cloud (default binary)");
  app.add_flag("--organized", a->organized,
               "organized cloud (pinhole sensors): COLS x ROWS points row by row from the top left, NaN x y z and "
               "label 4294967295 where a ray returned nothing");
  app.add_option("--seed", a->seed, "seed of the range noise and dropout")->check(seedValue());
  app.add_flag("--no-noise", a->no_noise, "exact ranges");
  app.add_flag("--no-dropout", a->no_dropout, "every ray that hits within range returns");
  app.add_option("--distance", a->station.distance,
                 "door station: sensor distance outside the container door, m (default 0.5)");
  app.add_option("--height", a->station.height,
                 "door station: sensor height above the container floor, m (default mid height)");
  app.add_option("--position", a->position,
                 "sensor position X Y Z in the scene's frame (default: the door of an iso20 container, or 45 degrees "
                 "above the front of a pile on a floor or pallet; overrides --distance, --height)")
      ->expected(3)
      ->check(between(-kMaxCoordinate, kMaxCoordinate));
  app.add_option("--look-at", a->look_at, "point X Y Z the sensor looks at (default: the centre of the pile's bounding box)")
      ->expected(3)
      ->check(between(-kMaxCoordinate, kMaxCoordinate));
  app.add_option("--projection", a->projection, "pinhole (camera) or tilting (nodding line scanner)")
      ->check(CLI::IsMember({"pinhole", "tilting"}));
  app.add_option("--fov", a->fov, "field of view H V, degrees")->expected(2);
  app.add_option("--resolution", a->resolution, "rays across and down, COLS ROWS")->expected(2);
  app.add_option("--resolution-scale", a->resolution_scale, "multiply the sensor's resolution (e.g. 0.25 for tests)")
      ->check(positive());
  app.add_option("--max-range", a->max_range, "maximum range, m");
  app.add_option("--min-range", a->min_range, "minimum range, m");
  app.add_option("--noise", a->noise, "range noise sigma = A + B d + C d^2 (m), give A [B [C]]")->expected(1, 3);
  app.add_option("--dropout-intensity", a->dropout_intensity,
                 "dropout below LO, full return above HI, of rho cos(theta) (d_ref / d)^2")
      ->expected(2);
  app.add_option("--reflectivity", a->reflectivity, "reflectivity of objects without a material (default 0.7)")
      ->check(between(0.0, 1.0));
  app.add_option("--surface-spacing", a->surface_spacing,
                 "grid spacing of the visible-fraction estimate on object surfaces, m")
      ->check(positive());
  app.add_flag("--no-visibility", a->no_visibility, "skip the visible fractions");
  app.add_flag("--static-visibility", a->static_visibility, "visible fractions of static objects too");
  app.add_option("--threads", a->threads, "ray casting threads (0: all cores; same result)")->check(nonNegative());
  return [a] {
    ScanOptions options;
    options.sensor = buildSensor(*a);
    options.seed = a->seed;
    options.noise = !a->no_noise;
    options.dropout = !a->no_dropout;
    options.visibility = !a->no_visibility;
    options.static_visibility = a->static_visibility;
    options.surface_spacing = a->surface_spacing;
    options.threads = a->threads;

    std::optional<CloudFormat> format;
    if (!a->out.empty()) {
      if (a->out == "-") optionError("--out", "the cloud must go to a file (.pcd or .ply)");
      try {
        format = cloudFormatFromPath(a->out);
      } catch (const std::invalid_argument& e) {
        optionError("--out", e.what());
      }
    }
    if (!a->scene_out.empty() && a->out.empty()) optionError("--scene-out", "needs --out, the cloud it refers to");
    if (a->organized && a->out.empty()) optionError("--organized", "needs --out, the cloud to write");
    if (a->organized && options.sensor.projection != Projection::pinhole)
      optionError("--organized", "needs a pinhole sensor (a tilting scanner's rays are no image grid)");

    for (const std::string& output : {a->out, a->scene_out, a->report}) checkWritable(output);
    const SceneDocument doc = loadScene(a->scene);
    if (!a->position.empty()) a->station.position = Vec3(a->position[0], a->position[1], a->position[2]);
    if (!a->look_at.empty()) a->station.look_at = Vec3(a->look_at[0], a->look_at[1], a->look_at[2]);
    try {
      options.X_WS = stationPose(doc, a->station, options.sensor);
    } catch (const std::invalid_argument& e) {
      optionError("--look-at", e.what());
    }
    const Isometry3& X_WS = options.X_WS;

    ScanResult result;
    try {
      result = scan(doc.scene, options);
    } catch (const std::invalid_argument& e) {
      optionError("--sensor", e.what());
    }

    // A scan that misses the pile is a result, but most likely a badly placed sensor: say so.
    const bool saw_object = std::any_of(result.points.begin(), result.points.end(),
                                        [&](const ScanPoint& p) { return !doc.scene.objects[p.object].is_static; });
    if (!saw_object && doc.scene.movableCount() > 0)
      std::cerr << "warning: the scan saw no object, only " << (result.points.empty() ? "nothing" : "static ones")
                << " (" << result.points.size() << " points); check the sensor pose (--position, --look-at)\n";

    const Quat q_file = doc.q_IS.conjugate() * Quat(X_WS.linear());
    const Vec3 p_file = toFileFrame(doc, X_WS.translation());
    if (format) {
      CloudHeader header;
      std::vector<LabelledPoint> cloud;
      if (a->organized) {
        header.width = static_cast<std::size_t>(options.sensor.cols);
        header.height = static_cast<std::size_t>(options.sensor.rows);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        cloud.assign(header.width * header.height, {nan, nan, nan, kNoObject});
      }
      for (const ScanPoint& p : result.points) {
        const Vec3 v = toFileFrame(doc, p.p_W);
        const LabelledPoint point{static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()),
                                  static_cast<std::uint32_t>(p.object)};
        if (a->organized) cloud[static_cast<std::size_t>(p.ray)] = point;  // ray = row * cols + col
        else cloud.push_back(point);
      }
      header.viewpoint_position = p_file;
      header.viewpoint_orientation = q_file;
      std::ostringstream seed;
      seed << "unpile scan, sensor " << options.sensor.name << ", seed " << options.seed
           << "; label = index of the object (see the scan report)";
      header.comments.push_back(seed.str());
      writeText(encodeCloud(cloud, *format, !a->ascii, header), a->out);
    }
    if (!a->scene_out.empty()) {
      json scene_json = relocated(sceneJson(doc, doc.scene), doc, a->scene_out);
      const std::filesystem::path base = std::filesystem::absolute(a->scene_out).parent_path();
      scene_json["cloud"] = std::filesystem::absolute(a->out).lexically_relative(base).generic_string();
      writeJson(scene_json, a->scene_out);
    }

    const json report = scanJson(doc, options, result, a->out.empty() ? std::nullopt : std::optional(a->out));
    writeJson(report, a->report);
    return 0;
  };
}

}  // namespace unpile::cli
