#include <unpile/sensing/sensor.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace unpile {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Kinect (structured light): axial noise of Nguyen, Izadi, Lovell, "Modeling
// Kinect sensor noise for improved 3D reconstruction and tracking", 3DIMPVT 2012:
// sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 m, expanded into a + b d + c d^2.
constexpr double kKinectNoiseA = 0.0012 + 0.0019 * 0.16;
constexpr double kKinectNoiseB = -0.0019 * 0.8;
constexpr double kKinectNoiseC = 0.0019;
constexpr double kKinectMinRange = 0.5;  // m (Nguyen et al. model from 0.4 m)
// SwissRanger SR-4000 (ToF): MESA datasheet repeatability 4 mm (1 sigma) at 2 m on
// a white target; assumed to grow linearly from 1 mm: sigma = 0.001 + 0.0015 d.
constexpr double kSr4000NoiseA = 0.001;
constexpr double kSr4000NoiseB = 0.0015;
// Fotonic B70 (ToF): no datasheet figure at hand; assumed about twice the SR-4000
// (sigma = 0.002 + 0.003 d, 8 mm at 2 m).
constexpr double kFotonicNoiseA = 0.002;
constexpr double kFotonicNoiseB = 0.003;
constexpr double kTofMinRange = 0.1;
// SICK LMS-200 (LRF): datasheet statistical error 5 mm (1 sigma, mm mode, up to
// 8 m); a slight assumed growth of 0.5 mm per metre: sigma = 0.005 + 0.0005 d.
constexpr double kLmsNoiseA = 0.005;
constexpr double kLmsNoiseB = 0.0005;
constexpr double kLmsMinRange = 0.1;
// Dropout thresholds on the relative intensity (assumed, not measured): the
// phase-measuring ToF and the structured-light cameras lose dark surfaces
// sooner than the pulsed laser.
constexpr double kCameraIntensityLo = 0.2, kCameraIntensityHi = 0.5;
constexpr double kTofIntensityLo = 0.15, kTofIntensityHi = 0.4;
constexpr double kLmsIntensityLo = 0.05, kLmsIntensityHi = 0.15;

std::vector<SensorModel> makeSensors() {
  std::vector<SensorModel> s;
  SensorModel ideal;  // exact ranges, no dropout, wide view
  ideal.name = "ideal";
  ideal.fov_h_deg = 90.0;
  ideal.fov_v_deg = 60.0;
  ideal.cols = 480;
  ideal.rows = 320;
  ideal.min_range = 0.0;
  ideal.max_range = 20.0;
  ideal.noise_source = "none (exact ranges)";
  s.push_back(ideal);

  SensorModel kinect;  // thesis Table 3.1: 57 x 43 deg, 640 x 480, 3.5 m
  kinect.name = "kinect";
  kinect.fov_h_deg = 57.0;
  kinect.fov_v_deg = 43.0;
  kinect.cols = 640;
  kinect.rows = 480;
  kinect.min_range = kKinectMinRange;
  kinect.max_range = 3.5;
  kinect.noise_a = kKinectNoiseA;
  kinect.noise_b = kKinectNoiseB;
  kinect.noise_c = kKinectNoiseC;
  kinect.dropout = true;
  kinect.intensity_lo = kCameraIntensityLo;
  kinect.intensity_hi = kCameraIntensityHi;
  kinect.noise_source = "Nguyen, Izadi, Lovell 2012: 0.0012 + 0.0019 (d - 0.4)^2";
  s.push_back(kinect);

  SensorModel sr;  // 43 x 34 deg, 176 x 144, 5 m
  sr.name = "sr4000";
  sr.fov_h_deg = 43.0;
  sr.fov_v_deg = 34.0;
  sr.cols = 176;
  sr.rows = 144;
  sr.min_range = kTofMinRange;
  sr.max_range = 5.0;
  sr.noise_a = kSr4000NoiseA;
  sr.noise_b = kSr4000NoiseB;
  sr.dropout = true;
  sr.intensity_lo = kTofIntensityLo;
  sr.intensity_hi = kTofIntensityHi;
  sr.noise_source = "MESA SR-4000 datasheet, 4 mm at 2 m; linear growth assumed";
  s.push_back(sr);

  SensorModel fotonic;  // 70 x 50 deg, 160 x 120, 7 m
  fotonic.name = "fotonic-b70";
  fotonic.fov_h_deg = 70.0;
  fotonic.fov_v_deg = 50.0;
  fotonic.cols = 160;
  fotonic.rows = 120;
  fotonic.min_range = kTofMinRange;
  fotonic.max_range = 7.0;
  fotonic.noise_a = kFotonicNoiseA;
  fotonic.noise_b = kFotonicNoiseB;
  fotonic.dropout = true;
  fotonic.intensity_lo = kTofIntensityLo;
  fotonic.intensity_hi = kTofIntensityHi;
  fotonic.noise_source = "assumed: 0.002 + 0.003 d";
  s.push_back(fotonic);

  SensorModel lms;  // actuated LRF: 180 x 45 deg, 181 x 850, 8 m
  lms.name = "lms200-tilt";
  lms.projection = Projection::tilting;
  lms.fov_h_deg = 180.0;
  lms.fov_v_deg = 45.0;
  lms.cols = 181;
  lms.rows = 850;
  lms.min_range = kLmsMinRange;
  lms.max_range = 8.0;
  lms.noise_a = kLmsNoiseA;
  lms.noise_b = kLmsNoiseB;
  lms.dropout = true;
  lms.intensity_lo = kLmsIntensityLo;
  lms.intensity_hi = kLmsIntensityHi;
  lms.noise_source = "SICK LMS-200 datasheet, 5 mm (1 sigma); 0.5 mm/m growth assumed";
  s.push_back(lms);
  return s;
}

const std::vector<SensorModel>& sensors() {
  static const std::vector<SensorModel> all = makeSensors();
  return all;
}

}  // namespace

double SensorModel::sigma(double range) const {
  return std::max(0.0, noise_a + noise_b * range + noise_c * range * range);
}

double SensorModel::returnProbability(double reflectivity, double cos_incidence, double range) const {
  if (!dropout) return 1.0;
  const double d_ref = reference_range > 0.0 ? reference_range : max_range;
  const double d = std::max(range, 1e-9);
  const double intensity = reflectivity * std::abs(cos_incidence) * (d_ref / d) * (d_ref / d);
  if (intensity_hi <= intensity_lo) return intensity >= intensity_lo ? 1.0 : 0.0;
  return std::clamp((intensity - intensity_lo) / (intensity_hi - intensity_lo), 0.0, 1.0);
}

Vec3 SensorModel::rayDirection(int col, int row) const {
  const double h = fov_h_deg * kDeg, v = fov_v_deg * kDeg;
  if (projection == Projection::pinhole) {
    const double u = 2.0 * (col + 0.5) / cols - 1.0;
    const double w = 2.0 * (row + 0.5) / rows - 1.0;
    return Vec3(1.0, -u * std::tan(0.5 * h), -w * std::tan(0.5 * v)).normalized();
  }
  const double a = cols > 1 ? -0.5 * h + col * h / (cols - 1) : 0.0;
  const double e = rows > 1 ? 0.5 * v - row * v / (rows - 1) : 0.0;
  return Vec3(std::cos(a) * std::cos(e), std::sin(a), std::cos(a) * std::sin(e));
}

bool SensorModel::inFieldOfView(const Vec3& d_S) const {
  const double h = 0.5 * fov_h_deg * kDeg, v = 0.5 * fov_v_deg * kDeg;
  if (projection == Projection::pinhole) {
    if (d_S.x() <= 0.0) return false;
    return std::abs(d_S.y()) <= d_S.x() * std::tan(h) && std::abs(d_S.z()) <= d_S.x() * std::tan(v);
  }
  const Vec3 d = d_S.normalized();
  const double a = std::asin(std::clamp(d.y(), -1.0, 1.0));
  if (std::hypot(d.x(), d.z()) < 1e-12) return std::abs(a) <= h;
  const double e = std::atan2(d.z(), d.x());  // cos a >= 0: forward half-space of the scan plane
  return std::abs(a) <= h && std::abs(e) <= v;
}

SensorModel sensorModel(const std::string& name) {
  if (name == "custom") {  // the ideal sensor's parameters, to be overridden
    SensorModel custom = sensors().front();
    custom.name = "custom";
    return custom;
  }
  for (const SensorModel& s : sensors())
    if (s.name == name) return s;
  std::string names;
  for (const std::string& n : sensorNames()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown sensor '" + name + "' (" + names + ")");
}

void scaleResolution(SensorModel& sensor, double factor) {
  sensor.cols = std::max(1, static_cast<int>(std::lround(sensor.cols * factor)));
  sensor.rows = std::max(1, static_cast<int>(std::lround(sensor.rows * factor)));
}

const std::vector<std::string>& sensorNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const SensorModel& s : sensors()) n.push_back(s.name);
    n.push_back("custom");
    return n;
  }();
  return names;
}

}  // namespace unpile
