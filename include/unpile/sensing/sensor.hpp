#pragma once
// Range sensor models for simulated scans: the four sensors of thesis Table 3.1
// (field of view, resolution, maximum range), an ideal one, and custom ones.
//
// Geometry. The sensor frame S follows REP-103 body axes: x forward (the viewing
// direction), y left, z up. A `pinhole` sensor (the ToF and structured-light
// cameras) casts one ray through the centre of each pixel of a flat image plane:
// column i, row j (from the top left) go along (1, -u tan(h/2), -v tan(v/2)) with
// u = 2(i + 1/2)/cols - 1, v = 2(j + 1/2)/rows - 1. A `tilting` sensor (the
// actuated LMS-200) is a line scanner whose scan plane nods about the sensor's y
// axis: beam azimuth a_i = -h/2 + i h/(cols - 1) (181 beams, 1 degree apart over
// 180 degrees, both ends included), plane tilt e_j = v/2 - j v/(rows - 1), ray
// (cos a cos e, sin a, cos a sin e).
//
// Range noise. The measured range along the ray is d + N(0, sigma(d)) with
// sigma(d) = a + b d + c d^2, clamped below at 0 (constants per sensor, below).
//
// Dropout. A ray that hits a surface of reflectivity rho at range d with incidence
// angle theta (from the surface normal) returns a point with probability
//   p = clamp((I - I_lo) / (I_hi - I_lo), 0, 1),   I = rho cos(theta) (d_ref / d)^2,
// the return intensity relative to a white (rho = 1) target facing the sensor at
// the reference range d_ref (default: the maximum range). Rays beyond the maximum
// range, or nearer than the minimum range, return nothing.
#include <unpile/core/types.hpp>

#include <string>
#include <vector>

namespace unpile {

enum class Projection { pinhole, tilting };

struct SensorModel {
  std::string name;
  Projection projection = Projection::pinhole;
  double fov_h_deg = 90.0;   // horizontal field of view, full angle
  double fov_v_deg = 60.0;   // vertical field of view, full angle
  int cols = 320;            // rays across (horizontal)
  int rows = 240;            // rays down (vertical)
  double min_range = 0.0;    // m
  double max_range = 20.0;   // m
  // sigma(d) = noise_a + noise_b d + noise_c d^2 (m); all zero: no noise.
  double noise_a = 0.0, noise_b = 0.0, noise_c = 0.0;
  // Dropout thresholds on the relative intensity I; dropout off when !dropout.
  bool dropout = false;
  double intensity_lo = 0.2, intensity_hi = 0.5;
  double reference_range = 0.0;       // d_ref of I; 0: max_range
  double default_reflectivity = 0.7;  // objects without a material (matte cardboard)
  std::string noise_source;           // where the constants come from (for reports)

  double sigma(double range) const;
  // Probability that a ray hitting reflectivity rho at `range` with cos(incidence) returns.
  double returnProbability(double reflectivity, double cos_incidence, double range) const;
  // Unit ray direction in the sensor frame of ray (col, row).
  Vec3 rayDirection(int col, int row) const;
  // True when the direction (sensor frame, any length) lies inside the field of view.
  bool inFieldOfView(const Vec3& d_S) const;
};

// The named sensors: ideal, kinect, sr4000, fotonic-b70, lms200-tilt.
// Throws std::invalid_argument for an unknown name, listing the known ones.
SensorModel sensorModel(const std::string& name);
const std::vector<std::string>& sensorNames();
// Columns and rows times `factor` (> 0), at least one of each.
void scaleResolution(SensorModel& sensor, double factor);

}  // namespace unpile
