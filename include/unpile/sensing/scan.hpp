#pragma once
// Simulated range scans of a scene by ray casting (Embree 3): a point cloud with
// each point's object, and what the sensor sees of each object.
//
// Visible fraction. An object's visible fraction is the fraction of its surface
// area (the sum of its convex parts' faces) that the sensor could see: the points
// of the surface that face the sensor, lie inside its field of view and range
// window, and are not hidden by any object (the object itself included) on the
// segment to the sensor. It is estimated on a uniform grid over every face (each
// fan triangle split into n^2 equal sub-triangles, their centroids tested with
// one occlusion ray each, n chosen so the sub-triangles are about
// `surface_spacing` across), so it does not depend on the sensor's resolution,
// noise or dropout. An object with a visible fraction > 0 is in the visible layer
// (thesis §5.5.1). Faces in contact with other objects count in the area and are
// never visible; for a compound, faces of a part inside another part count too.
#include <unpile/scene/scene.hpp>
#include <unpile/sensing/sensor.hpp>

#include <cstdint>
#include <vector>

namespace unpile {

struct ScanOptions {
  SensorModel sensor;
  Isometry3 X_WS = Isometry3::Identity();  // sensor pose (x forward, z up) in the z-up world
  std::uint64_t seed = 1;
  bool noise = true;        // range noise of the sensor model
  bool dropout = true;      // dropout of the sensor model
  bool visibility = true;   // estimate visible fractions
  bool static_visibility = false;  // also for static objects (walls, floor)
  double surface_spacing = 0.01;   // m, grid of the visible-fraction estimate
  int threads = 0;                 // 0: all cores; the result does not depend on it
};

struct ScanPoint {
  Vec3 p_W;        // measured point in the world
  int object = -1; // index into Scene::objects of the surface that was hit
  int ray = -1;    // ray index, row * cols + col
};

struct ObjectView {
  int hits = 0;      // rays whose first hit is this object (before dropout, within range)
  int points = 0;    // points returned from it
  double surface_area = 0.0;  // m^2
  double visible_area = 0.0;  // m^2, estimated
  bool visibility_computed = false;
  double visibleFraction() const { return surface_area > 0.0 ? visible_area / surface_area : 0.0; }
};

struct ScanResult {
  std::vector<ScanPoint> points;     // in ray order
  std::vector<ObjectView> objects;   // one per Scene::objects
  int rays = 0;
  int hits = 0;          // rays that hit something within the range window
  int dropped = 0;       // of those, lost to dropout
  int samples = 0;       // surface samples of the visible-fraction estimate
  double seconds = 0.0;  // wall time of the ray casting (not the visibility estimate)
  double visibility_seconds = 0.0;
};

// The sensor at the door of an iso20 container whose inside starts at
// `container_origin` (x = 0 is the door plane): `distance` outside the door, at
// `height` above the floor, centred, looking in along +x.
Isometry3 doorSensorPose(const Vec3& container_origin, double distance, double height);
// A pose at `position` looking at `target`, with the sensor's z as close to world up as possible.
Isometry3 lookAtPose(const Vec3& position, const Vec3& target);

ScanResult scan(const Scene& scene, const ScanOptions& options);

}  // namespace unpile
