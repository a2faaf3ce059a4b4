#include <unpile/simulation/oracle.hpp>

#include <unpile/core/error.hpp>
#include <unpile/core/random.hpp>

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace unpile {
namespace {

// Poses of every object at the sampled instants of one run.
struct Trace {
  std::vector<Vec3List> com;             // [sample][object], centre of mass in the world
  std::vector<std::vector<Quat>> q;      // [sample][object], orientation
  std::vector<Isometry3> final_poses;
  double time = 0.0;
};

double angleDeg(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(a.dot(b)));
  return 2.0 * std::acos(d) * 180.0 / std::numbers::pi;
}

// The ids beside the indices (core/types.hpp), once the indices are final.
void nameObjects(const Scene& scene, OracleResult& result) {
  for (RemovalOutcome& r : result.removals) {
    r.removed_id = scene.objects[r.removed].id;
    r.moved_ids = scene.idsOf(r.moved);
  }
  result.control_moved_ids = scene.idsOf(result.control_moved);
}

class Runner {
 public:
  Runner(const Scene& scene, const OracleOptions& o) : scene_(scene), o_(o) {
    for (const SceneObject& obj : scene.objects) materials_.push_back(nominalMaterial(obj));
    const double dt = o.physics.time_step;
    sample_steps_ = std::max(1L, std::lround(o.sample_interval / dt));
    const double sample_dt = static_cast<double>(sample_steps_) * dt;
    samples_ = std::max(1L, static_cast<long>(std::ceil(o.duration / sample_dt - 1e-9)));
    min_samples_ = static_cast<long>(std::ceil(o.min_time / sample_dt - 1e-9));
  }

  // task -1: the control run; otherwise the object removed.
  Trace run(PhysicsWorld& world, int removed) const {
    const int n = static_cast<int>(scene_.objects.size());
    std::vector<char> present(n, 1);
    if (removed >= 0) present[removed] = 0;
    world.reset(present);
    Trace t;
    record(world, t, removed);
    RestMonitor monitor(o_.rest);
    for (long s = 1; s <= samples_; ++s) {
      if (o_.stop_requested && o_.stop_requested()) throw Interrupted();
      for (long k = 0; k < sample_steps_; ++k) {
        world.step();
        monitor.update(world);
      }
      record(world, t, removed);
      if (removed >= 0 && o_.early_exit && s >= min_samples_ && monitor.atRest()) break;
    }
    t.time = world.time();
    for (int i = 0; i < n; ++i) t.final_poses.push_back(i == removed ? scene_.objects[i].X_WO : world.pose(i));
    return t;
  }

 private:
  void record(const PhysicsWorld& world, Trace& t, int removed) const {
    const int n = static_cast<int>(scene_.objects.size());
    Vec3List com(n);
    std::vector<Quat> q(n);
    for (int i = 0; i < n; ++i) {
      const Isometry3 X = i == removed ? scene_.objects[i].X_WO : world.pose(i);
      com[i] = X * scene_.objects[i].shape.centroid();
      q[i] = Quat(X.linear());
    }
    t.com.push_back(std::move(com));
    t.q.push_back(std::move(q));
  }

 public:
  const Scene& scene_;
  const OracleOptions& o_;
  std::vector<BodyMaterial> materials_;
  long sample_steps_ = 1, samples_ = 1, min_samples_ = 0;
};

// One run of every removal (and the control) from the scene's poses.
OracleResult runOnce(const Scene& scene, const OracleOptions& o) {
  const Runner runner(scene, o);
  std::vector<int> tasks = {-1};
  if (o.removals.empty()) {
    for (size_t i = 0; i < scene.objects.size(); ++i)
      if (!scene.objects[i].is_static) tasks.push_back(static_cast<int>(i));
  } else {
    tasks.insert(tasks.end(), o.removals.begin(), o.removals.end());
  }

  std::vector<Trace> traces(tasks.size());
  std::mutex progress_mutex;
  int done = 0;
  // Each thread builds its world at its first task (and at every task without reuse).
  auto noWorldYet = [] { return std::unique_ptr<PhysicsWorld>(); };
  parallelFor(static_cast<int>(tasks.size()), o.threads, noWorldYet,
              [&](std::unique_ptr<PhysicsWorld>& world, int k) {
                if (!world || !o.reuse_world) world = std::make_unique<PhysicsWorld>(scene, runner.materials_, o.physics);
                traces[k] = runner.run(*world, tasks[k]);
                std::lock_guard<std::mutex> lock(progress_mutex);
                ++done;
                if (o.progress) o.progress(done, static_cast<int>(tasks.size()));
              });

  OracleResult result;
  const Trace& control = traces[0];
  const int n = static_cast<int>(scene.objects.size());
  for (int i = 0; i < n; ++i) {
    if (scene.objects[i].is_static) continue;
    const double dp = (control.com.back()[i] - control.com.front()[i]).norm();
    const double da = angleDeg(control.q.back()[i], control.q.front()[i]);
    result.control_max_translation = std::max(result.control_max_translation, dp);
    result.control_max_rotation_deg = std::max(result.control_max_rotation_deg, da);
    if (dp > o.translation_threshold || da > o.rotation_threshold_deg) result.control_moved.push_back(i);
  }
  result.control_final_poses = control.final_poses;

  for (size_t k = 1; k < tasks.size(); ++k) {
    const Trace& t = traces[k];
    RemovalOutcome r;
    r.removed = tasks[k];
    r.simulated_time = t.time;
    r.final_poses = t.final_poses;
    r.translation.assign(n, 0.0);
    r.rotation_deg.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
      if (scene.objects[i].is_static || i == r.removed) continue;
      double dp = 0.0, da = 0.0;
      for (size_t s = 0; s < t.com.size(); ++s) {
        dp = std::max(dp, (t.com[s][i] - control.com[s][i]).norm());
        da = std::max(da, angleDeg(t.q[s][i], control.q[s][i]));
      }
      r.translation[i] = dp;
      r.rotation_deg[i] = da;
      r.max_translation = std::max(r.max_translation, dp);
      r.max_rotation_deg = std::max(r.max_rotation_deg, da);
      if (dp > o.translation_threshold || da > o.rotation_threshold_deg) r.moved.push_back(i);
    }
    result.removals.push_back(std::move(r));
  }
  nameObjects(scene, result);
  return result;
}

// The scene with every movable object moved and turned by up to `size` (m, rad).
Scene perturbed(const Scene& scene, double size, std::uint64_t seed) {
  Scene s = scene;
  Random random(splitmix64(seed));
  for (SceneObject& o : s.objects) {
    if (o.is_static) continue;
    Vec3 shift, axis;
    for (int k = 0; k < 3; ++k) shift[k] = random.uniform(-size, size);
    for (int k = 0; k < 3; ++k) axis[k] = random.uniform(-1.0, 1.0);
    const double angle = random.uniform(-size, size);
    const Vec3 centre = o.X_WO * o.shape.centroid();  // turn about the centre of mass
    o.X_WO.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * o.X_WO.linear();
    o.X_WO.translation() += centre - o.X_WO * o.shape.centroid() + shift;
  }
  return s;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Objects listed in most of `lists` (each sorted).
std::vector<int> majority(const std::vector<const std::vector<int>*>& lists, int n) {
  std::vector<int> votes(n, 0), chosen;
  for (const std::vector<int>* list : lists)
    for (int i : *list) ++votes[i];
  for (int i = 0; i < n; ++i)
    if (2 * votes[i] > static_cast<int>(lists.size())) chosen.push_back(i);
  return chosen;
}

}  // namespace

OracleResult runOracle(const Scene& scene, const OracleOptions& o) {
  if (!(o.duration > 0.0) || !(o.sample_interval > 0.0) || !(o.translation_threshold > 0.0) ||
      !(o.rotation_threshold_deg > 0.0) || o.min_time < 0.0 || o.runs < 1 || !(o.perturbation >= 0.0))
    throw std::invalid_argument("oracle: duration, sample interval, thresholds and runs must be positive");
  for (int i : o.removals)
    if (i < 0 || i >= static_cast<int>(scene.objects.size()) || scene.objects[i].is_static)
      throw std::invalid_argument("oracle: removal " + std::to_string(i) + " is not a movable object");
  if (o.runs == 1) return runOnce(scene, o);
  std::vector<OracleResult> runs;
  for (int r = 0; r < o.runs; ++r) {
    OracleOptions one = o;  // progress over all the runs, not restarting with each
    if (o.progress)
      one.progress = [&o, r](int done, int total) { o.progress(r * total + done, o.runs * total); };
    runs.push_back(runOnce(r == 0 ? scene : perturbed(scene, o.perturbation, r), one));
  }
  const int n = static_cast<int>(scene.objects.size());
  OracleResult result = runs[0];  // final poses and simulated times of the unperturbed run
  std::vector<const std::vector<int>*> control;
  std::vector<double> control_t, control_q;
  for (const OracleResult& run : runs) {
    control.push_back(&run.control_moved);
    control_t.push_back(run.control_max_translation);
    control_q.push_back(run.control_max_rotation_deg);
  }
  result.control_moved = majority(control, n);
  result.control_max_translation = median(control_t);
  result.control_max_rotation_deg = median(control_q);
  for (size_t k = 0; k < result.removals.size(); ++k) {
    RemovalOutcome& r = result.removals[k];
    std::vector<const std::vector<int>*> moved;
    for (const OracleResult& run : runs) moved.push_back(&run.removals[k].moved);
    r.moved = majority(moved, n);
    r.max_translation = r.max_rotation_deg = 0.0;
    for (int i = 0; i < n; ++i) {
      std::vector<double> t, q;
      for (const OracleResult& run : runs) {
        t.push_back(run.removals[k].translation[i]);
        q.push_back(run.removals[k].rotation_deg[i]);
      }
      r.translation[i] = median(t);
      r.rotation_deg[i] = median(q);
      r.max_translation = std::max(r.max_translation, r.translation[i]);
      r.max_rotation_deg = std::max(r.max_rotation_deg, r.rotation_deg[i]);
    }
  }
  nameObjects(scene, result);
  return result;
}

nlohmann::json oracleJson(const Scene& scene, const OracleResult& result, const OracleOptions& o) {
  nlohmann::json removals = nlohmann::json::array();
  for (const RemovalOutcome& r : result.removals) {
    nlohmann::json displaced = nlohmann::json::array();
    for (size_t i = 0; i < r.translation.size(); ++i)
      if (r.translation[i] > 0.5 * o.translation_threshold || r.rotation_deg[i] > 0.5 * o.rotation_threshold_deg)
        displaced.push_back(
            {{"id", scene.objects[i].id}, {"translation", r.translation[i]}, {"rotation_deg", r.rotation_deg[i]}});
    removals.push_back({{"removed", r.removed_id},
                        {"moved", r.moved_ids},
                        {"max_translation", r.max_translation},
                        {"max_rotation_deg", r.max_rotation_deg},
                        {"simulated_time", r.simulated_time},
                        {"displaced", displaced}});
  }
  return {{"removals", removals},
          {"control",
           {{"moved", result.control_moved_ids},
            {"max_translation", result.control_max_translation},
            {"max_rotation_deg", result.control_max_rotation_deg}}},
          {"oracle",
           {{"duration", o.duration},
            {"translation_threshold", o.translation_threshold},
            {"rotation_threshold_deg", o.rotation_threshold_deg},
            {"runs", o.runs},
            {"perturbation", o.perturbation},
            {"sample_interval", o.sample_interval},
            {"early_exit", o.early_exit},
            {"min_time", o.min_time},
            {"rest",
             {{"linear_speed", o.rest.linear_speed},
              {"angular_speed_deg", o.rest.angular_speed_deg},
              {"hold_time", o.rest.hold_time}}},
            {"time_step", o.physics.time_step},
            {"solver_iterations", o.physics.solver_iterations},
            {"contact_normal", toString(o.physics.contact_normal)},
            {"materials", "mass: mean of the scene's [min, max] (its single value when given); friction as given"}}}};
}

OracleResult oracleFromJson(const Scene& scene, const nlohmann::json& report, const OracleOptions& options) {
  auto index = [&](const nlohmann::json& id) {
    const auto i = scene.find(id.get<std::string>());
    if (!i) throw std::invalid_argument("object " + id.get<std::string>() + " is not in the scene");
    return *i;
  };
  auto indices = [&](const nlohmann::json& ids) {
    std::vector<int> list;
    for (const nlohmann::json& id : ids) list.push_back(index(id));
    std::sort(list.begin(), list.end());
    return list;
  };
  try {
    const nlohmann::json& o = report.at("oracle");
    if (o.at("translation_threshold").get<double>() != options.translation_threshold ||
        o.at("rotation_threshold_deg").get<double>() != options.rotation_threshold_deg)
      throw std::invalid_argument("the report was made with other movement thresholds");
    if (o.value("runs", 1) != options.runs)
      throw std::invalid_argument("the report was made with " + std::to_string(o.value("runs", 1)) + " runs, not " +
                                  std::to_string(options.runs));
    OracleResult result;
    const size_t n = scene.objects.size();
    for (const nlohmann::json& r : report.at("removals")) {
      RemovalOutcome outcome;
      outcome.removed = index(r.at("removed"));
      outcome.moved = indices(r.at("moved"));
      outcome.max_translation = r.at("max_translation").get<double>();
      outcome.max_rotation_deg = r.at("max_rotation_deg").get<double>();
      outcome.simulated_time = r.at("simulated_time").get<double>();
      outcome.translation.assign(n, 0.0);
      outcome.rotation_deg.assign(n, 0.0);
      for (const nlohmann::json& d : r.at("displaced")) {
        const int x = index(d.at("id"));
        outcome.translation[x] = d.at("translation").get<double>();
        outcome.rotation_deg[x] = d.at("rotation_deg").get<double>();
      }
      result.removals.push_back(std::move(outcome));
    }
    if (static_cast<int>(result.removals.size()) != scene.movableCount())
      throw std::invalid_argument("the report has " + std::to_string(result.removals.size()) +
                                  " removals, the scene " + std::to_string(scene.movableCount()) + " movable objects");
    const nlohmann::json& control = report.at("control");
    result.control_moved = indices(control.at("moved"));
    result.control_max_translation = control.at("max_translation").get<double>();
    result.control_max_rotation_deg = control.at("max_rotation_deg").get<double>();
    nameObjects(scene, result);
    return result;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not an oracle report: ") + e.what());
  }
}

}  // namespace unpile
