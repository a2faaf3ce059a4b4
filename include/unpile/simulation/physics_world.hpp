#pragma once
// Rigid-body simulation of a scene with Bullet 3 (double-precision build), the
// physics behind `unpile generate` and `unpile oracle` (thesis §4.3.1, §5.5.1).
//
// The simulated geometry is the analysed geometry: every part becomes a
// btConvexHullShape built from exactly ConvexPolyhedron::vertices(), with
// collision margin 0 (Bullet's default margin would round every edge by 4 cm
// and inflate the shape). Bullet wants a body frame at the centre of mass with
// principal inertia axes; unpile's centre of mass is the volume centroid
// (docs/format.md), so each object O gets a body frame B (X_OB) and its parts are
// children of a btCompoundShape at X_BP = X_BO X_OP. Boxes, cylinders and
// barrels are centred and symmetric, so for them B = O and the hull is used
// directly. The inertia tensor is the exact one of the polyhedra (uniform
// density), not Bullet's bounding-box approximation.
//
// Contacts: with margin 0 Bullet's GJK alone gives one contact point per pair,
// which lets boxes rock on their faces. The hulls carry polyhedral features
// (initializePolyhedralFeatures), so every convex pair is clipped face against
// face into a full contact manifold. The clipping needs a contact normal; by
// default (kUnpileSat) it is the exact one of unpile's SAT (geometry/sat.hpp),
// a few microseconds per pair. Bullet's alternatives: GJK/EPA (approximate
// normals that make resting cylinders and barrels jitter) and its own SAT
// (exact but ~100 times slower on 36-gons). A contact uses the smaller friction
// of its two bodies (docs/format.md); Bullet's default would multiply them.
//
// Determinism and reuse: the same calls give the same bytes. reset() empties
// the world, resets the broad phase's pool (tree, proxy ids), the solver (its
// random seed) and thereby every contact manifold and overlapping pair, then
// adds fresh bodies in object order; overlapping pairs are processed in the
// order of their proxy ids (m_deterministicOverlappingPairs). A run after
// reset() is bit-identical to the same run in a newly built world
// (tests/simulation/physics_world_test.cpp). The collision shapes, the costly
// part to build, are kept. One PhysicsWorld must not be used from two threads
// at once; separate worlds may run in parallel.
#include <unpile/scene/scene.hpp>

#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace unpile {

enum class ContactNormal {
  kUnpileSat,  // "sat": unpile's exact SAT (default)
  kGjkEpa,     // "gjk-epa": Bullet's GJK/EPA
  kBulletSat,  // "bullet-sat": Bullet's SAT (m_enableSatConvex), exact but slow on 36-gons
};
std::string toString(ContactNormal normal);
ContactNormal contactNormalFromString(const std::string& name);  // throws std::invalid_argument

struct PhysicsOptions {
  double time_step = 1.0 / 240.0;  // s, fixed
  int solver_iterations = 30;      // sequential-impulse iterations per step
  double gravity = 9.81;           // m/s^2, along -z
  ContactNormal contact_normal = ContactNormal::kUnpileSat;
  double linear_damping = 0.0;     // Bullet damping fractions per second (0: none)
  double angular_damping = 0.0;
};

// True physical properties of a movable object (static objects use `friction` only).
struct BodyMaterial {
  double mass = 1.0;      // kg
  double friction = 0.5;  // Coulomb coefficient
};

// The material the oracle assumes for an object of the scene: the mean of its
// mass bounds (the single value when the scene states one), and its friction.
BodyMaterial nominalMaterial(const SceneObject& object);

// "At rest": every movable body slower than these for `hold_time` in a row.
struct RestThresholds {
  double linear_speed = 0.01;      // m/s, of the centre of mass
  double angular_speed_deg = 3.0;  // deg/s
  double hold_time = 0.5;          // s
};

// Mass properties of a shape under uniform density, in the object frame.
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia_per_kg = Mat3::Zero();  // about the centroid, for a mass of 1 kg
};
MassProperties massProperties(const Shape& shape);

class PhysicsWorld {
 public:
  // Bodies for every object of the scene; materials[i] for object i (static
  // objects take only the friction). Nothing is in the world until reset().
  PhysicsWorld(const Scene& scene, const std::vector<BodyMaterial>& materials, const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Starts over as if newly built: the objects with present[i] (empty: all) at
  // poses X_WO[i] (empty: the scene's), at rest, time zero.
  void reset(const std::vector<char>& present = {}, const std::vector<Isometry3>& X_WO = {});
  // Adds object i (absent so far) at rest at X_WO, or takes it out.
  void add(int i, const Isometry3& X_WO);
  void remove(int i);
  bool isPresent(int i) const;

  void step(int steps = 1);
  double time() const;  // s since reset()
  long stepCount() const;

  int objectCount() const;
  Isometry3 pose(int i) const;            // X_WO of object i
  Vec3 linearVelocity(int i) const;       // of its centre of mass, m/s
  Vec3 angularVelocity(int i) const;      // rad/s
  // Largest speeds over the present movable bodies (0 when there are none).
  double maxLinearSpeed() const;
  double maxAngularSpeed() const;  // rad/s

  const PhysicsOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Tracks how long the movable bodies of a world have been at rest.
class RestMonitor {
 public:
  explicit RestMonitor(const RestThresholds& thresholds = {}) : thresholds_(thresholds) {}
  // Call after every step.
  void update(const PhysicsWorld& world);
  void restart() { quiet_ = 0.0; }
  bool atRest() const { return quiet_ >= thresholds_.hold_time - 1e-12; }
  double quietTime() const { return quiet_; }

 private:
  RestThresholds thresholds_;
  double quiet_ = 0.0;
};

// At rest when, over the last `hold_time`, no present body's origin (its
// centroid, for the shapes unpile generates) moved more than linear_speed * hold_time and none turned more than
// angular_speed_deg * hold_time (5 mm and 1.5 deg with the defaults). Measured as
// displacement over the window, so contact jitter, speeds that cross the
// thresholds for single steps, does not count as motion; a slow creep does.
class WindowRestMonitor {
 public:
  explicit WindowRestMonitor(const RestThresholds& thresholds = {}) : thresholds_(thresholds) {}
  // Call after every step; poses are sampled every 0.05 s.
  void update(const PhysicsWorld& world);
  bool atRest() const { return at_rest_; }

 private:
  struct Snapshot {
    double time = 0.0;
    std::vector<Isometry3> poses;  // per object; present ones only are compared
    std::vector<char> present;
  };
  RestThresholds thresholds_;
  std::deque<Snapshot> window_;
  double next_sample_ = 0.0;
  bool at_rest_ = false;
};

}  // namespace unpile
