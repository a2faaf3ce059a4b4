// The Bullet world behind generate and oracle: exact mass properties, the
// friction rule of docs/format.md, resting contacts with margin 0, and reuse by
// reset() that is bit-identical to a new world.
#include <unpile/simulation/physics_world.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

using test::box;

std::vector<BodyMaterial> materials(const Scene& scene) {
  std::vector<BodyMaterial> m;
  for (const SceneObject& o : scene.objects) m.push_back(nominalMaterial(o));
  return m;
}

TEST(MassProperties, BoxIsAnalytic) {
  const MassProperties m = massProperties(Shape(ConvexPolyhedron::box(Vec3(0.2, 0.4, 0.6))));
  EXPECT_NEAR(m.volume, 0.048, 1e-15);
  EXPECT_LT(m.centroid.norm(), 1e-15);
  EXPECT_NEAR(m.inertia_per_kg(0, 0), (0.16 + 0.36) / 12.0, 1e-14);
  EXPECT_NEAR(m.inertia_per_kg(1, 1), (0.04 + 0.36) / 12.0, 1e-14);
  EXPECT_NEAR(m.inertia_per_kg(2, 2), (0.04 + 0.16) / 12.0, 1e-14);
  EXPECT_NEAR(m.inertia_per_kg(0, 1), 0.0, 1e-15);
}

TEST(MassProperties, PrismApproachesTheCylinder) {
  // A 360-gon prism is within 0.01 % of the cylinder: I_zz = r^2 / 2, I_xx = r^2 / 4 + h^2 / 12 per kg.
  const double r = 0.3, h = 0.8;
  const MassProperties m = massProperties(Shape(ConvexPolyhedron::cylinder(r, h, 360)));
  EXPECT_NEAR(m.inertia_per_kg(2, 2), r * r / 2.0, 1e-4 * r * r);
  EXPECT_NEAR(m.inertia_per_kg(0, 0), r * r / 4.0 + h * h / 12.0, 1e-4 * r * r);
  EXPECT_NEAR(m.inertia_per_kg(0, 0), m.inertia_per_kg(1, 1), 1e-12);
}

TEST(MassProperties, CompoundShiftsToItsCentroid) {
  // Two unit cubes side by side along x: a 2 x 1 x 1 box, centred at x = 1.
  ShapePart a{ConvexPolyhedron::box(Vec3(1, 1, 1))}, b{ConvexPolyhedron::box(Vec3(1, 1, 1))};
  a.X_OP.translation() = Vec3(0.5, 0, 0);
  b.X_OP.translation() = Vec3(1.5, 0, 0);
  const MassProperties m = massProperties(Shape(std::vector<ShapePart>{a, b}));
  EXPECT_NEAR(m.centroid.x(), 1.0, 1e-14);
  EXPECT_NEAR(m.inertia_per_kg(0, 0), 2.0 / 12.0, 1e-14);
  EXPECT_NEAR(m.inertia_per_kg(1, 1), 5.0 / 12.0, 1e-14);
}

TEST(PhysicsWorld, BoxRestsOnTheFloorWithoutSinking) {
  Scene scene;
  scene.objects = {box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), box("B", {0.5, 0.4, 0.3}, {0.1, 0.2, 0.15})};
  PhysicsWorld world(scene, materials(scene));
  world.reset();
  world.step(480);
  const Isometry3 X = world.pose(1);
  EXPECT_LT((X.translation() - scene.objects[1].X_WO.translation()).norm(), 1e-3);
  EXPECT_LT(world.maxLinearSpeed(), 1e-3);
  EXPECT_NEAR(world.time(), 2.0, 1e-12);
}

TEST(PhysicsWorld, OffCentreCompoundTopplesAboutItsCentroid) {
  // An L of two cubes standing on the lower one, its centroid beyond the support: it must tip over.
  ShapePart foot{ConvexPolyhedron::box(Vec3(0.2, 0.2, 0.2))}, arm{ConvexPolyhedron::box(Vec3(0.6, 0.2, 0.2))};
  arm.X_OP.translation() = Vec3(0.2, 0, 0.2);
  Scene scene;
  scene.objects.push_back(box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true));
  SceneObject l;
  l.id = "L";
  l.shape = Shape(std::vector<ShapePart>{foot, arm});
  l.X_WO.translation() = Vec3(0, 0, 0.1);
  scene.objects.push_back(l);
  PhysicsWorld world(scene, materials(scene));
  world.reset();
  world.step(240);
  EXPECT_GT(std::abs(Quat(world.pose(1).linear()).angularDistance(Quat::Identity())), 0.3);
}

TEST(PhysicsWorld, ContactUsesTheSmallerFriction) {
  // A slope of tan(theta) = 0.5. With mu 0.8 on the box and 0.6 on the slope, the
  // contract's rule (min = 0.6) holds the box; Bullet's default (product 0.48) would not.
  const double theta = std::atan(0.5);
  auto run = [&](double mu_box, double mu_slope) {
    Scene scene;
    SceneObject slope = box("slope", {4, 2, 0.2}, Vec3::Zero(), true);
    slope.X_WO.linear() = Eigen::AngleAxisd(-theta, Vec3::UnitY()).toRotationMatrix();
    slope.friction = mu_slope;
    SceneObject b = box("B", {0.3, 0.3, 0.3}, Vec3::Zero());
    b.X_WO.linear() = slope.X_WO.linear();
    b.X_WO.translation() = slope.X_WO * Vec3(0, 0, 0.25);
    b.friction = mu_box;
    scene.objects = {slope, b};
    PhysicsWorld world(scene, materials(scene));
    world.reset();
    world.step(240);
    return (world.pose(1).translation() - b.X_WO.translation()).norm();
  };
  EXPECT_LT(run(0.8, 0.6), 0.005);
  EXPECT_GT(run(0.8, 0.45), 0.1);
}

// A small pile with contacts of every kind: a stack, a leaning box, a cylinder.
Scene smallPile() {
  Scene scene;
  scene.objects = {box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), box("B1", {0.4, 0.4, 0.4}, {0, 0, 0.2}),
                   box("B2", {0.4, 0.4, 0.4}, {0.05, 0, 0.6}), box("B3", {0.3, 0.3, 0.3}, {0.3, 0.1, 0.95})};
  SceneObject c;
  c.id = "C1";
  c.shape = Shape(ConvexPolyhedron::cylinder(0.15, 0.5, 36));
  c.X_WO.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  c.X_WO.translation() = Vec3(0.5, 0.0, 0.16);
  scene.objects.push_back(c);
  return scene;
}

std::vector<Isometry3> runWithout(PhysicsWorld& world, int removed, int steps) {
  std::vector<char> present(world.objectCount(), 1);
  if (removed >= 0) present[removed] = 0;
  world.reset(present);
  world.step(steps);
  std::vector<Isometry3> poses;
  for (int i = 0; i < world.objectCount(); ++i)
    if (world.isPresent(i)) poses.push_back(world.pose(i));
  return poses;
}

void expectIdentical(const std::vector<Isometry3>& a, const std::vector<Isometry3>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].matrix() == b[i].matrix()) << "object " << i;
}

TEST(PhysicsWorld, ResetIsBitIdenticalToANewWorld) {
  const Scene scene = smallPile();
  for (ContactNormal normal : {ContactNormal::kUnpileSat, ContactNormal::kGjkEpa}) {
    PhysicsOptions options;
    options.contact_normal = normal;
    PhysicsWorld reused(scene, materials(scene), options);
    // Runs in a different order than the fresh worlds, each with contacts and motion left behind.
    for (int removed : {3, -1, 1, 4, 2}) {
      const std::vector<Isometry3> again = runWithout(reused, removed, 300);
      PhysicsWorld fresh(scene, materials(scene), options);
      expectIdentical(again, runWithout(fresh, removed, 300));
    }
  }
}

TEST(PhysicsWorld, AddAndRemoveDuringARun) {
  const Scene scene = smallPile();
  PhysicsWorld world(scene, materials(scene));
  world.reset({1, 1, 0, 0, 0});
  EXPECT_FALSE(world.isPresent(2));
  world.step(10);
  world.add(2, scene.objects[2].X_WO);
  EXPECT_TRUE(world.isPresent(2));
  world.remove(1);
  world.step(120);
  EXPECT_LT(world.pose(2).translation().z(), 0.5);  // fell onto the floor once B1 was gone
  EXPECT_THROW(world.pose(1), std::logic_error);
  EXPECT_THROW(world.add(2, Isometry3::Identity()), std::logic_error);
}

TEST(RestMonitor, NeedsTheHoldTime) {
  Scene scene;
  scene.objects = {box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), box("B", {0.4, 0.4, 0.4}, {0, 0, 0.5})};
  PhysicsWorld world(scene, materials(scene));
  world.reset();
  RestMonitor monitor(RestThresholds{0.01, 3.0, 0.5});
  int steps = 0;
  while (!monitor.atRest() && steps < 2400) {
    world.step();
    monitor.update(world);
    ++steps;
  }
  EXPECT_TRUE(monitor.atRest());
  // falls 0.3 m (0.25 s), then must stay quiet for 0.5 s
  EXPECT_GT(world.time(), 0.7);
  EXPECT_LT(world.time(), 1.5);
}

// Displacement over the window: the same fall is at rest once the box has not
// moved for 0.5 s; a box sliding down a 30-degree ramp with little friction
// never is.
TEST(WindowRestMonitor, NeedsTheHoldTimeWithoutMotion) {
  Scene scene;
  scene.objects = {box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), box("B", {0.4, 0.4, 0.4}, {0, 0, 0.5})};
  PhysicsWorld world(scene, materials(scene));
  world.reset();
  WindowRestMonitor monitor(RestThresholds{0.01, 3.0, 0.5});
  while (!monitor.atRest() && world.time() < 10.0) {
    world.step();
    monitor.update(world);
  }
  EXPECT_TRUE(monitor.atRest());
  EXPECT_GT(world.time(), 0.7);
  EXPECT_LT(world.time(), 1.5);

  Scene ramp;
  SceneObject slope = box("ramp", {6, 2, 0.1}, {0, 0, 0}, true);
  slope.X_WO.linear() = Eigen::AngleAxisd(std::numbers::pi / 6, Vec3::UnitY()).toRotationMatrix();
  SceneObject block = box("B", {0.3, 0.3, 0.3}, {0, 0, 0}, false);
  block.X_WO.linear() = slope.X_WO.linear();
  block.X_WO.translation() = slope.X_WO.linear() * Vec3(0, 0, 0.2);
  for (SceneObject* o : {&slope, &block}) o->friction = 0.05;
  ramp.objects = {slope, block};
  PhysicsWorld sliding(ramp, materials(ramp));
  sliding.reset();
  WindowRestMonitor never(RestThresholds{0.01, 3.0, 0.5});
  while (sliding.time() < 1.5) {
    sliding.step();
    never.update(sliding);
    EXPECT_FALSE(never.atRest()) << "at t = " << sliding.time();
    if (never.atRest()) break;
  }
}

}  // namespace
}  // namespace unpile
