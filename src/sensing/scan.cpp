#include <unpile/sensing/scan.hpp>

#include <unpile/core/random.hpp>

#include "core/parallel.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace unpile {
namespace {

// Surface points this close to the sensor's side of their own surface are not
// hidden by it: occlusion rays stop this much short of the sample (Embree
// intersects in single precision, about 1e-6 m at container distances).
constexpr double kOcclusionMargin = 1e-4;     // m
constexpr double kOcclusionMarginRel = 1e-5;  // of the distance

struct Triangle {
  Vec3 a, b, c;
  Vec3 n;  // outward unit normal of the face
  int object;
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene) {
    // One build thread: the same scene gives the same BVH, hence the same hits
    // in exact ties (coincident faces of touching objects).
    device_ = rtcNewDevice("threads=1");
    if (!device_) throw std::runtime_error("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const SceneObject& object = scene.objects[o];
      for (const ShapePart& part : object.shape.parts()) {
        const Isometry3 X_WP = object.X_WO * part.X_OP;
        const ConvexPolyhedron& hull = part.hull;
        int triangles = 0;
        for (const Face& f : hull.faces()) triangles += std::max<int>(0, static_cast<int>(f.vertices.size()) - 2);
        if (triangles == 0) continue;
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), hull.vertices().size()));
        for (std::size_t i = 0; i < hull.vertices().size(); ++i) {
          const Vec3 p = X_WP * hull.vertices()[i];
          v[3 * i] = static_cast<float>(p.x());
          v[3 * i + 1] = static_cast<float>(p.y());
          v[3 * i + 2] = static_cast<float>(p.z());
        }
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
        int t = 0;
        for (const Face& f : hull.faces()) {
          const Vec3 n_W = X_WP.linear() * f.normal;
          for (std::size_t k = 1; k + 1 < f.vertices.size(); ++k, ++t) {
            idx[3 * t] = static_cast<unsigned>(f.vertices[0]);
            idx[3 * t + 1] = static_cast<unsigned>(f.vertices[k]);
            idx[3 * t + 2] = static_cast<unsigned>(f.vertices[k + 1]);
            triangles_.push_back({X_WP * hull.vertices()[f.vertices[0]], X_WP * hull.vertices()[f.vertices[k]],
                                  X_WP * hull.vertices()[f.vertices[k + 1]], n_W, static_cast<int>(o)});
          }
        }
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(scene_, geom);
        rtcReleaseGeometry(geom);
        if (id >= object_of_geometry_.size()) object_of_geometry_.resize(id + 1, -1);
        object_of_geometry_[id] = static_cast<int>(o);
      }
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("Embree: scene build failed");
  }
  ~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  struct Hit {
    double t = 0.0;
    int object = -1;
    Vec3 ng = Vec3::Zero();  // geometric normal, not normalised
  };

  // First hit along the unit direction d within (0, tfar].
  Hit intersect(const Vec3& o, const Vec3& d, double tfar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    setRay(rh.ray, o, d, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    Hit hit;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.t = rh.ray.tfar;
    hit.object = object_of_geometry_[rh.hit.geomID];
    hit.ng = Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    return hit;
  }
  // True when something lies along the unit direction d within (0, tfar].
  bool occluded(const Vec3& o, const Vec3& d, double tfar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    setRay(ray, o, d, tfar);
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;
  }

  const std::vector<Triangle>& triangles() const { return triangles_; }

 private:
  static void setRay(RTCRay& ray, const Vec3& o, const Vec3& d, double tfar) {
    ray.org_x = static_cast<float>(o.x());
    ray.org_y = static_cast<float>(o.y());
    ray.org_z = static_cast<float>(o.z());
    ray.dir_x = static_cast<float>(d.x());
    ray.dir_y = static_cast<float>(d.y());
    ray.dir_z = static_cast<float>(d.z());
    ray.tnear = 0.0f;
    ray.tfar = static_cast<float>(tfar);
    ray.mask = 0xffffffffu;
    ray.time = 0.0f;
    ray.flags = 0;
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<int> object_of_geometry_;
  std::vector<Triangle> triangles_;
};

void checkOptions(const ScanOptions& o) {
  const SensorModel& s = o.sensor;
  auto bad = [](const std::string& what) { throw std::invalid_argument("sensor: " + what); };
  if (s.cols < 1 || s.rows < 1) bad("resolution must be at least 1 x 1");
  if (static_cast<long long>(s.cols) * s.rows > 50'000'000LL) bad("more than 50 million rays");
  if (!(s.fov_h_deg > 0.0) || !(s.fov_v_deg > 0.0)) bad("field of view must be positive");
  if (s.projection == Projection::pinhole && (s.fov_h_deg >= 180.0 || s.fov_v_deg >= 180.0))
    bad("a pinhole field of view must be below 180 degrees");
  if (s.projection == Projection::tilting && (s.fov_h_deg > 360.0 || s.fov_v_deg >= 180.0))
    bad("a tilting scanner's field of view must be at most 360 x below 180 degrees");
  if (!(s.max_range > 0.0) || !(s.min_range >= 0.0) || s.min_range >= s.max_range)
    bad("need 0 <= min range < max range");
  if (!(o.surface_spacing > 0.0)) bad("surface spacing must be positive");
}

}  // namespace

Isometry3 doorSensorPose(const Vec3& container_origin, double distance, double height) {
  Isometry3 X = Isometry3::Identity();
  X.translation() = container_origin + Vec3(-distance, 0.0, height);
  return X;
}

Isometry3 lookAtPose(const Vec3& position, const Vec3& target) {
  const Vec3 x = target - position;
  if (x.norm() < 1e-12) throw std::invalid_argument("look-at target coincides with the sensor position");
  const Vec3 fx = x.normalized();
  Vec3 fy = kUp.cross(fx);
  if (fy.norm() < 1e-9) fy = fx.cross(Vec3::UnitX()).norm() > 1e-9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);  // looking straight up/down
  fy.normalize();
  const Vec3 fz = fx.cross(fy);
  Isometry3 X = Isometry3::Identity();
  X.linear().col(0) = fx;
  X.linear().col(1) = fy;
  X.linear().col(2) = fz;
  X.translation() = position;
  return X;
}

ScanResult scan(const Scene& scene, const ScanOptions& options) {
  checkOptions(options);
  const SensorModel& sensor = options.sensor;
  const auto start = std::chrono::steady_clock::now();
  const EmbreeScene rt(scene);

  ScanResult result;
  result.objects.resize(scene.objects.size());
  result.rays = sensor.cols * sensor.rows;
  const Vec3 o = options.X_WS.translation();
  const Mat3 R_WS = options.X_WS.linear();

  struct Slot {
    int object = -1;  // -1: no hit in range
    bool returned = false;
    Vec3 p = Vec3::Zero();
  };
  std::vector<Slot> slots(result.rays);
  // One random stream per row of rays: the draws do not depend on the threads.
  parallelFor(sensor.rows, options.threads, [&](int row) {
    Random random = Random::stream(options.seed, static_cast<std::uint64_t>(row));
    for (int col = 0; col < sensor.cols; ++col) {
      const int k = row * sensor.cols + col;
      const Vec3 d = R_WS * sensor.rayDirection(col, row);
      const EmbreeScene::Hit hit = rt.intersect(o, d, sensor.max_range);
      if (hit.object < 0 || hit.t < sensor.min_range) continue;  // nothing, or blocked too near
      Slot& s = slots[k];
      s.object = hit.object;
      const double u_drop = random.uniform();
      const double noise = random.gaussian();
      if (options.dropout && sensor.dropout) {
        const SceneObject& obj = scene.objects[hit.object];
        const double rho = obj.reflectivity.value_or(sensor.default_reflectivity);
        const double n = hit.ng.norm();
        const double cos_incidence = n > 0.0 ? hit.ng.dot(d) / n : 1.0;
        if (u_drop >= sensor.returnProbability(rho, cos_incidence, hit.t)) continue;
      }
      const double range = hit.t + (options.noise ? sensor.sigma(hit.t) * noise : 0.0);
      s.returned = true;
      s.p = o + std::max(range, 0.0) * d;
    }
  });
  for (int k = 0; k < result.rays; ++k) {
    const Slot& s = slots[k];
    if (s.object < 0) continue;
    ++result.hits;
    ++result.objects[s.object].hits;
    if (!s.returned) {
      ++result.dropped;
      continue;
    }
    ++result.objects[s.object].points;
    result.points.push_back({s.p, s.object, k});
  }
  const auto cast_end = std::chrono::steady_clock::now();
  result.seconds = std::chrono::duration<double>(cast_end - start).count();

  // Visible fractions from a uniform grid of samples on every face.
  const std::vector<Triangle>& tris = rt.triangles();
  std::vector<double> tri_area(tris.size()), tri_visible(tris.size(), 0.0);
  std::vector<int> tri_samples(tris.size(), 0);
  std::vector<char> wanted(scene.objects.size(), 0);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    wanted[i] = options.visibility && (options.static_visibility || !scene.objects[i].is_static);
  const Mat3 R_SW = R_WS.transpose();
  parallelFor(static_cast<int>(tris.size()), options.threads, [&](int t) {
    const Triangle& tri = tris[t];
    const Vec3 ab = tri.b - tri.a, ac = tri.c - tri.a;
    tri_area[t] = 0.5 * ab.cross(ac).norm();
    if (!wanted[tri.object] || tri_area[t] <= 0.0) return;
    const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(tri_area[t]) / options.surface_spacing)));
    tri_samples[t] = n * n;
    int visible = 0;
    auto test = [&](double i, double j) {
      const Vec3 p = tri.a + (i / n) * ab + (j / n) * ac;
      const Vec3 v = p - o;
      const double dist = v.norm();
      if (tri.n.dot(-v) <= 0.0) return;  // faces away (or edge-on)
      if (dist < sensor.min_range || dist > sensor.max_range) return;
      if (!sensor.inFieldOfView(R_SW * v)) return;
      const double tfar = dist - std::max(kOcclusionMargin, kOcclusionMarginRel * dist);
      if (tfar > 0.0 && rt.occluded(o, v / dist, tfar)) return;
      ++visible;
    };
    if (tri.n.dot(o - tri.a) <= 0.0) return;  // the whole face looks away: nothing visible
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        test(i + 1.0 / 3.0, j + 1.0 / 3.0);
        if (i + j <= n - 2) test(i + 2.0 / 3.0, j + 2.0 / 3.0);
      }
    tri_visible[t] = tri_area[t] * visible / (static_cast<double>(n) * n);
  });
  for (std::size_t t = 0; t < tris.size(); ++t) {
    ObjectView& view = result.objects[tris[t].object];
    view.surface_area += tri_area[t];
    view.visible_area += tri_visible[t];
    view.visibility_computed = wanted[tris[t].object] != 0;
    result.samples += tri_samples[t];
  }
  result.visibility_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - cast_end).count();
  return result;
}

}  // namespace unpile
