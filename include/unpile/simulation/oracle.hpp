#pragma once
// Removal ground truth by simulation: for each movable object Z, take Z out of
// the pile, let the rest move under gravity, and list the objects that moved or
// turned beyond thresholds (thesis §5.5: the simulated truth of SUPP).
//
// Each removal run is compared with a CONTROL run of the same pile without any
// removal, at the same instants: a pile as read from a file starts without
// Bullet's contact history and with the small inter-penetrations Bullet left,
// so it settles a little by itself, and that is not caused by the removal. An
// object "moved" when, at some sampled instant, its centre of mass is farther
// than `translation_threshold` from where it is in the control run, or its
// orientation differs by more than `rotation_threshold_deg`.
//
// Masses and friction: the scene's bounds are all the oracle knows; it uses the
// mean of [min, max] (the single value when the scene states one, as generated
// piles do) and the friction value (nominalMaterial()).
//
// Speed: one PhysicsWorld per thread, reused for every run (reset() makes each
// run identical to one in a new world); a run stops early once every object has
// been at rest for `rest.hold_time` after `min_time` (a cascade in progress
// keeps some object moving, so nothing that is still falling is cut short).
#include <unpile/simulation/physics_world.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace unpile {

struct OracleOptions {
  double duration = 2.0;                // s, the longest run
  double translation_threshold = 0.02;  // m, of the centre of mass against the control run
  double rotation_threshold_deg = 5.0;  // deg, against the control run
  double sample_interval = 0.05;        // s, instants at which poses are compared
  bool early_exit = true;               // stop a run once all is at rest again
  double min_time = 0.25;               // s, never stop before
  RestThresholds rest{0.01, 3.0, 0.25};
  PhysicsOptions physics;
  std::vector<int> removals;  // only these objects' removals (scene indices); empty: every movable object
  // Majority vote against chaos: with runs > 1, every run after the first starts
  // from the pile with each movable object moved by up to `perturbation` metres
  // along each axis and turned by up to as many radians (seeded by the run), the
  // control run likewise; an object moved when it moved in most runs, and its
  // deviations are the medians over the runs.
  int runs = 1;
  double perturbation = 1e-4;
  int threads = 0;          // worlds run in parallel; 0: all hardware threads
  bool reuse_world = true;  // false: build a new world for every run (for testing reuse)
  // Called after each finished simulation (the control's included), counted over
  // all `runs`, from any thread, serialised.
  std::function<void(int done, int total)> progress;
  // Asked at every sampled instant of every run, from any thread: when it answers
  // true, runOracle throws Interrupted (core/error.hpp) and returns nothing.
  std::function<bool()> stop_requested;
};

struct RemovalOutcome {
  int removed = 0;                // object index
  std::string removed_id;
  std::vector<int> moved;         // object indices, scene order
  std::vector<std::string> moved_ids;
  double max_translation = 0.0;   // m, largest deviation from the control run of any object
  double max_rotation_deg = 0.0;  // deg
  double simulated_time = 0.0;    // s, until the run stopped
  // Per object (scene order; 0 for static ones and the removed one): largest
  // deviation from the control run over the sampled instants, m and deg.
  std::vector<double> translation, rotation_deg;
  // Final poses X_WO of every object (removed one: its initial pose).
  std::vector<Isometry3> final_poses;
};

struct OracleResult {
  std::vector<RemovalOutcome> removals;  // movable objects in scene order (or OracleOptions::removals' order)
  // The control run against the poses it started from: objects that strayed
  // beyond the thresholds by the end (a pile that was not at rest).
  std::vector<int> control_moved;
  std::vector<std::string> control_moved_ids;
  double control_max_translation = 0.0;
  double control_max_rotation_deg = 0.0;
  std::vector<Isometry3> control_final_poses;
};

OracleResult runOracle(const Scene& scene, const OracleOptions& options = {});

// {"removals": [{"removed", "moved", ...}], "control": {...}, "oracle": {options}}.
// Each removal also lists as "displaced" the objects that deviated by more than
// half a threshold, with their deviations: the borderline cases.
nlohmann::json oracleJson(const Scene& scene, const OracleResult& result, const OracleOptions& options);

// An oracle report read back (for re-judging an analysis without simulating
// again): moved sets, largest deviations, and per object the deviations of the
// "displaced" objects (0 for the others, which stayed within half a threshold).
// Final poses are not in the report and stay empty. Throws std::invalid_argument
// when the report does not fit the scene, or was made with other thresholds than
// `options`' (then its "moved" sets mean something else).
OracleResult oracleFromJson(const Scene& scene, const nlohmann::json& report, const OracleOptions& options);

}  // namespace unpile
