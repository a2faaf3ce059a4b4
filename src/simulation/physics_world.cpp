#include <unpile/simulation/physics_world.hpp>

#include <unpile/geometry/sat.hpp>

#include <Eigen/Eigenvalues>
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace unpile {
namespace {

static_assert(sizeof(btScalar) == sizeof(double), "unpile needs Bullet's double-precision build (bullet-float64)");

// Body frames closer than this to the object frame are taken to be it (m; and the
// relative size of off-diagonal inertia): centred symmetric shapes such as boxes,
// cylinders and barrels then use their hull directly, without a compound.
constexpr double kFrameTolerance = 1e-12;
constexpr double kInertiaOffDiagonalTolerance = 1e-9;

btVector3 toBullet(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 fromBullet(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform toBullet(const Isometry3& X) {
  const Mat3 R = X.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, toBullet(X.translation()));
}

Isometry3 fromBullet(const btTransform& T) {
  Isometry3 X = Isometry3::Identity();
  const btMatrix3x3& B = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = B[r][c];
  X.translation() = fromBullet(T.getOrigin());
  return X;
}

// docs/format.md: a contact uses the smaller of its two objects' friction values.
btScalar minimumFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::min(a->getFriction(), b->getFriction());
}
btScalar noRestitution(const btCollisionObject*, const btCollisionObject*) { return 0.0; }

// Bullet keeps these callbacks in globals: every Bullet world of the process
// (unpile uses no others) combines this way once a PhysicsWorld was made.
void installCombiners() {
  static std::once_flag once;
  std::call_once(once, [] {
    gCalculateCombinedFrictionCallback = &minimumFriction;
    gCalculateCombinedRestitutionCallback = &noRestitution;
  });
}

// The contact normal from unpile's own SAT (geometry/sat.hpp): exact like
// Bullet's SAT, which costs (faces + edges_A x edges_B) x vertices per pair and
// step (two 36-gon barrels: ~660 000 operations), but hill-climbing and with
// early exits, so a few microseconds per pair. With the normal, Bullet clips the
// two hulls face against face into the manifold, as its own SAT path does
// (btConvexConvexAlgorithm with m_enableSatConvex). GJK/EPA normals between two
// 36-gons wobble from step to step and keep a resting pile jittering (measured
// in docs/evaluation.md); exact normals do not.
// Vertices of P (posed at X_WP) within kFeatureTolerance of its extreme along
// d: the feature that leads along d. Returns how many (the first two kept).
constexpr double kFeatureTolerance = 1e-5;  // m
int leadingFeature(const ConvexPolyhedron& P, const Isometry3& X_WP, const Vec3& d, Vec3 (&p_W)[2]) {
  const Vec3 d_P = X_WP.linear().transpose() * d;
  const Vec3List& v = P.vertices();
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& x : v) best = std::max(best, d_P.dot(x));
  int count = 0;
  for (const Vec3& x : v)
    if (d_P.dot(x) > best - kFeatureTolerance) {
      if (count < 2) p_W[count] = X_WP * x;
      ++count;
    }
  return count;
}

// Closest points of segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision Detection, 5.1.9).
std::pair<Vec3, Vec3> closestOnSegments(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-24 && e <= 1e-24) return {p1, p2};
  if (a <= 1e-24) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-24) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-24 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p1 + s * d1, p2 + t * d2};
}

class UnpileSatAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  UnpileSatAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a,
                     const btCollisionObjectWrapper* b)
      : btActivatingCollisionAlgorithm(ci, a, b), manifold_(ci.m_manifold) {}

  ~UnpileSatAlgorithm() override {
    if (own_manifold_ && manifold_) m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b, const btDispatcherInfo&,
                        btManifoldResult* out) override {
    if (!manifold_) {
      manifold_ = m_dispatcher->getNewManifold(a->getCollisionObject(), b->getCollisionObject());
      own_manifold_ = true;
    }
    out->setPersistentManifold(manifold_);
    const auto* shape_a = static_cast<const btConvexHullShape*>(a->getCollisionShape());
    const auto* shape_b = static_cast<const btConvexHullShape*>(b->getCollisionShape());
    const auto* A = static_cast<const ConvexPolyhedron*>(shape_a->getUserPointer());
    const auto* B = static_cast<const ConvexPolyhedron*>(shape_b->getUserPointer());
    const Isometry3 X_WA = fromBullet(a->getWorldTransform()), X_WB = fromBullet(b->getWorldTransform());
    const double threshold = manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold;
    // As Bullet's SAT path: new points only while the hulls overlap; the
    // persistent manifold keeps recent points while they stay within threshold.
    const Penetration p = penetration(*A, X_WA, *B, X_WB, SatMode::kEarlyExit);
    if (p.overlapping()) {
      vertices_b1_.resize(0);
      btPolyhedralContactClipping::clipHullAgainstHull(toBullet(p.normal), *shape_a->getConvexPolyhedron(),
                                                       *shape_b->getConvexPolyhedron(), a->getWorldTransform(),
                                                       b->getWorldTransform(), -1e30, threshold, vertices_b1_,
                                                       vertices_b2_, *out);
      // Two edges crossing: clipping one face against the other finds nothing
      // there, so the crossing point is added, as Bullet's SAT path does.
      Vec3 ea[2], eb[2];
      if (leadingFeature(*A, X_WA, -p.normal, ea) == 2 && leadingFeature(*B, X_WB, p.normal, eb) == 2) {
        const Vec3 on_b = closestOnSegments(ea[0], ea[1], eb[0], eb[1]).second;
        out->addContactPoint(toBullet(p.normal), toBullet(on_b), -p.depth);
      }
    }
    if (own_manifold_) out->refreshContactPoints();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1.0;  // no continuous collision detection: objects are thick, steps short
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_ && own_manifold_) manifolds.push_back(manifold_);
  }

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* a,
                                                   const btCollisionObjectWrapper* b) override {
      void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(UnpileSatAlgorithm));
      return new (mem) UnpileSatAlgorithm(ci, a, b);
    }
  };

 private:
  btPersistentManifold* manifold_ = nullptr;
  bool own_manifold_ = false;
  btVertexArray vertices_b1_, vertices_b2_;
};
// The dispatcher's pool holds algorithms up to the size of Bullet's largest.
static_assert(sizeof(UnpileSatAlgorithm) <= sizeof(btConvexConvexAlgorithm));

// The hull's polyhedron is reached through the shape's user pointer (UnpileSatAlgorithm).
std::unique_ptr<btConvexHullShape> hullShape(const ConvexPolyhedron& hull) {
  auto shape = std::make_unique<btConvexHullShape>();
  shape->setUserPointer(const_cast<ConvexPolyhedron*>(&hull));
  for (const Vec3& v : hull.vertices()) shape->addPoint(toBullet(v), false);
  shape->recalcLocalAabb();
  shape->setMargin(0.0);
  // Bullet's polyhedral features are unpile's faces, not what
  // initializePolyhedralFeatures() would rebuild: it leaves many of a barrel's
  // planar quads as two triangles, and clipping a face against half of another
  // finds a sliver of the real contact (measured: 2 points instead of 7, and
  // piles that sink 1 cm into each other).
  btConvexPolyhedron features;
  for (const Vec3& v : hull.vertices()) features.m_vertices.push_back(toBullet(v));
  for (const Face& f : hull.faces()) {
    btFace face;
    for (int k : f.vertices) face.m_indices.push_back(k);
    face.m_plane[0] = f.normal.x();
    face.m_plane[1] = f.normal.y();
    face.m_plane[2] = f.normal.z();
    face.m_plane[3] = -f.offset;
    features.m_faces.push_back(face);
  }
  for (const Vec3& e : hull.edgeDirections()) features.m_uniqueEdges.push_back(toBullet(e));
  features.initialize2();  // centre, extents and inner radius (Bullet's early-outs)
  shape->setPolyhedralFeatures(features);
  return shape;
}

}  // namespace

std::string toString(ContactNormal normal) {
  switch (normal) {
    case ContactNormal::kUnpileSat: return "sat";
    case ContactNormal::kGjkEpa: return "gjk-epa";
    case ContactNormal::kBulletSat: return "bullet-sat";
  }
  return "sat";
}

ContactNormal contactNormalFromString(const std::string& name) {
  for (ContactNormal n : {ContactNormal::kUnpileSat, ContactNormal::kGjkEpa, ContactNormal::kBulletSat})
    if (toString(n) == name) return n;
  throw std::invalid_argument("unknown contact normal '" + name + "' (sat, gjk-epa, bullet-sat)");
}

BodyMaterial nominalMaterial(const SceneObject& object) {
  return {0.5 * (object.mass_min + object.mass_max), object.friction};
}

MassProperties massProperties(const Shape& shape) {
  MassProperties m;
  const Vec3 ref = shape.centroid();
  Mat3 C = Mat3::Zero();  // covariance integral of x x^T dV about ref
  Vec3 first = Vec3::Zero();
  for (const ShapePart& part : shape.parts()) {
    const ConvexPolyhedron& hull = part.hull;
    Vec3List v(hull.vertices().size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = part.X_OP * hull.vertices()[i] - ref;
    for (const Face& f : hull.faces()) {
      for (size_t k = 1; k + 1 < f.vertices.size(); ++k) {
        const Vec3& a = v[f.vertices[0]];
        const Vec3& b = v[f.vertices[k]];
        const Vec3& c = v[f.vertices[k + 1]];
        const double det = a.dot(b.cross(c));  // 6 x signed volume of the tetrahedron (ref, a, b, c)
        const Vec3 s = a + b + c;
        C += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
        m.volume += det / 6.0;
        first += det / 24.0 * s;
      }
    }
  }
  if (m.volume <= 0.0) throw std::invalid_argument("shape has no volume");
  const Vec3 d = first / m.volume;  // ~0: ref is the centroid
  m.centroid = ref + d;
  C -= m.volume * d * d.transpose();
  m.inertia_per_kg = (C.trace() * Mat3::Identity() - C) / m.volume;
  return m;
}

struct PhysicsWorld::Impl {
  struct Body {
    std::vector<std::unique_ptr<ConvexPolyhedron>> hulls;   // copies the shapes point to
    std::vector<std::unique_ptr<btCollisionShape>> shapes;  // the hulls, then the compound if any
    btCollisionShape* root = nullptr;
    Isometry3 X_OB = Isometry3::Identity();  // body (centre of mass, principal axes) in the object frame
    double mass = 0.0;                       // 0: static
    Vec3 inertia = Vec3::Zero();             // principal moments, kg m^2
    double friction = 0.5;
    std::unique_ptr<btRigidBody> rigid;      // while present
  };

  PhysicsOptions options;
  std::vector<Body> bodies;
  std::vector<Isometry3> scene_poses;  // X_WO as given by the scene
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  UnpileSatAlgorithm::CreateFunc hull_hull;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  long steps = 0;

  explicit Impl(const PhysicsOptions& o) : options(o) {
    if (options.contact_normal == ContactNormal::kUnpileSat)
      dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, &hull_hull);
    world.setGravity(btVector3(0, 0, -options.gravity));
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = options.solver_iterations;
    info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS;
    info.m_splitImpulse = 1;
    btDispatcherInfo& dispatch = world.getDispatchInfo();
    dispatch.m_enableSatConvex = options.contact_normal == ContactNormal::kBulletSat;
    dispatch.m_deterministicOverlappingPairs = true;
  }

  void removeAll() {
    for (int i = static_cast<int>(bodies.size()) - 1; i >= 0; --i) drop(i);
  }

  void drop(int i) {
    Body& b = bodies[i];
    if (!b.rigid) return;
    world.removeRigidBody(b.rigid.get());
    b.rigid.reset();
  }

  void insert(int i, const Isometry3& X_WO) {
    Body& b = bodies[i];
    if (b.rigid) throw std::logic_error("PhysicsWorld: object added twice");
    btRigidBody::btRigidBodyConstructionInfo ci(b.mass, nullptr, b.root, toBullet(b.inertia));
    ci.m_startWorldTransform = toBullet(X_WO * b.X_OB);
    ci.m_friction = b.friction;
    ci.m_restitution = 0.0;
    ci.m_rollingFriction = 0.0;
    ci.m_spinningFriction = 0.0;
    ci.m_linearDamping = options.linear_damping;
    ci.m_angularDamping = options.angular_damping;
    b.rigid = std::make_unique<btRigidBody>(ci);
    b.rigid->forceActivationState(DISABLE_DEACTIVATION);  // a body that slept would not notice its support vanish
    world.addRigidBody(b.rigid.get());
  }
};

PhysicsWorld::PhysicsWorld(const Scene& scene, const std::vector<BodyMaterial>& materials,
                           const PhysicsOptions& options)
    : impl_(std::make_unique<Impl>(options)) {
  installCombiners();
  if (materials.size() != scene.objects.size()) throw std::invalid_argument("PhysicsWorld: one material per object");
  if (!(options.time_step > 0.0) || options.solver_iterations < 1)
    throw std::invalid_argument("PhysicsWorld: time step and solver iterations must be positive");
  impl_->bodies.resize(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    Impl::Body& b = impl_->bodies[i];
    b.friction = materials[i].friction;
    if (!o.is_static) {
      if (!(materials[i].mass > 0.0)) throw std::invalid_argument("PhysicsWorld: mass of '" + o.id + "' not positive");
      const MassProperties mp = massProperties(o.shape);
      b.mass = materials[i].mass;
      const Mat3 I = b.mass * mp.inertia_per_kg;
      const double scale = I.diagonal().cwiseAbs().maxCoeff();
      const Mat3 off = I - Mat3(I.diagonal().asDiagonal());
      Mat3 R = Mat3::Identity();
      if (off.cwiseAbs().maxCoeff() > kInertiaOffDiagonalTolerance * scale) {
        Eigen::SelfAdjointEigenSolver<Mat3> eigen(I);
        R = eigen.eigenvectors();
        if (R.determinant() < 0.0) R.col(2) = -R.col(2);
        b.inertia = eigen.eigenvalues();
      } else {
        b.inertia = I.diagonal();
      }
      b.X_OB.linear() = R;
      b.X_OB.translation() = mp.centroid.norm() > kFrameTolerance ? mp.centroid : Vec3::Zero();
    }
    const auto& parts = o.shape.parts();
    const bool direct = parts.size() == 1 && b.X_OB.matrix().isIdentity(0.0) && parts[0].X_OP.matrix().isIdentity(0.0);
    for (const ShapePart& part : parts) {
      b.hulls.push_back(std::make_unique<ConvexPolyhedron>(part.hull));
      b.shapes.push_back(hullShape(*b.hulls.back()));
    }
    if (direct) {
      b.root = b.shapes.front().get();
    } else {
      auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(parts.size()));
      const Isometry3 X_BO = b.X_OB.inverse();
      for (size_t k = 0; k < parts.size(); ++k)
        compound->addChildShape(toBullet(X_BO * parts[k].X_OP), b.shapes[k].get());
      compound->setMargin(0.0);
      b.root = compound.get();
      b.shapes.push_back(std::move(compound));
    }
  }
  for (const SceneObject& o : scene.objects) impl_->scene_poses.push_back(o.X_WO);
}

PhysicsWorld::~PhysicsWorld() {
  if (impl_) impl_->removeAll();
}

void PhysicsWorld::reset(const std::vector<char>& present, const std::vector<Isometry3>& X_WO) {
  Impl& w = *impl_;
  const size_t n = w.bodies.size();
  if ((!present.empty() && present.size() != n) || (!X_WO.empty() && X_WO.size() != n))
    throw std::invalid_argument("PhysicsWorld::reset: one entry per object");
  w.removeAll();
  // With no proxies left the broad phase can forget its tree, stage counters and
  // proxy ids; the solver forgets its seed. Manifolds and pairs went with the bodies.
  w.broadphase.resetPool(&w.dispatcher);
  w.solver.reset();
  w.steps = 0;
  for (size_t i = 0; i < n; ++i)
    if (present.empty() || present[i]) w.insert(static_cast<int>(i), X_WO.empty() ? w.scene_poses[i] : X_WO[i]);
}

void PhysicsWorld::add(int i, const Isometry3& X_WO) { impl_->insert(i, X_WO); }
void PhysicsWorld::remove(int i) { impl_->drop(i); }
bool PhysicsWorld::isPresent(int i) const { return impl_->bodies.at(i).rigid != nullptr; }

void PhysicsWorld::step(int steps) {
  for (int k = 0; k < steps; ++k) {
    impl_->world.stepSimulation(impl_->options.time_step, 0);
    ++impl_->steps;
  }
}

double PhysicsWorld::time() const { return static_cast<double>(impl_->steps) * impl_->options.time_step; }
long PhysicsWorld::stepCount() const { return impl_->steps; }
int PhysicsWorld::objectCount() const { return static_cast<int>(impl_->bodies.size()); }
const PhysicsOptions& PhysicsWorld::options() const { return impl_->options; }

Isometry3 PhysicsWorld::pose(int i) const {
  const Impl::Body& b = impl_->bodies.at(i);
  if (!b.rigid) throw std::logic_error("PhysicsWorld::pose: object not in the world");
  Isometry3 X = fromBullet(b.rigid->getCenterOfMassTransform()) * b.X_OB.inverse();
  return X;
}

Vec3 PhysicsWorld::linearVelocity(int i) const {
  const Impl::Body& b = impl_->bodies.at(i);
  return b.rigid ? fromBullet(b.rigid->getLinearVelocity()) : Vec3::Zero();
}

Vec3 PhysicsWorld::angularVelocity(int i) const {
  const Impl::Body& b = impl_->bodies.at(i);
  return b.rigid ? fromBullet(b.rigid->getAngularVelocity()) : Vec3::Zero();
}

double PhysicsWorld::maxLinearSpeed() const {
  double v = 0.0;
  for (const Impl::Body& b : impl_->bodies)
    if (b.rigid && b.mass > 0.0) v = std::max(v, static_cast<double>(b.rigid->getLinearVelocity().length()));
  return v;
}

double PhysicsWorld::maxAngularSpeed() const {
  double w = 0.0;
  for (const Impl::Body& b : impl_->bodies)
    if (b.rigid && b.mass > 0.0) w = std::max(w, static_cast<double>(b.rigid->getAngularVelocity().length()));
  return w;
}

void RestMonitor::update(const PhysicsWorld& world) {
  const bool quiet = world.maxLinearSpeed() < thresholds_.linear_speed &&
                     world.maxAngularSpeed() < thresholds_.angular_speed_deg * std::numbers::pi / 180.0;
  quiet_ = quiet ? quiet_ + world.options().time_step : 0.0;
}

void WindowRestMonitor::update(const PhysicsWorld& world) {
  constexpr double kSample = 0.05;  // s
  const double now = world.time();
  if (now + 1e-12 < next_sample_) return;
  next_sample_ = now + kSample;
  Snapshot snap{now, {}, {}};
  for (int i = 0; i < world.objectCount(); ++i) {
    snap.present.push_back(world.isPresent(i));
    snap.poses.push_back(snap.present.back() ? world.pose(i) : Isometry3::Identity());
  }
  // Keep the newest snapshot at or before the window's start, and all after it.
  while (window_.size() > 1 && window_[1].time <= now - thresholds_.hold_time + 1e-9) window_.pop_front();
  const double max_move = thresholds_.linear_speed * thresholds_.hold_time;
  const double max_turn = thresholds_.angular_speed_deg * std::numbers::pi / 180.0 * thresholds_.hold_time;
  at_rest_ = !window_.empty() && window_.front().time <= now - thresholds_.hold_time + 1e-9;
  for (const Snapshot& old : window_) {
    if (!at_rest_) break;
    for (size_t i = 0; i < snap.poses.size() && at_rest_; ++i) {
      if (!snap.present[i] || i >= old.present.size() || !old.present[i]) continue;
      const Eigen::AngleAxisd turn(old.poses[i].linear().transpose() * snap.poses[i].linear());
      at_rest_ = (snap.poses[i].translation() - old.poses[i].translation()).norm() <= max_move &&
                 std::abs(turn.angle()) <= max_turn;
    }
  }
  window_.push_back(std::move(snap));
}

}  // namespace unpile
