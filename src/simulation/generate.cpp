#include <unpile/simulation/generate.hpp>

#include <unpile/core/random.hpp>
#include <unpile/io/limits.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/scene/overlaps.hpp>

#include <LinearMath/btScalar.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace unpile {

std::string toString(PileBase base) {
  switch (base) {
    case PileBase::kIso20: return "iso20";
    case PileBase::kFloor: return "floor";
    case PileBase::kPallet: return "pallet";
  }
  return "iso20";
}

PileBase pileBaseFromString(const std::string& name) {
  for (PileBase b : {PileBase::kIso20, PileBase::kFloor, PileBase::kPallet})
    if (toString(b) == name) return b;
  throw std::invalid_argument("unknown container '" + name + "' (iso20, floor, pallet)");
}

namespace {

// Static surroundings that are not the iso20 preset (m).
constexpr double kSlabThickness = 0.1;
constexpr double kFloorSide = 20.0;            // the open floor of --container floor and pallet
constexpr double kGroundMargin = 6.0;          // ground reaches this far around the container
constexpr double kLostDepth = 1.0;             // below the lowest support: fell off the world
constexpr double kDropAreaCoverage = 0.5;      // floor: drop area = this fraction of the objects' footprints
constexpr double kMinFloorDropSide = 1.0;      // m
constexpr int kProgressSteps = 24;             // report progress every this many steps

void check(bool ok, const std::string& option, const std::string& problem) {
  if (!ok) throw std::invalid_argument(option + ": " + problem);
}

void checkInterval(const Interval& i, const std::string& option, bool positive) {
  check(std::isfinite(i.min) && std::isfinite(i.max), option, "not a finite number");
  check(i.min <= i.max, option, "min exceeds max");
  if (positive) check(i.min > 0.0, option, "must be positive");
  else check(i.min >= 0.0, option, "must not be negative");
}

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json interval(const Interval& i) { return {i.min, i.max}; }
nlohmann::json thresholds(const RestThresholds& r) {
  return {{"linear_speed", r.linear_speed}, {"angular_speed_deg", r.angular_speed_deg}, {"hold_time", r.hold_time}};
}

nlohmann::json poseJson(const Isometry3& X) {
  Quat q(X.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return {{"position", vec(X.translation())}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

SceneObject staticBox(const std::string& id, const Vec3& min, const Vec3& max, double friction) {
  SceneObject o;
  o.id = id;
  o.shape = Shape(ConvexPolyhedron::box(max - min));
  o.X_WO.translation() = 0.5 * (min + max);
  o.is_static = true;
  o.friction = friction;
  return o;
}

nlohmann::json staticBoxJson(const SceneObject& o) {
  const Vec3 size = 2.0 * *o.shape.parts()[0].hull.boxHalfExtents();
  return {{"id", o.id}, {"static", true}, {"shape", {{"type", "box"}, {"size", vec(size)}}},
          {"pose", {{"position", vec(o.X_WO.translation())}}}, {"friction", o.friction}};
}

struct Drawn {
  std::string id;
  PileKind kind = PileKind::kBox;
  nlohmann::json shape_json;
  Shape shape;
  Quat drop_orientation = Quat::Identity();
  bool flat = false;  // drop_orientation was changed to lie flat (layFlat)
  BodyMaterial material;
};

// Step 1: every draw, object by object, so that a pile's first k objects do not
// depend on how many follow.
std::vector<Drawn> drawObjects(const GenerateOptions& o) {
  Random rng(o.seed);
  const int n = o.objects;
  std::vector<PileKind> kinds(n, o.kind);
  if (o.kind == PileKind::kMix) {
    const PileKind cycle[3] = {PileKind::kBox, PileKind::kCylinder, PileKind::kBarrel};
    for (int i = 0; i < n; ++i) kinds[i] = cycle[i % 3];  // equal shares (+1 for the first kinds)
    for (int i = n - 1; i > 0; --i) std::swap(kinds[i], kinds[rng.index(i + 1)]);  // Fisher-Yates
  }
  int count[3] = {0, 0, 0};
  std::vector<Drawn> drawn(n);
  for (int i = 0; i < n; ++i) {
    Drawn& d = drawn[i];
    d.kind = kinds[i];
    switch (d.kind) {
      case PileKind::kBox: {
        // Drawn z, y, x: the order in which GCC evaluated the constructor's
        // arguments when the bundled piles were made, fixed here for every compiler.
        const double side_z = rng.uniform(o.box_side.min, o.box_side.max);
        const double side_y = rng.uniform(o.box_side.min, o.box_side.max);
        const double side_x = rng.uniform(o.box_side.min, o.box_side.max);
        const Vec3 size(side_x, side_y, side_z);
        d.id = "B" + std::to_string(++count[0]);
        d.shape_json = {{"type", "box"}, {"size", vec(size)}};
        d.shape = Shape(ConvexPolyhedron::box(size));
        break;
      }
      case PileKind::kCylinder: {
        const double r = rng.uniform(o.cylinder_radius.min, o.cylinder_radius.max);
        const double h = rng.uniform(o.cylinder_height.min, o.cylinder_height.max);
        d.id = "C" + std::to_string(++count[1]);
        d.shape_json = {{"type", "cylinder"}, {"radius", r}, {"height", h}, {"segments", o.segments}};
        d.shape = Shape(ConvexPolyhedron::cylinder(r, h, o.segments));
        break;
      }
      case PileKind::kBarrel:
      case PileKind::kMix: {
        const double r = rng.uniform(o.barrel_radius.min, o.barrel_radius.max);
        const double r_mid = r * rng.uniform(o.barrel_bulge.min, o.barrel_bulge.max);
        const double h = rng.uniform(o.barrel_height.min, o.barrel_height.max);
        d.id = "D" + std::to_string(++count[2]);
        d.shape_json = {{"type", "barrel"}, {"radius", r}, {"radius_mid", r_mid}, {"height", h}, {"segments", o.segments}};
        d.shape = Shape(ConvexPolyhedron::barrel(r, r_mid, h, o.segments));
        break;
      }
    }
    d.material.mass = rng.uniform(o.mass.min, o.mass.max);
    d.material.friction = rng.uniform(o.friction.min, o.friction.max);
    d.drop_orientation = o.upright ? Quat(Eigen::AngleAxisd(2.0 * std::numbers::pi * rng.uniform(), Vec3::UnitZ()))
                                   : rng.rotation();
  }
  return drawn;
}

struct DropArea {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // rows fill from x1 (the back) towards x0
  double base_z = 0.0;                     // top of the surface under the area
  double ceiling = std::numeric_limits<double>::infinity();
};

class Generator {
 public:
  explicit Generator(const GenerateOptions& o) : o_(o), placement_(splitmix64(o.seed)) {}

  GeneratedPile run() {
    drawn_ = drawObjects(o_);
    buildStatics();
    Scene world_scene;
    world_scene.objects = statics_;
    std::vector<BodyMaterial> materials;
    for (const SceneObject& s : statics_) materials.push_back({0.0, s.friction});
    first_movable_ = static_cast<int>(statics_.size());
    for (const Drawn& d : drawn_) {
      SceneObject m;
      m.id = d.id;
      m.shape = d.shape;
      world_scene.objects.push_back(m);
      materials.push_back(d.material);
    }
    const int n = static_cast<int>(world_scene.objects.size());
    world_ = std::make_unique<PhysicsWorld>(world_scene, materials, o_.physics);
    std::vector<char> present(n, 0);
    for (int i = 0; i < first_movable_; ++i) present[i] = 1;
    world_->reset(present);
    lost_.assign(drawn_.size(), false);
    area_ = dropArea();

    std::vector<int> queue(drawn_.size());
    for (size_t i = 0; i < queue.size(); ++i) queue[i] = static_cast<int>(i);
    bool waited = false;
    while (!queue.empty()) {
      const std::vector<int> batch = dropBatch(queue);
      if (batch.empty()) {
        bool flattened = false;
        for (int object : queue) {
          flattened = flattened || !drawn_[object].flat;
          layFlat(object);
        }
        if (flattened) continue;
        if (waited) throw std::runtime_error("the pile does not fit: " + std::to_string(dropped_) + " of " +
                                             std::to_string(o_.objects) + " objects dropped below the ceiling");
        waited = true;
        simulate(RestMonitor(o_.batch_rest), o_.batch_time);
        continue;
      }
      waited = false;
      ++stats_.batches;
      simulate(RestMonitor(o_.batch_rest), o_.batch_time);
    }
    if (door_ >= 0) world_->remove(door_);
    stats_.settled = simulate(WindowRestMonitor(o_.rest), o_.settle_time);
    return finish();
  }

 private:
  void buildStatics() {
    const double f = o_.base_friction, t = kSlabThickness;
    if (o_.base == PileBase::kIso20) {
      statics_ = iso20Container(Vec3::Zero(), f);
      const double L = Iso20::kLength, W = 0.5 * Iso20::kWidth, T = Iso20::kWallThickness;
      // The thesis' ground plane, under the container floor, for what falls out of the door.
      statics_.push_back(staticBox("ground", {-kGroundMargin, -W - T - kGroundMargin, -T - t},
                                   {L + T + kGroundMargin, W + T + kGroundMargin, -T}, f));
      written_statics_ = {static_cast<int>(statics_.size()) - 1};
      door_ = static_cast<int>(statics_.size());
      statics_.push_back(staticBox("door", {-T, -W, 0.0}, {0.0, W, Iso20::kHeight}, f));
      lowest_support_ = -T;
    } else {
      const double h = 0.5 * kFloorSide;
      statics_.push_back(staticBox("floor", {-h, -h, -t}, {h, h, 0.0}, f));
      written_statics_ = {0};
      if (o_.base == PileBase::kPallet) {
        const double pl = 0.5 * EuroPallet::kLength, pw = 0.5 * EuroPallet::kWidth;
        statics_.push_back(staticBox("pallet", {-pl, -pw, 0.0}, {pl, pw, EuroPallet::kHeight}, f));
        written_statics_.push_back(1);
      }
      lowest_support_ = 0.0;
    }
  }

  DropArea dropArea() const {
    DropArea a;
    const double g = o_.drop_gap;
    switch (o_.base) {
      case PileBase::kIso20:
        a = {o_.door_margin, Iso20::kLength - g, -0.5 * Iso20::kWidth + g, 0.5 * Iso20::kWidth - g, 0.0,
             Iso20::kHeight - g};
        break;
      case PileBase::kPallet:
        a = {-0.5 * EuroPallet::kLength, 0.5 * EuroPallet::kLength, -0.5 * EuroPallet::kWidth,
             0.5 * EuroPallet::kWidth, EuroPallet::kHeight};
        break;
      case PileBase::kFloor: {
        double footprint = 0.0, largest = 0.0;
        for (const Drawn& d : drawn_) {
          const Aabb b = d.shape.aabb(Isometry3(d.drop_orientation));
          const Vec3 e = b.max - b.min;
          footprint += (e.x() + g) * (e.y() + g);
          largest = std::max({largest, e.x(), e.y()});
        }
        const double side = std::max({kMinFloorDropSide, largest + 2 * g, std::sqrt(kDropAreaCoverage * footprint)});
        a = {-0.5 * side, 0.5 * side, -0.5 * side, 0.5 * side, 0.0};
        break;
      }
    }
    return a;
  }

  // Step 2: rows of bounding boxes over the drop area, each just above the pile
  // under it. Objects that would reach the ceiling wait for a later batch.
  std::vector<int> dropBatch(std::vector<int>& queue) {
    struct Slot {
      int object;
      Aabb local;  // bounding box at the drop orientation, about the object origin
      double y_min = 0, x_max = 0;
    };
    struct Row {
      std::vector<Slot> slots;
      double x_max = 0, depth = 0, y_end = 0;
    };
    const DropArea& a = area_;
    const double g = o_.drop_gap, area_x = a.x1 - a.x0, area_y = a.y1 - a.y0;
    std::vector<Row> rows(1);
    rows[0].x_max = a.x1;
    rows[0].y_end = a.y0;
    for (int object : queue) {
      const Drawn& d = drawn_[object];
      const Aabb local = d.shape.aabb(Isometry3(d.drop_orientation));
      const Vec3 e = local.max - local.min;
      Row* row = &rows.back();
      if (!row->slots.empty() && row->y_end + e.y() > a.y1) {
        const double next_x = row->x_max - row->depth - g;
        rows.push_back({});
        row = &rows.back();
        row->x_max = next_x;
        row->y_end = a.y0;
      }
      if (row->x_max - e.x() < a.x0 && (rows.size() > 1 || !row->slots.empty())) {
        if (row->slots.empty()) rows.pop_back();
        break;
      }
      Slot s{object, local};
      s.y_min = e.y() > area_y ? a.y0 + 0.5 * (area_y - e.y()) : row->y_end;
      s.x_max = e.x() > area_x ? a.x1 - 0.5 * (area_x - e.x()) : row->x_max;
      row->y_end = s.y_min + e.y() + g;
      row->depth = std::max(row->depth, e.x());
      row->slots.push_back(s);
    }

    // Present movable bodies' boxes: the pile a new object may land on.
    std::vector<Aabb> pile;
    for (size_t k = 0; k < drawn_.size(); ++k) {
      const int i = first_movable_ + static_cast<int>(k);
      if (world_->isPresent(i)) pile.push_back(drawn_[k].shape.aabb(world_->pose(i)));
    }
    std::vector<int> batch;
    for (Row& row : rows) {
      if (row.slots.empty()) continue;
      const double shift_y = placement_.uniform(0.0, std::max(0.0, a.y1 + g - row.y_end));
      for (Slot& s : row.slots) {
        const Vec3 e = s.local.max - s.local.min;
        const double shift_x = placement_.uniform(0.0, std::max(0.0, row.depth - e.x()));
        Aabb foot;
        foot.min = Vec3(s.x_max - shift_x - e.x(), s.y_min + shift_y, 0.0);
        foot.max = Vec3(s.x_max - shift_x, s.y_min + shift_y + e.y(), 0.0);
        double top = a.base_z;
        for (const Aabb& p : pile)
          if (p.min.x() < foot.max.x() + g && foot.min.x() < p.max.x() + g && p.min.y() < foot.max.y() + g &&
              foot.min.y() < p.max.y() + g)
            top = std::max(top, p.max.z());
        const double bottom = top + g;
        if (bottom + e.z() > a.ceiling) {
          layFlat(s.object);  // try again in a later batch with the smallest height
          continue;
        }
        Isometry3 X(drawn_[s.object].drop_orientation);
        X.translation() = Vec3(foot.min.x(), foot.min.y(), bottom) - s.local.min;
        world_->add(first_movable_ + s.object, X);
        batch.push_back(s.object);
      }
    }
    std::vector<int> rest;
    for (int object : queue)
      if (std::find(batch.begin(), batch.end(), object) == batch.end()) rest.push_back(object);
    queue = rest;
    dropped_ += static_cast<int>(batch.size());
    return batch;
  }

  // An object too tall for the space under the ceiling is dropped lying flat
  // from then on: the object axis that gives the least height made vertical,
  // with the yaw it was drawn with.
  void layFlat(int object) {
    Drawn& d = drawn_[object];
    if (d.flat) return;
    d.flat = true;
    const Mat3 R = d.drop_orientation.toRotationMatrix();
    const Quat yaw(Eigen::AngleAxisd(std::atan2(R(1, 0), R(0, 0)), Vec3::UnitZ()));
    const Quat align[3] = {Quat(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY())),
                           Quat(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitX())), Quat::Identity()};
    double best = std::numeric_limits<double>::infinity();
    for (const Quat& q : align) {
      const Aabb b = d.shape.aabb(Isometry3(yaw * q));
      if (b.max.z() - b.min.z() < best - 1e-12) {
        best = b.max.z() - b.min.z();
        d.drop_orientation = yaw * q;
      }
    }
  }

  // Steps the world until `monitor` says it is at rest or `limit` seconds pass;
  // true when at rest. Batches wait for low speeds (RestMonitor); the final
  // settling for no motion over the hold time (WindowRestMonitor), which contact
  // jitter does not defeat.
  template <typename Monitor>
  bool simulate(Monitor monitor, double limit) {
    const long max_steps = std::lround(limit / o_.physics.time_step);
    for (long k = 0; k < max_steps; ++k) {
      world_->step();
      monitor.update(*world_);
      if (k % kProgressSteps == 0) {
        removeLost();
        if (o_.progress) o_.progress(dropped_, o_.objects, world_->time());
      }
      if (monitor.atRest()) break;
    }
    removeLost();
    return monitor.atRest();
  }

  void removeLost() {
    for (size_t k = 0; k < drawn_.size(); ++k) {
      const int i = first_movable_ + static_cast<int>(k);
      if (!world_->isPresent(i)) continue;
      if ((world_->pose(i) * drawn_[k].shape.centroid()).z() < lowest_support_ - kLostDepth) {
        world_->remove(i);
        lost_[k] = true;
      }
    }
  }

  GeneratedPile finish() {
    GeneratedPile pile;
    nlohmann::json& j = pile.json;
    j = {{"up", {0, 0, 1}}, {"defaults", {{"friction", o_.base_friction}}}};
    if (o_.base == PileBase::kIso20) j["container"] = {{"type", "iso20"}, {"position", {0, 0, 0}}};
    j["objects"] = nlohmann::json::array();
    for (int s : written_statics_) j["objects"].push_back(staticBoxJson(statics_[s]));
    for (size_t k = 0; k < drawn_.size(); ++k) {
      const Drawn& d = drawn_[k];
      if (lost_[k]) {
        stats_.lost.push_back(d.id);
        continue;
      }
      j["objects"].push_back({{"id", d.id},
                              {"shape", d.shape_json},
                              {"pose", poseJson(world_->pose(first_movable_ + static_cast<int>(k)))},
                              {"mass", d.material.mass},
                              {"friction", d.material.friction}});
    }
    stats_.steps = world_->stepCount();
    stats_.simulated_time = world_->time();
    stats_.max_linear_speed = world_->maxLinearSpeed();
    stats_.max_angular_speed_deg = world_->maxAngularSpeed() * 180.0 / std::numbers::pi;

    pile.scene = parseScene(j, "generated pile").scene;
    for (const PairOverlap& p : findOverlaps(pile.scene)) {
      stats_.max_penetration = std::max(stats_.max_penetration, p.penetration.depth);
      ++stats_.penetrating_pairs;
    }
    nlohmann::json generation = generationParameters(o_);
    generation["settling"] = {{"settled", stats_.settled},
                              {"batches", stats_.batches},
                              {"steps", stats_.steps},
                              {"simulated_time", stats_.simulated_time},
                              {"max_linear_speed", stats_.max_linear_speed},
                              {"max_angular_speed_deg", stats_.max_angular_speed_deg},
                              {"max_penetration", stats_.max_penetration},
                              {"penetrating_pairs", stats_.penetrating_pairs},
                              {"lost", stats_.lost}};
    j["generation"] = generation;
    pile.stats = stats_;
    return pile;
  }

  const GenerateOptions& o_;
  Random placement_;
  std::vector<Drawn> drawn_;
  std::vector<SceneObject> statics_;
  std::vector<int> written_statics_;
  int door_ = -1;
  int first_movable_ = 0;
  double lowest_support_ = 0.0;
  DropArea area_;
  std::unique_ptr<PhysicsWorld> world_;
  std::vector<bool> lost_;
  int dropped_ = 0;
  SettlingStats stats_;
};

}  // namespace

void validate(const GenerateOptions& o) {
  check(o.objects >= 1 && o.objects <= kMaxPileObjects, "--objects",
        "must be between 1 and " + std::to_string(kMaxPileObjects));
  checkInterval(o.box_side, "--box-side", true);
  checkInterval(o.cylinder_radius, "--cylinder-radius", true);
  checkInterval(o.cylinder_height, "--cylinder-height", true);
  checkInterval(o.barrel_radius, "--barrel-radius", true);
  checkInterval(o.barrel_bulge, "--barrel-bulge", true);
  check(o.barrel_bulge.min >= 1.0, "--barrel-bulge", "must be at least 1 (widest at mid height)");
  checkInterval(o.barrel_height, "--barrel-height", true);
  check(o.segments >= 3 && o.segments <= kMaxSegments, "--segments",
        "must be between 3 and " + std::to_string(kMaxSegments));
  checkInterval(o.mass, "--mass", true);
  checkInterval(o.friction, "--friction", false);
  check(std::isfinite(o.base_friction) && o.base_friction >= 0.0, "--base-friction", "must not be negative");
  check(o.physics.time_step > 0.0 && o.physics.time_step <= 0.1, "--time-step", "must be in (0, 0.1] s");
  check(o.physics.solver_iterations >= 1, "--solver-iterations", "must be positive");
  check(o.drop_gap >= 0.0 && o.door_margin >= 0.0, "--drop-gap", "must not be negative");
  check(o.batch_time > 0.0 && o.settle_time > 0.0, "--settle-time", "must be positive");
  check(o.rest.hold_time >= 0.0 && o.rest.linear_speed > 0.0 && o.rest.angular_speed_deg > 0.0, "--rest-*",
        "thresholds must be positive");
}

nlohmann::json generationParameters(const GenerateOptions& o) {
  nlohmann::json dims = nlohmann::json::object();
  const bool mix = o.kind == PileKind::kMix;
  if (mix || o.kind == PileKind::kBox) dims["box_side"] = interval(o.box_side);
  if (mix || o.kind == PileKind::kCylinder) {
    dims["cylinder_radius"] = interval(o.cylinder_radius);
    dims["cylinder_height"] = interval(o.cylinder_height);
  }
  if (mix || o.kind == PileKind::kBarrel) {
    dims["barrel_radius"] = interval(o.barrel_radius);
    dims["barrel_bulge"] = interval(o.barrel_bulge);
    dims["barrel_height"] = interval(o.barrel_height);
  }
  if (o.kind != PileKind::kBox) dims["segments"] = o.segments;
  const int version = btGetVersion();
  return {{"kind", toString(o.kind)},
          {"objects", o.objects},
          {"seed", o.seed},
          {"container", toString(o.base)},
          {"orientation", o.upright ? "upright" : "random"},
          {"dimensions", dims},
          {"mass", interval(o.mass)},
          {"friction", interval(o.friction)},
          {"base_friction", o.base_friction},
          {"physics",
           {{"engine", "Bullet " + std::to_string(version / 100) + "." + std::to_string(version % 100) + " (double)"},
            {"time_step", o.physics.time_step},
            {"solver_iterations", o.physics.solver_iterations},
            {"contact_normal", toString(o.physics.contact_normal)},
            {"margin", 0.0},
            {"gravity", o.physics.gravity},
            {"linear_damping", o.physics.linear_damping},
            {"angular_damping", o.physics.angular_damping},
            {"friction_combination", "min"}}},
          {"rest", thresholds(o.rest)},
          {"batch_rest", thresholds(o.batch_rest)},
          {"drop_gap", o.drop_gap},
          {"door_margin", o.door_margin},
          {"batch_time", o.batch_time},
          {"settle_time", o.settle_time}};
}

GeneratedPile generatePile(const GenerateOptions& options) {
  validate(options);
  return Generator(options).run();
}

}  // namespace unpile
