#pragma once
// Pose refinement (thesis ch. 4): move the movable objects by small translations
// until no two objects inter-penetrate. Static objects never move.
//
// Three searches share one interface:
//  - kAStar (Algorithm 4.2): graph search over states reached by moving one object
//    of an overlapping pair along its minimum translation vector; f = g + h with
//    g = accumulated depth of the actions taken, h = total depth of penetration
//    (inadmissible on purpose, §4.2.2), a visited set on quantised positions.
//  - kDls (Algorithm 4.3): depth-limited depth-first search over the same actions.
//  - kAuto (default): kDls when it resolves a scene of at most 16 overlapping
//    pairs within 2 nodes per pair (small detected scenes, where it is several
//    times faster than building LPs), else kSlp. The result names the method
//    that answered.
//  - kSlp (unpile's own): sequential linear programming over all
//    translations at once. Each pair keeps its current best separating axis, along
//    which non-penetration is *linear* in the translations; the LP minimises the
//    total displacement under those constraints and a trust region (see slp.cpp).
#include <unpile/scene/scene.hpp>

#include <string>
#include <vector>

namespace unpile {

enum class RefineMethod { kAStar, kDls, kSlp, kAuto };

std::string toString(RefineMethod method);
// Throws std::invalid_argument for an unknown name.
RefineMethod refineMethodFromString(const std::string& name);

struct RefineOptions {
  RefineMethod method = RefineMethod::kAuto;
  int max_nodes = 5000;          // visited nodes for A* and DLS (thesis §4.3)
  int max_depth = 1000;          // depth limit of DLS (thesis §4.3)
  double position_quantum = 1e-9;  // m, grid of the visited set (well below kOverlapTolerance)
  int max_iterations = 60;       // linear programs solved by kSlp
  // Afterwards, lower every movable object straight down until it rests on
  // something (closes the gaps that detection noise leaves under objects).
  bool settle = false;
};

// Settling lowers an object only when a static object lies below it within this
// gap, directly or through objects resting on each other (m).
constexpr double kSettleReach = 0.5;
// Settling stops after this many LPs even if objects still move.
constexpr int kSettleMaxLps = 40;

struct RefineResult {
  bool success = false;          // no pair deeper than kOverlapTolerance remains
  RefineMethod method = RefineMethod::kSlp;  // the one that answered (kAuto: kDls or kSlp)
  int nodes = 0;                 // states expanded (A*, DLS) or LPs solved (SLP)
  int settle_lps = 0;            // LPs of the settling step, if asked for
  int lp_failures = 0;           // LPs (slp, settling) CLP could not solve; each kept its starting point
  bool settle_complete = false;  // settling ended because nothing moved, not at kSettleMaxLps
  // Movable objects that settling left where they were: no static object below
  // within kSettleReach (directly or through a chain of objects resting on each other).
  std::vector<int> unsupported;
  std::vector<std::string> unsupported_ids;
  double seconds = 0.0;
  std::vector<Vec3> translations;  // per object, world frame; zero for static ones
  double total_translation = 0.0;  // sum of |translation|, metres
  int initial_overlaps = 0;
  int remaining_overlaps = 0;
  double remaining_depth = 0.0;    // sum of the depths that are left
};

// On failure the best state found (least total depth) is returned.
RefineResult refine(const Scene& scene, const RefineOptions& options = {});

// The scene with the result's translations applied.
Scene applyTranslations(const Scene& scene, const std::vector<Vec3>& translations);

}  // namespace unpile
