// Simulated range scans: points lie on the visible faces within the noise; the
// field of view, range window and dropout behave as sensor.hpp specifies; the
// visible fractions add up on simple scenes; the same seed gives the same scan.
#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/sensing/scan.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace unpile {
namespace {

using nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

json box(const std::string& id, const Vec3& size, const Vec3& position, double yaw = 0.0) {
  return {{"id", id},
          {"shape", {{"type", "box"}, {"size", {size.x(), size.y(), size.z()}}}},
          {"pose", {{"position", {position.x(), position.y(), position.z()}}, {"rpy", {0.0, 0.0, yaw}}}}};
}

Scene sceneOf(const json& objects) { return parseScene({{"objects", objects}}, "test.json").scene; }

// A narrow custom pinhole sensor at the origin looking along +x.
ScanOptions narrow(double fov_h, double fov_v, int cols, int rows) {
  ScanOptions o;
  o.sensor = sensorModel("custom");
  o.sensor.fov_h_deg = fov_h;
  o.sensor.fov_v_deg = fov_v;
  o.sensor.cols = cols;
  o.sensor.rows = rows;
  o.threads = 2;
  return o;
}

TEST(Scan, SingleBoxHeadOnPointsLieOnTheFrontFaceWithinTheNoise) {
  // SR-4000 geometry and noise, reduced resolution; front face at x = 1.8.
  const Scene scene = sceneOf(json::array({box("B", {0.4, 0.6, 0.5}, {2.0, 0.0, 0.0})}));
  ScanOptions o;
  o.sensor = sensorModel("sr4000");
  o.sensor.cols = 88;
  o.sensor.rows = 72;
  o.dropout = false;
  const ScanResult r = scan(scene, o);
  // Every ray whose line meets the face rectangle hits it (and no other ray).
  int expected = 0;
  for (int j = 0; j < o.sensor.rows; ++j)
    for (int i = 0; i < o.sensor.cols; ++i) {
      const Vec3 d = o.sensor.rayDirection(i, j);
      const Vec3 p = d * (1.8 / d.x());
      if (std::abs(p.y()) <= 0.3 && std::abs(p.z()) <= 0.25) ++expected;
    }
  ASSERT_GT(expected, 500);
  EXPECT_EQ(r.hits, expected);
  ASSERT_EQ(static_cast<int>(r.points.size()), expected);
  double sum = 0.0, sum2 = 0.0;
  for (const ScanPoint& p : r.points) {
    ASSERT_EQ(p.object, 0);
    const Vec3 d = p.p_W.normalized();
    const double truth = 1.8 / d.x();                     // exact range along the ray
    const double z = (p.p_W.norm() - truth) / o.sensor.sigma(truth);
    EXPECT_LT(std::abs(z), 5.5);                          // within the noise
    EXPECT_LE(std::abs(p.p_W.y()), 0.3 + 0.02);
    EXPECT_LE(std::abs(p.p_W.z()), 0.25 + 0.02);
    sum += z;
    sum2 += z * z;
  }
  const double n = static_cast<double>(r.points.size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);   // unbiased
  EXPECT_NEAR(sd, 1.0, 0.08);    // sigma(d) as specified
  EXPECT_EQ(r.objects[0].points, expected);
}

TEST(Scan, RotatedBoxPointsLieOnItsVisibleFaces) {
  // A box turned 30 degrees, seen from above and to the side: three faces visible.
  const Vec3 size(0.5, 0.4, 0.3), centre(2.0, 0.2, 0.15);
  const Scene scene = sceneOf(json::array({box("B", size, centre, 30.0 * kDeg)}));
  ScanOptions o;
  o.sensor = sensorModel("kinect");
  o.sensor.cols = 160;
  o.sensor.rows = 120;
  o.dropout = false;
  o.X_WS = lookAtPose({0.5, -0.8, 1.2}, centre);
  const ScanResult r = scan(scene, o);
  ASSERT_GT(r.points.size(), 300u);
  const Isometry3 X_OW = scene.objects[0].X_WO.inverse();
  int faces_hit[6] = {0, 0, 0, 0, 0, 0};
  for (const ScanPoint& p : r.points) {
    const Vec3 q = X_OW * p.p_W;
    const double range = (p.p_W - o.X_WS.translation()).norm();
    const double tol = 5.5 * o.sensor.sigma(range);
    // Distance from the box surface: the largest of the six face distances.
    double signed_distance = -1e9;
    int face = -1;
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < 2; ++s) {
        const double dist = (s ? q[k] : -q[k]) - 0.5 * size[k];
        if (dist > signed_distance) signed_distance = dist, face = 2 * k + s;
      }
    EXPECT_LT(std::abs(signed_distance), tol);
    ++faces_hit[face];
  }
  // The faces towards the sensor carry the points; a few points near an edge
  // may lie nearer the plane of a face that looks away.
  const Vec3 s_O = X_OW * o.X_WS.translation();
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s) {
      const bool facing = (s ? s_O[k] : -s_O[k]) > 0.5 * size[k];
      if (facing) EXPECT_GT(faces_hit[2 * k + s], 20) << "face " << 2 * k + s;
      else EXPECT_LT(faces_hit[2 * k + s], 0.03 * r.points.size()) << "face " << 2 * k + s;
    }
}

TEST(Scan, PinholeFieldOfViewIsFilledExactly) {
  const Scene scene = sceneOf(json::array({box("wall", {0.1, 40, 40}, {3.05, 0, 0})}));
  ScanOptions o = narrow(60.0, 40.0, 40, 30);
  o.noise = false;
  const ScanResult r = scan(scene, o);
  EXPECT_EQ(r.hits, r.rays);
  ASSERT_EQ(static_cast<int>(r.points.size()), 40 * 30);
  double max_h = 0.0, max_v = 0.0;
  for (const ScanPoint& p : r.points) {
    EXPECT_NEAR(p.p_W.x(), 3.0, 1e-5);
    max_h = std::max(max_h, std::abs(std::atan2(p.p_W.y(), p.p_W.x())));
    max_v = std::max(max_v, std::abs(std::atan2(p.p_W.z(), p.p_W.x())));
  }
  // The outermost pixel centres lie half a pixel inside the edges of the image plane.
  EXPECT_NEAR(max_h, std::atan(std::tan(30.0 * kDeg) * 39.0 / 40.0), 1e-5);
  EXPECT_NEAR(max_v, std::atan(std::tan(20.0 * kDeg) * 29.0 / 30.0), 1e-5);
}

TEST(Scan, TiltingScannerCoversItsFieldOfView) {
  // Inside a closed room every beam of the 180 x 45 degree nodding scanner returns.
  json objects = json::array({box("front", {0.1, 20, 20}, {3.05, 0, 0}), box("left", {20, 0.1, 20}, {0, 2.05, 0}),
                              box("right", {20, 0.1, 20}, {0, -2.05, 0})});
  const Scene scene = sceneOf(objects);
  ScanOptions o;
  o.sensor = sensorModel("lms200-tilt");
  o.sensor.rows = 46;  // 1 degree steps of the tilt
  o.noise = false;
  o.dropout = false;
  const ScanResult r = scan(scene, o);
  EXPECT_EQ(r.rays, 181 * 46);
  EXPECT_EQ(r.hits, r.rays);
  double max_a = 0.0, max_e = 0.0;
  for (const ScanPoint& p : r.points) {
    const Vec3 d = p.p_W.normalized();
    const double a = std::asin(d.y()), e = std::atan2(d.z(), d.x());
    EXPECT_LE(std::abs(a), 90.0 * kDeg + 1e-5);
    if (std::abs(a) < 80 * kDeg) EXPECT_LE(std::abs(e), 22.5 * kDeg + 1e-5);
    max_a = std::max(max_a, std::abs(a));
    if (std::abs(a) < 80 * kDeg) max_e = std::max(max_e, std::abs(e));
  }
  EXPECT_NEAR(max_a, 90.0 * kDeg, 1e-4);
  EXPECT_NEAR(max_e, 22.5 * kDeg, 1e-4);
}

TEST(Scan, ObjectsOutsideTheFieldOfViewOrRangeAreNotSeen) {
  json objects = json::array({box("inside", {0.3, 0.3, 0.3}, {2, 0, 0}),
                              box("aside", {0.3, 0.3, 0.3}, {2, 3.5, 0}),     // 60 degrees off axis
                              box("far", {2, 2, 2}, {24, 0, 6}),              // beyond 20 m
                              box("near", {0.05, 0.05, 0.05}, {0.3, -0.2, 0})});  // nearer than 0.5 m
  const Scene scene = sceneOf(objects);
  ScanOptions o = narrow(90.0, 60.0, 90, 60);
  o.sensor.min_range = 0.5;
  const ScanResult r = scan(scene, o);
  EXPECT_GT(r.objects[0].points, 0);
  EXPECT_GT(r.objects[0].visibleFraction(), 0.1);
  for (int k : {1, 2, 3}) {
    EXPECT_EQ(r.objects[k].points, 0) << k;
    EXPECT_EQ(r.objects[k].visibleFraction(), 0.0) << k;
  }
  EXPECT_EQ(r.objects[3].hits, 0);  // blocked rays return nothing and are not hits
}

TEST(Scan, DropoutFollowsTheIntensityModel) {
  auto run = [](const json& material, double lo, double hi, double reference) {
    json b = box("B", {0.2, 2.0, 2.0}, {2.1, 0, 0});
    if (!material.is_null()) b["material"] = material;
    const Scene scene = sceneOf(json::array({b}));
    ScanOptions o = narrow(10.0, 10.0, 60, 60);  // cos(incidence) >= 0.993
    o.sensor.dropout = true;
    o.sensor.intensity_lo = lo;
    o.sensor.intensity_hi = hi;
    o.sensor.reference_range = reference;
    return scan(scene, o);
  };
  const ScanResult none = run({{"reflectivity", 0.0}}, 0.1, 0.3, 0.0);
  EXPECT_EQ(none.hits, 3600);
  EXPECT_EQ(none.points.size(), 0u);
  EXPECT_EQ(none.dropped, 3600);
  const ScanResult all = run({{"reflectivity", 1.0}}, 0.1, 0.3, 0.0);
  EXPECT_EQ(all.points.size(), 3600u);
  // I = 0.5 cos(theta) (2 / d)^2 ~ 0.5 with lo 0, hi 1: about half return.
  const ScanResult half = run({{"reflectivity", 0.5}}, 0.0, 1.0, 2.0);
  double expected = 0.0;
  ScanOptions probe = narrow(10.0, 10.0, 60, 60);
  probe.sensor.dropout = true;
  probe.sensor.intensity_lo = 0.0;
  probe.sensor.intensity_hi = 1.0;
  probe.sensor.reference_range = 2.0;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 60; ++i) {
      const Vec3 d = probe.sensor.rayDirection(i, j);
      expected += probe.sensor.returnProbability(0.5, d.x(), 2.0 / d.x());
    }
  EXPECT_NEAR(static_cast<double>(half.points.size()), expected, 4.0 * std::sqrt(3600 * 0.25));
  EXPECT_NEAR(expected / 3600.0, 0.5 * 0.98, 0.03);
  // A named material: black is lost by the Kinect at 2 m, white is not.
  ScanOptions kinect;
  kinect.sensor = sensorModel("kinect");
  kinect.sensor.cols = 64;
  kinect.sensor.rows = 48;
  for (const char* name : {"black", "white"}) {
    json b = box("B", {0.2, 3.0, 3.0}, {2.1, 0, 0});
    b["material"] = name;
    const ScanResult k = scan(sceneOf(json::array({b})), kinect);
    EXPECT_EQ(k.hits, 64 * 48);
    if (std::string(name) == "black") EXPECT_EQ(k.points.size(), 0u);
    else EXPECT_EQ(k.points.size(), 64u * 48u);
  }
  // No material: the sensor's default reflectivity.
  const Scene plain = sceneOf(json::array({box("B", {0.2, 3.0, 3.0}, {2.1, 0, 0})}));
  EXPECT_FALSE(plain.objects[0].reflectivity.has_value());
}

TEST(Scan, MaterialFieldIsValidated) {
  auto read = [](const json& material) {
    json b = box("B", {1, 1, 1}, {2, 0, 0});
    b["material"] = material;
    return parseScene({{"objects", json::array({b})}}, "m.json");
  };
  EXPECT_DOUBLE_EQ(*read("black").scene.objects[0].reflectivity, 0.05);
  EXPECT_DOUBLE_EQ(*read({{"reflectivity", 0.3}, {"name", "mine"}}).scene.objects[0].reflectivity, 0.3);
  EXPECT_THROW(read("chrome"), InputError);
  EXPECT_THROW(read({{"reflectivity", 1.5}}), InputError);
  EXPECT_FALSE(read({{"colour", "red"}}).scene.objects[0].reflectivity.has_value());
  EXPECT_THROW(read(3), InputError);
  try {
    read({{"reflectivity", -1}});
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("m.json"), std::string::npos);
    EXPECT_NE(what.find("'B'"), std::string::npos);
    EXPECT_NE(what.find("material.reflectivity"), std::string::npos);
  }
}

// Visible area of each object of `objects` from a wide ideal sensor at `from` looking at `at`.
std::vector<ObjectView> views(const json& objects, const Vec3& from, const Vec3& at, double spacing = 0.005) {
  ScanOptions o;
  o.sensor = sensorModel("ideal");
  o.sensor.cols = 8;
  o.sensor.rows = 6;
  o.X_WS = lookAtPose(from, at);
  o.surface_spacing = spacing;
  o.static_visibility = true;
  return scan(sceneOf(objects), o).objects;
}

TEST(Scan, VisibleFractionOfABoxSeenHeadOnIsItsFrontFace) {
  const auto v = views(json::array({box("B", {0.4, 0.6, 0.5}, {2, 0, 0})}), {0, 0, 0}, {2, 0, 0});
  EXPECT_NEAR(v[0].surface_area, 2 * (0.24 + 0.2 + 0.3), 1e-12);
  EXPECT_NEAR(v[0].visibleFraction(), 0.3 / 1.48, 1e-9);
}

TEST(Scan, VisibleFractionOfACubeSeenAlongItsDiagonalIsOneHalf) {
  const auto v = views(json::array({box("C", {0.5, 0.5, 0.5}, {0, 0, 0}, 0.0)}), {1.5, 1.5, 1.5}, {0, 0, 0});
  EXPECT_NEAR(v[0].visibleFraction(), 0.5, 1e-9);
}

TEST(Scan, VisibleAreasOfTheHalvesOfABoxAddUpToThatOfTheWholeBox) {
  const Vec3 from(0.3, 1.1, 1.4), at(2.0, 0.0, 0.2);
  const auto whole = views(json::array({box("W", {0.4, 0.8, 0.4}, {2.0, 0.0, 0.2})}), from, at);
  const auto halves = views(json::array({box("L", {0.4, 0.4, 0.4}, {2.0, -0.2, 0.2}),
                                         box("R", {0.4, 0.4, 0.4}, {2.0, 0.2, 0.2})}),
                            from, at);
  ASSERT_GT(whole[0].visible_area, 0.3);
  EXPECT_NEAR(halves[0].visible_area + halves[1].visible_area, whole[0].visible_area, 0.003 * whole[0].visible_area);
  // Front (0.32), top (0.32) and +y side (0.16) are visible, nothing else.
  EXPECT_NEAR(whole[0].visible_area, 0.32 + 0.32 + 0.16, 1e-9);
}

TEST(Scan, AnOccluderHidesExactlyItsShadow) {
  // A thin plate just in front of the box covers the half y < 0 of the line of
  // sight: half of the front face, the only face seen, stays visible.
  const json objects = json::array({box("B", {0.4, 0.6, 0.5}, {2, 0, 0}), box("P", {0.01, 1.0, 2.0}, {1.7, -0.5, 0})});
  const auto v = views(objects, {0, 0, 0}, {2, 0, 0});
  EXPECT_NEAR(v[0].visible_area, 0.15, 0.002);
  // Box hidden entirely behind a larger one.
  const auto hidden = views(json::array({box("F", {0.4, 1.0, 1.0}, {2, 0, 0}), box("H", {0.4, 0.5, 0.5}, {3, 0, 0})}),
                            {0, 0, 0}, {2, 0, 0});
  EXPECT_EQ(hidden[1].visible_area, 0.0);
  EXPECT_NEAR(hidden[0].visible_area, 1.0, 1e-9);
}

TEST(Scan, PointsAndHitsAddUpOverObjects) {
  SceneDocument doc = parseScene({{"container", {{"type", "iso20"}}},
                                  {"objects", json::array({box("A", {0.6, 0.6, 0.6}, {1.5, 0, 0.3}),
                                                           box("B", {0.6, 0.6, 0.6}, {1.5, 0.7, 0.3})})}},
                                 "c.json");
  ScanOptions o;
  o.sensor = sensorModel("fotonic-b70");
  o.X_WS = doorSensorPose(Vec3::Zero(), 0.5, 2.393 / 2);
  const ScanResult r = scan(doc.scene, o);
  int points = 0, hits = 0;
  for (const ObjectView& v : r.objects) points += v.points, hits += v.hits;
  EXPECT_EQ(points, static_cast<int>(r.points.size()));
  EXPECT_EQ(hits, r.hits);
  EXPECT_EQ(r.hits - r.dropped, points);
  EXPECT_EQ(r.hits, r.rays);  // inside the container every ray meets a wall
}

TEST(Scan, SameSeedSameScanWhateverTheThreads) {
  const Scene scene = sceneOf(json::array({box("A", {0.6, 0.6, 0.6}, {1.5, 0, 0.3}), box("B", {0.6, 0.6, 0.6}, {2.5, 0.5, 0.3})}));
  ScanOptions o;
  o.sensor = sensorModel("sr4000");
  o.X_WS = doorSensorPose(Vec3::Zero(), 0.5, 1.0);
  o.sensor.intensity_lo = 3.0;  // some dropout: I is about 4 at 2 m
  o.sensor.intensity_hi = 8.0;
  o.threads = 1;
  const ScanResult a = scan(scene, o);
  o.threads = 2;
  const ScanResult b = scan(scene, o);
  o.seed = 2;
  const ScanResult c = scan(scene, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_GT(a.dropped, 0);
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    ASSERT_EQ(a.points[k].p_W, b.points[k].p_W);
    ASSERT_EQ(a.points[k].object, b.points[k].object);
  }
  EXPECT_EQ(a.objects[0].visible_area, b.objects[0].visible_area);
  bool differs = a.points.size() != c.points.size();
  for (std::size_t k = 0; !differs && k < a.points.size(); ++k) differs = a.points[k].p_W != c.points[k].p_W;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace unpile
