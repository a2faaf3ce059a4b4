// Reading scene files (docs/format.md, "Scene file") and rewriting them.
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/scene/overlaps.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace unpile {
namespace {

using std::numbers::pi;

using nlohmann::json;

const SceneObject& object(const SceneDocument& doc, const std::string& id) {
  const auto i = doc.scene.find(id);
  if (!i) throw std::runtime_error("no object " + id);
  return doc.scene.objects[*i];
}

SceneObject& object(Scene& scene, const std::string& id) { return scene.objects[*scene.find(id)]; }

Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rotX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

template <class A, class B>
void expectNear(const Eigen::MatrixBase<A>& a_expr, const Eigen::MatrixBase<B>& b_expr, double tol = 1e-12) {
  const auto a = a_expr.eval();
  const auto b = b_expr.eval();
  EXPECT_LE((a - b).norm(), tol) << "got\n" << a << "\nwant\n" << b;
}

double polygonArea(double r, int n) { return 0.5 * n * r * r * std::sin(2 * pi / n); }

// ---------------------------------------------------------------- shapes

TEST(SceneReader, ReadsEveryShapeTypeFromFile) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  EXPECT_EQ(doc.name, test::ioDataPath("all_shapes.json"));
  ASSERT_EQ(doc.scene.objects.size(), 7u);
  ASSERT_EQ(doc.object_of_entry.size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(doc.object_of_entry[k], static_cast<int>(k));
    EXPECT_EQ(doc.scene.objects[k].id, doc.json["objects"][k]["id"].get<std::string>());
    EXPECT_FALSE(doc.scene.objects[k].from_container);
  }
  EXPECT_TRUE(doc.q_IS.isApprox(Quat::Identity()));
}

TEST(SceneReader, BoxHasFullExtents) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  const SceneObject& box = object(doc, "box");
  ASSERT_EQ(box.shape.parts().size(), 1u);
  const ConvexPolyhedron& hull = box.shape.parts()[0].hull;
  ASSERT_TRUE(hull.boxHalfExtents().has_value());
  expectNear(*hull.boxHalfExtents(), Vec3(0.3, 0.2, 0.1));
  EXPECT_NEAR(box.shape.volume(), 0.6 * 0.4 * 0.2, 1e-12);
  EXPECT_EQ(hull.vertices().size(), 8u);
  expectNear(box.X_WO.translation(), Vec3(0, 0, 0.1));
}

TEST(SceneReader, CylinderVerticesLieOnTheCircleAtMultiplesOfTheSegmentAngle) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  struct Case {
    const char* id;
    int segments;
  };
  for (const Case c : {Case{"cyl8", 8}, Case{"cyl", 36}}) {  // 36 is the default
    SCOPED_TRACE(c.id);
    const ConvexPolyhedron& hull = object(doc, c.id).shape.parts()[0].hull;
    ASSERT_EQ(hull.vertices().size(), 2u * c.segments);
    std::multiset<long> steps_bottom, steps_top;
    for (const Vec3& v : hull.vertices()) {
      EXPECT_NEAR(std::hypot(v.x(), v.y()), 0.1, 1e-12);
      ASSERT_NEAR(std::abs(v.z()), 0.15, 1e-12);
      const double k = std::atan2(v.y(), v.x()) / (2 * pi / c.segments);
      EXPECT_NEAR(k, std::round(k), 1e-9) << "vertex off the segment angles";
      const long step = (std::lround(k) + c.segments) % c.segments;
      (v.z() > 0 ? steps_top : steps_bottom).insert(step);
    }
    // Every angle 2*pi*k/segments once at each end, starting at local x.
    std::multiset<long> all;
    for (long k = 0; k < c.segments; ++k) all.insert(k);
    EXPECT_EQ(steps_bottom, all);
    EXPECT_EQ(steps_top, all);
    EXPECT_NEAR(object(doc, c.id).shape.volume(), polygonArea(0.1, c.segments) * 0.3, 1e-12);
  }
}

TEST(SceneReader, BarrelIsTwoFrustumsWidestAtMidHeight) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  const SceneObject& barrel = object(doc, "barrel");
  const ConvexPolyhedron& hull = barrel.shape.parts()[0].hull;
  ASSERT_EQ(hull.vertices().size(), 48u);  // three rings of 16
  int mid = 0;
  for (const Vec3& v : hull.vertices()) {
    const double r = std::hypot(v.x(), v.y());
    if (std::abs(v.z()) < 1e-12) {
      ++mid;
      EXPECT_NEAR(r, 0.3, 1e-12);
    } else {
      EXPECT_NEAR(std::abs(v.z()), 0.45, 1e-12);
      EXPECT_NEAR(r, 0.25, 1e-12);
    }
    const double k = std::atan2(v.y(), v.x()) / (2 * pi / 16);
    EXPECT_NEAR(k, std::round(k), 1e-9);
  }
  EXPECT_EQ(mid, 16);
  const double a_end = polygonArea(0.25, 16), a_mid = polygonArea(0.3, 16);
  const double frustum = 0.45 / 3.0 * (a_end + a_mid + std::sqrt(a_end * a_mid));
  EXPECT_NEAR(barrel.shape.volume(), 2 * frustum, 1e-12);
  const Aabb box = barrel.aabb();
  expectNear(box.min, Vec3(-1.3, -0.3, 0.0));
  expectNear(box.max, Vec3(-0.7, 0.3, 0.9));
}

TEST(SceneReader, ConvexIsTheHullOfItsVertices) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  const SceneObject& tet = object(doc, "tet");
  const ConvexPolyhedron& hull = tet.shape.parts()[0].hull;
  EXPECT_EQ(hull.vertices().size(), 4u);  // the interior point is not a hull vertex
  EXPECT_NEAR(tet.shape.volume(), 1.0 / 6.0, 1e-12);
  expectNear(tet.shape.centroid(), Vec3(0.25, 0.25, 0.25));
}

TEST(SceneReader, CompoundPartsKeepTheirPoses) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  const SceneObject& ell = object(doc, "ell");
  const auto& parts = ell.shape.parts();
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_TRUE(parts[0].X_OP.matrix().isIdentity());
  expectNear(parts[1].X_OP.translation(), Vec3(0.4, 0, 0.4));
  expectNear(parts[1].X_OP.linear(), Mat3::Identity());
  expectNear(parts[2].X_OP.translation(), Vec3(-0.4, 0, 0.2));
  expectNear(parts[2].X_OP.linear(), rotX(pi / 2));
  ASSERT_TRUE(parts[1].hull.boxHalfExtents().has_value());
  expectNear(*parts[1].hull.boxHalfExtents(), Vec3(0.1, 0.1, 0.3));
  EXPECT_EQ(parts[2].hull.vertices().size(), 12u);

  const double v0 = 1.0 * 0.2 * 0.2, v1 = 0.2 * 0.2 * 0.6, v2 = polygonArea(0.05, 6) * 0.2;
  EXPECT_NEAR(ell.shape.volume(), v0 + v1 + v2, 1e-12);
  const Vec3 centroid = (v1 * Vec3(0.4, 0, 0.4) + v2 * Vec3(-0.4, 0, 0.2)) / (v0 + v1 + v2);
  expectNear(ell.shape.centroid(), centroid);
  expectNear(ell.centreOfMass(), centroid + Vec3(0, -1, 0.1));
  // The rotated cylinder lies along y: its AABB spans y in [-0.1, 0.1] about the object.
  const Aabb box = ell.aabb();
  expectNear(box.min, Vec3(-0.5, -1.1, 0.0));
  expectNear(box.max, Vec3(0.5, -0.9, 0.8));
}

// ---------------------------------------------------------------- physical fields

TEST(SceneReader, StaticMassAndFrictionFallBackToDefaults) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  EXPECT_TRUE(object(doc, "floor").is_static);
  EXPECT_FALSE(object(doc, "box").is_static);  // omitted: movable
  EXPECT_EQ(doc.scene.movableCount(), 6);

  EXPECT_DOUBLE_EQ(object(doc, "box").mass_min, 12.5);  // a number: exact mass
  EXPECT_DOUBLE_EQ(object(doc, "box").mass_max, 12.5);
  EXPECT_DOUBLE_EQ(object(doc, "cyl8").mass_min, 3.0);  // [min, max]
  EXPECT_DOUBLE_EQ(object(doc, "cyl8").mass_max, 9.0);
  EXPECT_DOUBLE_EQ(object(doc, "cyl").mass_min, 2.0);  // defaults.mass
  EXPECT_DOUBLE_EQ(object(doc, "cyl").mass_max, 40.0);

  EXPECT_DOUBLE_EQ(object(doc, "box").friction, 0.3);
  EXPECT_DOUBLE_EQ(object(doc, "cyl").friction, 0.7);  // defaults.friction
  EXPECT_DOUBLE_EQ(object(doc, "floor").friction, 0.7);
}

TEST(SceneReader, BuiltInDefaultsWithoutADefaultsBlock) {
  const SceneDocument doc = parseScene(json::parse(R"({"objects": [
      {"id": "a", "shape": {"type": "box", "size": [1, 1, 1]}, "pose": {"position": [0, 0, 0.5]}},
      {"id": "b", "shape": {"type": "box", "size": [1, 1, 1]}, "pose": {"position": [2, 0, 0.5]},
       "mass": 0.25, "friction": 0}]})"),
                                       "inline");
  const SceneObject& a = object(doc, "a");
  EXPECT_DOUBLE_EQ(a.mass_min, 1.0);
  EXPECT_DOUBLE_EQ(a.mass_max, 50.0);
  EXPECT_DOUBLE_EQ(a.friction, 0.5);
  EXPECT_FALSE(a.is_static);
  EXPECT_DOUBLE_EQ(object(doc, "b").friction, 0.0);  // zero friction is allowed
  EXPECT_DOUBLE_EQ(object(doc, "b").mass_max, 0.25);
  // Only one of mass/friction in the defaults: the other keeps its built-in value.
  const SceneDocument partial = parseScene(json::parse(R"({"defaults": {"friction": 0.9}, "objects": [
      {"id": "a", "shape": {"type": "box", "size": [1, 1, 1]}, "pose": {"position": [0, 0, 0.5]}}]})"),
                                           "inline");
  EXPECT_DOUBLE_EQ(partial.scene.objects[0].friction, 0.9);
  EXPECT_DOUBLE_EQ(partial.scene.objects[0].mass_min, 1.0);
  EXPECT_DOUBLE_EQ(partial.scene.objects[0].mass_max, 50.0);
}

// ---------------------------------------------------------------- orientation

TEST(SceneReader, QuaternionIsXyzwAndNormalised) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  // [0, 0, 0.7071, 0.7071]: a 90-degree yaw. In w-first order it would be a
  // half turn about an axis in the xy plane instead.
  const Mat3 yaw90 = (Mat3() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
  const Mat3 R = object(doc, "box").X_WO.linear();
  expectNear(R, yaw90, 1e-12);
  expectNear(R * Vec3::UnitX(), Vec3::UnitY());
  expectNear(R.transpose() * R, Mat3::Identity(), 1e-14);  // normalised despite 0.7071 != 1/sqrt(2)
  // [0, 0, 2, 2] has length 2*sqrt(2): the same rotation after normalisation.
  expectNear(object(doc, "tet").X_WO.linear(), yaw90, 1e-14);
  expectNear(object(doc, "tet").X_WO.translation(), Vec3(0, 1, 0));
  // Omitted: identity.
  expectNear(object(doc, "cyl").X_WO.linear(), Mat3::Identity(), 0.0);
}

// Huge but finite components mean the direction they point in; scaling first
// keeps their squares from overflowing.
TEST(SceneReader, HugeQuaternionAndUpAreScaledBeforeNormalising) {
  const SceneDocument huge = parseScene(json::parse(R"({"up": [0, 1e200, 0], "objects": [
      {"id": "b", "shape": {"type": "box", "size": [1, 2, 3]},
       "pose": {"position": [0, 0, 0], "orientation": [1e200, 0, 0, 1e200]}}]})"), "huge");
  const SceneDocument plain = parseScene(json::parse(R"({"up": [0, 1, 0], "objects": [
      {"id": "b", "shape": {"type": "box", "size": [1, 2, 3]},
       "pose": {"position": [0, 0, 0], "orientation": [1, 0, 0, 1]}}]})"), "plain");
  expectNear(huge.q_IS.coeffs(), plain.q_IS.coeffs(), 1e-15);
  expectNear(object(huge, "b").X_WO.matrix(), object(plain, "b").X_WO.matrix(), 1e-15);
  // A quarter turn about x takes the file's z to -y, which is down when y is up.
  expectNear(object(plain, "b").X_WO.linear() * Vec3::UnitZ(), Vec3(0, 0, -1), 1e-15);
}

// The limits are inclusive: a 1 µm sliver, 1 km sides and friction 10 are read.
TEST(SceneReader, ValuesAtTheLimitsAreRead) {
  const SceneDocument doc = parseScene(json::parse(R"({"objects": [
      {"id": "sliver", "shape": {"type": "box", "size": [1, 1e-6, 1]}, "pose": {"position": [1e6, 0, 0]},
       "mass": [1e-3, 1e5], "friction": 10},
      {"id": "slab", "static": true, "shape": {"type": "box", "size": [1000, 1000, 1]},
       "pose": {"position": {"x": -1e6, "y": 0, "z": 0}}}]})"), "limits");
  expectNear(object(doc, "sliver").X_WO.translation(), Vec3(1e6, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(object(doc, "sliver").mass_max, 1e5);
  EXPECT_DOUBLE_EQ(object(doc, "sliver").friction, 10.0);
}

TEST(SceneReader, RpyIsFixedAxisRollPitchYaw) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  expectNear(object(doc, "cyl8").X_WO.linear(), rotZ(0.5));

  auto read = [](const std::string& pose) {
    const std::string text =
        R"({"objects": [{"id": "o", "shape": {"type": "box", "size": [1, 1, 1]}, "pose": )" + pose + "}]}";
    return parseScene(json::parse(text), "inline").scene.objects[0].X_WO;
  };
  // roll 90 then yaw 90 about the fixed axes: x -> y, z -> -y -> x.
  const Isometry3 X = read(R"({"position": [1, 2, 3], "rpy": [1.5707963267948966, 0, 1.5707963267948966]})");
  expectNear(X.linear() * Vec3::UnitX(), Vec3::UnitY());
  expectNear(X.linear() * Vec3::UnitZ(), Vec3::UnitX());
  expectNear(X.translation(), Vec3(1, 2, 3));
  // General angles: R = Rz(yaw) Ry(pitch) Rx(roll), as in ROS (tf2 setRPY).
  const Isometry3 Y = read(R"({"position": [0, 0, 0], "rpy": [0.1, 0.2, 0.3]})");
  expectNear(Y.linear(), rotZ(0.3) * rotY(0.2) * rotX(0.1));
  // The same rotation given as the quaternion [x, y, z, w].
  const Isometry3 Q = read(
      R"({"position": [0, 0, 0], "orientation": [0.034270798550482096, 0.10602051106179562, 0.1435721750273919, 0.9833474432563558]})");
  expectNear(Q.linear(), Y.linear(), 1e-12);
}

// ---------------------------------------------------------------- container

TEST(SceneReader, Iso20ContainerAddsWallsAroundTheInsideShiftedByPosition) {
  const SceneDocument doc = readScene(test::ioDataPath("iso20_shifted.json"));
  ASSERT_EQ(doc.scene.objects.size(), 6u);
  ASSERT_EQ(doc.object_of_entry, std::vector<int>{0});
  EXPECT_EQ(doc.scene.objects[0].id, "B1");
  const Vec3 p(1, 2, 3);
  const Vec3 inside_min = p + Vec3(0, -1.176, 0), inside_max = p + Vec3(5.898, 1.176, 2.393);
  const std::vector<std::string> walls = {"floor", "wall_left", "wall_right", "wall_back", "ceiling"};
  for (const std::string& id : walls) {
    SCOPED_TRACE(id);
    const SceneObject& w = object(doc, id);
    EXPECT_TRUE(w.is_static);
    EXPECT_TRUE(w.from_container);
    EXPECT_DOUBLE_EQ(w.friction, 0.4);  // defaults.friction
    const Aabb box = w.aabb();
    // Never inside the loading space: the overlap with it has no thickness.
    const Vec3 lo = box.min.cwiseMax(inside_min), hi = box.max.cwiseMin(inside_max);
    EXPECT_LE((hi - lo).minCoeff(), 1e-12);
    // The door side (x < p.x) is open.
    EXPECT_GE(box.min.x(), p.x() - 1e-12);
  }
  // Each wall's inner face lies on its plane of the inside box, 0.1 m thick.
  const double tol = 1e-12;
  const Aabb floor = object(doc, "floor").aabb(), ceiling = object(doc, "ceiling").aabb();
  const Aabb left = object(doc, "wall_left").aabb(), right = object(doc, "wall_right").aabb();
  const Aabb back = object(doc, "wall_back").aabb();
  EXPECT_NEAR(floor.max.z(), 3.0, tol);
  EXPECT_NEAR(floor.min.z(), 2.9, tol);
  EXPECT_NEAR(ceiling.min.z(), 3.0 + 2.393, tol);
  EXPECT_NEAR(ceiling.max.z(), 3.0 + 2.393 + 0.1, tol);
  EXPECT_NEAR(left.min.y(), 2.0 + 1.176, tol);
  EXPECT_NEAR(left.max.y(), 2.0 + 1.176 + 0.1, tol);
  EXPECT_NEAR(right.max.y(), 2.0 - 1.176, tol);
  EXPECT_NEAR(right.min.y(), 2.0 - 1.176 - 0.1, tol);
  EXPECT_NEAR(back.min.x(), 1.0 + 5.898, tol);
  EXPECT_NEAR(back.max.x(), 1.0 + 5.898 + 0.1, tol);
  // The walls cover the whole inside extent of their plane.
  EXPECT_LE(floor.min.x(), 1.0 + tol);
  EXPECT_GE(floor.max.x(), 6.898 - tol);
  EXPECT_LE(floor.min.y(), 2.0 - 1.176 + tol);
  EXPECT_GE(floor.max.y(), 2.0 + 1.176 - tol);
  EXPECT_NEAR(left.min.z(), 3.0, tol);
  EXPECT_NEAR(left.max.z(), 5.393, tol);
  EXPECT_LE(back.min.y(), 2.0 - 1.176 + tol);
  EXPECT_GE(back.max.y(), 2.0 + 1.176 - tol);
  // The box resting on the floor touches it without inter-penetrating.
  EXPECT_TRUE(findOverlaps(doc.scene).empty());
}

TEST(SceneReader, Iso20PositionIsInTheFilesFrame) {
  const SceneDocument doc = parseScene(json::parse(R"({"up": [0, 1, 0],
      "container": {"type": "iso20", "position": [1, 2, 3]}, "objects": []})"),
                                       "inline");
  ASSERT_EQ(doc.scene.objects.size(), 5u);
  // File point (1, 2, 3) with y up is (1, -3, 2) internally: the floor top is at file y = 2.
  const Aabb floor = object(doc, "floor").aabb();
  EXPECT_NEAR(floor.max.z(), 2.0, 1e-12);
  EXPECT_NEAR(floor.min.x(), 1.0, 1e-12);
  EXPECT_NEAR(object(doc, "wall_left").aabb().min.y(), -3.0 + 1.176, 1e-12);
  EXPECT_NEAR(object(doc, "ceiling").aabb().min.z(), 2.0 + 2.393, 1e-12);
}

// ---------------------------------------------------------------- up

TEST(SceneReader, YUpSceneEqualsTheSameSceneRotatedToZUp) {
  const SceneDocument y_up = readScene(test::ioDataPath("yup_scene.json"));
  const SceneDocument z_up = readScene(test::ioDataPath("zup_scene.json"));
  expectNear(y_up.q_IS * Vec3::UnitY(), Vec3::UnitZ());
  ASSERT_EQ(y_up.scene.objects.size(), z_up.scene.objects.size());
  for (size_t i = 0; i < y_up.scene.objects.size(); ++i) {
    const SceneObject& a = y_up.scene.objects[i];
    const SceneObject& b = z_up.scene.objects[i];
    SCOPED_TRACE(a.id);
    EXPECT_EQ(a.id, b.id);
    expectNear(a.X_WO.translation(), b.X_WO.translation(), 1e-12);
    expectNear(a.X_WO.linear(), b.X_WO.linear(), 1e-12);
    expectNear(a.centreOfMass(), b.centreOfMass(), 1e-12);
    expectNear(a.aabb().min, b.aabb().min, 1e-12);
    expectNear(a.aabb().max, b.aabb().max, 1e-12);
  }
  // Gravity acts along internal -z: the y-up floor's top is the internal z = 0 plane.
  EXPECT_NEAR(object(y_up, "floor").aabb().max.z(), 0.0, 1e-12);
  // Same answers: the same inter-penetrating pairs at the same depths.
  const auto oy = findOverlaps(y_up.scene), oz = findOverlaps(z_up.scene);
  ASSERT_EQ(oy.size(), oz.size());
  ASSERT_FALSE(oy.empty());  // B1 and C1 overlap, so this compares something
  for (size_t k = 0; k < oy.size(); ++k) {
    EXPECT_EQ(oy[k].a, oz[k].a);
    EXPECT_EQ(oy[k].b, oz[k].b);
    EXPECT_NEAR(oy[k].penetration.depth, oz[k].penetration.depth, 1e-9);
  }
}

TEST(SceneReader, ExplicitZUpIsTheDefaultAndUpNeedNotBeUnit) {
  const std::string objects =
      R"("objects": [{"id": "a", "shape": {"type": "box", "size": [1, 2, 3]},
          "pose": {"position": [1, 2, 3], "rpy": [0.1, 0.2, 0.3]}}])";
  const SceneDocument plain = parseScene(json::parse("{" + objects + "}"), "a");
  const SceneDocument z = parseScene(json::parse(R"({"up": [0, 0, 5], )" + objects + "}"), "b");
  expectNear(z.q_IS * Vec3::UnitZ(), Vec3::UnitZ());
  expectNear(plain.scene.objects[0].X_WO.linear(), z.scene.objects[0].X_WO.linear(), 1e-14);
  expectNear(plain.scene.objects[0].X_WO.translation(), z.scene.objects[0].X_WO.translation(), 1e-14);
  const SceneDocument y = parseScene(json::parse(R"({"up": [0, 3, 0], )" + objects + "}"), "c");
  expectNear(y.q_IS * Vec3::UnitY(), Vec3::UnitZ());
  expectNear(y.scene.objects[0].X_WO.translation(), Vec3(1, -3, 2));
}

// ---------------------------------------------------------------- rewriting

TEST(SceneWriter, UnchangedSceneIsWrittenBackUnchanged) {
  for (const char* file : {"all_shapes.json", "yup_scene.json", "iso20_shifted.json"}) {
    SCOPED_TRACE(file);
    const SceneDocument doc = readScene(test::ioDataPath(file));
    std::ifstream in(test::ioDataPath(file));
    EXPECT_EQ(sceneJson(doc, doc.scene), json::parse(in));
  }
}

TEST(SceneWriter, UnknownFieldsSurviveAtEveryLevel) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  Scene moved = doc.scene;
  for (SceneObject& o : moved.objects)
    if (!o.is_static) o.X_WO.translation() += Vec3(0.01, 0.02, 0.03);
  const json out = sceneJson(doc, moved);
  EXPECT_EQ(out["format_version"], "test-1");
  EXPECT_EQ(out["defaults"]["comment"], "kept");
  const json& box = out["objects"][1];
  EXPECT_EQ(box["id"], "box");
  EXPECT_EQ(box["colour"], "red");
  EXPECT_EQ(box["shape"]["material"], "cardboard");
  EXPECT_EQ(box["pose"]["frame_id"], "map");
  EXPECT_EQ(box["mass"], 12.5);
  // Shapes are written as given, not as the polyhedra they became.
  for (size_t k = 0; k < out["objects"].size(); ++k) EXPECT_EQ(out["objects"][k]["shape"], doc.json["objects"][k]["shape"]);
  // Same ids in the same order.
  ASSERT_EQ(out["objects"].size(), doc.json["objects"].size());
  for (size_t k = 0; k < out["objects"].size(); ++k) EXPECT_EQ(out["objects"][k]["id"], doc.json["objects"][k]["id"]);
}

TEST(SceneWriter, OnlyMovedPosesChangeNotation) {
  const SceneDocument doc = readScene(test::ioDataPath("all_shapes.json"));
  Scene moved = doc.scene;
  object(moved, "cyl8").X_WO.translation() += Vec3(0, 0, 0.1);  // was given as rpy
  object(moved, "box").X_WO.translation() += Vec3(0.5, 0, 0);  // unnormalised quaternion
  const json out = sceneJson(doc, moved);

  const json& cyl8 = out["objects"][2]["pose"];
  EXPECT_FALSE(cyl8.contains("rpy"));
  ASSERT_TRUE(cyl8.contains("orientation"));
  const std::vector<double> p = cyl8["position"], q = cyl8["orientation"];
  expectNear(Vec3(p[0], p[1], p[2]), Vec3(1, 0, 0.25));
  ASSERT_EQ(q.size(), 4u);
  const double sign = q[3] < 0 ? -1.0 : 1.0;  // q and -q are the same rotation
  EXPECT_NEAR(sign * q[0], 0.0, 1e-12);
  EXPECT_NEAR(sign * q[1], 0.0, 1e-12);
  EXPECT_NEAR(sign * q[2], std::sin(0.25), 1e-12);  // [x, y, z, w] of Rz(0.5)
  EXPECT_NEAR(sign * q[3], std::cos(0.25), 1e-12);

  const json& box = out["objects"][1]["pose"];
  EXPECT_EQ(box["frame_id"], "map");
  const std::vector<double> bq = box["orientation"];
  EXPECT_NEAR(std::sqrt(bq[0] * bq[0] + bq[1] * bq[1] + bq[2] * bq[2] + bq[3] * bq[3]), 1.0, 1e-12);  // written normalised

  // Unchanged poses keep the author's notation, byte for byte.
  EXPECT_EQ(out["objects"][3]["pose"], doc.json["objects"][3]["pose"]);
  EXPECT_EQ(out["objects"][5]["pose"], doc.json["objects"][5]["pose"]);  // [0, 0, 2, 2] stays
  EXPECT_EQ(out["objects"][5]["pose"]["orientation"], json::parse("[0, 0, 2, 2]"));
  EXPECT_EQ(out["objects"][0], doc.json["objects"][0]);

  // Reading the result gives the moved scene.
  const SceneDocument again = parseScene(out, "again");
  for (size_t i = 0; i < moved.objects.size(); ++i) {
    SCOPED_TRACE(moved.objects[i].id);
    expectNear(again.scene.objects[i].X_WO.translation(), moved.objects[i].X_WO.translation(), 1e-12);
    expectNear(again.scene.objects[i].X_WO.linear(), moved.objects[i].X_WO.linear(), 1e-12);
  }
}

TEST(SceneWriter, MovedPosesAreWrittenInTheFilesFrame) {
  const SceneDocument doc = readScene(test::ioDataPath("yup_scene.json"));
  Scene moved = doc.scene;
  object(moved, "C1").X_WO.translation() += Vec3(0, 0, 0.5);  // up, internally
  SceneObject& b1 = object(moved, "B1");
  b1.X_WO.linear() = rotZ(pi / 2) * b1.X_WO.linear();  // a quarter turn about the vertical
  const json out = sceneJson(doc, moved);

  EXPECT_EQ(out["up"], json::parse("[0, 1, 0]"));
  EXPECT_EQ(out["objects"][0], doc.json["objects"][0]);  // floor untouched
  const json& c1 = out["objects"][2]["pose"];
  EXPECT_FALSE(c1.contains("rpy"));
  const std::vector<double> p = c1["position"];
  expectNear(Vec3(p[0], p[1], p[2]), Vec3(0.6, 0.75, -0.1));  // up is +y in the file
  // The vertical is the file's y: 30 + 90 degrees about y is [0, sin 60, 0, cos 60].
  const json& b1_pose = out["objects"][1]["pose"];
  const std::vector<double> bp = b1_pose["position"], q = b1_pose["orientation"];
  expectNear(Vec3(bp[0], bp[1], bp[2]), Vec3(0.3, 0.2, -0.1));
  const double sign = q[3] < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(sign * q[0], 0.0, 1e-12);
  EXPECT_NEAR(sign * q[1], std::sin(pi / 3), 1e-12);
  EXPECT_NEAR(sign * q[2], 0.0, 1e-12);
  EXPECT_NEAR(sign * q[3], std::cos(pi / 3), 1e-12);

  const SceneDocument again = parseScene(out, "again");
  for (size_t i = 0; i < moved.objects.size(); ++i) {
    SCOPED_TRACE(moved.objects[i].id);
    expectNear(again.scene.objects[i].X_WO.translation(), moved.objects[i].X_WO.translation(), 1e-12);
    expectNear(again.scene.objects[i].X_WO.linear(), moved.objects[i].X_WO.linear(), 1e-12);
  }
}

TEST(SceneWriter, NewSceneJsonRoundTripsAShiftedContainerScene) {
  const SceneDocument doc = readScene(test::ioDataPath("iso20_shifted.json"));
  const json out = newSceneJson(doc.scene, true);
  EXPECT_EQ(out["objects"].size(), 1u);  // the walls become the container preset
  const SceneDocument again = parseScene(out, "new");
  ASSERT_EQ(again.scene.objects.size(), doc.scene.objects.size());
  for (size_t i = 0; i < doc.scene.objects.size(); ++i) {
    const SceneObject& a = doc.scene.objects[i];
    const SceneObject& b = again.scene.objects[i];
    SCOPED_TRACE(a.id);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.is_static, b.is_static);
    EXPECT_DOUBLE_EQ(a.friction, b.friction);
    EXPECT_DOUBLE_EQ(a.mass_min, b.mass_min);
    EXPECT_DOUBLE_EQ(a.mass_max, b.mass_max);
    expectNear(a.aabb().min, b.aabb().min, 1e-12);
    expectNear(a.aabb().max, b.aabb().max, 1e-12);
  }
  // Without the preset, the walls are written as ordinary static boxes.
  const json flat = newSceneJson(doc.scene, false);
  EXPECT_FALSE(flat.contains("container"));
  ASSERT_EQ(flat["objects"].size(), 6u);
  EXPECT_EQ(flat["objects"][1]["id"], "floor");
  EXPECT_EQ(flat["objects"][1]["static"], true);
}

TEST(SceneWriter, WriteJsonReplacesTheFileWhole) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("unpile_io_write_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.json").string();
  { std::ofstream(path) << "old contents that are longer than the new ones ......................\n"; }
  const json value = {{"a", 1}, {"b", {1.5, 2.5}}};
  writeJson(value, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(json::parse(text.str()), value);
  EXPECT_EQ(text.str().back(), '\n');
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  // An unwritable target throws and creates nothing.
  EXPECT_ANY_THROW(writeJson(value, (dir / "missing_dir" / "x.json").string()));
  EXPECT_FALSE(std::filesystem::exists(dir / "missing_dir"));
  std::filesystem::remove_all(dir);
}

std::string slurpFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A symbolic link is written through: the link stays, its target gets the text.
TEST(SceneWriter, WritesThroughSymbolicLinks) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("unpile_io_link_" + std::to_string(::getpid()));
  fs::create_directories(dir / "real");
  fs::create_symlink("real/out.json", dir / "link.json");  // relative, and dangling until written
  writeText("first\n", (dir / "link.json").string());
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.json")));
  EXPECT_EQ(slurpFile(dir / "real" / "out.json"), "first\n");
  writeText("second\n", (dir / "link.json").string());
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.json")));
  EXPECT_EQ(slurpFile(dir / "real" / "out.json"), "second\n");
  fs::remove_all(dir);
}

// A FIFO is written into, not replaced by a regular file.
TEST(SceneWriter, WritesIntoAFifo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("unpile_io_fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurpFile(fifo); });
  writeText("through the pipe\n", fifo.string());
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  fs::remove_all(dir);
}

// A folder is refused before anything is written, and no temporary is left.
TEST(SceneWriter, RefusesAFolderAndLeavesNothingBehind) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("unpile_io_folder_" + std::to_string(::getpid()));
  fs::create_directories(dir / "taken");
  EXPECT_THROW(writeText("x", (dir / "taken").string()), std::runtime_error);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
  fs::remove_all(dir);
}

// The pid of a process that has ended (forked and reaped here).
pid_t endedProcess() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

// What a killed writer left (.NAME.unpile-tmp.PID of an ended process) is removed;
// the temporaries of a running process, and other files, are kept: a user's own
// foo.tmp123 too, whatever process 123 was.
TEST(SceneWriter, RemovesOnlyTheTemporariesOfEndedWriters) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("unpile_io_stale_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string dead = std::to_string(endedProcess()), alive = std::to_string(::getpid());
  const std::vector<std::string> stale = {".a.json.unpile-tmp." + dead, ".b.json.unpile-tmp." + dead};
  const std::vector<std::string> kept = {"a.json", ".a.json.unpile-tmp." + alive, ".c.json.unpile-tmp.x",
                                         ".unpile-tmp." + dead, "a.json.unpile-tmp." + dead, "a.json.tmp" + dead,
                                         "foo.tmp" + dead, "d.tmp"};
  for (const std::string& name : stale) writeText("half", (dir / name).string());
  for (const std::string& name : kept) writeText("kept", (dir / name).string());
  auto names = [&] {
    std::set<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir)) found.insert(entry.path().filename().string());
    return found;
  };
  removeStaleTemporaries((dir / "a.json").string());  // of a.json only
  std::set<std::string> expected(kept.begin(), kept.end());
  expected.insert(stale[1]);
  EXPECT_EQ(names(), expected);
  removeStaleTemporariesIn(dir.string());  // of every file
  expected.erase(stale[1]);
  EXPECT_EQ(names(), expected);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace unpile
