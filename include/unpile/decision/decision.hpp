#pragma once
// Decision making in the one-world (CSO) case, thesis §5.4: the cost of removing
// an object is the number of objects it supports (eq. 5.23 with P = 1), the
// safest objects are those of least cost.
#include <unpile/statics/support.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile {

struct ObjectDecision {
  int object = 0;
  std::string id;
  std::vector<int> supports;
  std::vector<std::string> supports_ids;
  int cost = 0;
  // False when the pile cannot stand as given and this object is one that cannot,
  // or touches one (SupportReport::undetermined): its cost is not evidence.
  bool determined = true;
  // When the removal was also simulated (verifyRemovals): the objects that moved.
  std::optional<std::vector<int>> verified_moved;
  std::optional<std::vector<std::string>> verified_moved_ids;
  bool safe() const {  // shown to move nothing when removed (and, when simulated, nothing moved)
    return determined && cost == 0 && (!verified_moved || verified_moved->empty());
  }
};

struct Decision {
  std::vector<ObjectDecision> objects;  // movable objects in scene order
  std::vector<int> safest;              // determined objects of least cost; empty when none is determined
  std::vector<std::string> safest_ids;
  // Sets `safest` and its ids from `objects`: the determined objects of least
  // cost, leaving out those whose simulated removal moved something.
  void rankSafest();
};

Decision decide(const Scene& scene, const SupportReport& report);

struct AnalysisOptions {
  ContactOptions contacts;
  SupportOptions support;
};

// The whole CSO analysis of a scene: contacts, ACT, SUPP, costs.
struct SceneAnalysis {
  std::vector<Contact> contacts;
  SupportReport support;
  Decision decision;
};
SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options = {});

struct PlanStep {
  int object = 0;                 // index in the original scene
  std::string id;
  int cost = 0;                   // objects it supports (without a second arm)
  std::optional<int> hold;        // a second arm holds this one in place during the step
  std::optional<std::string> hold_id;
  std::vector<int> moved;         // objects expected to move (the last step of a plan that stops)
  std::vector<std::string> moved_ids;
};

enum class PlanOutcome {
  kComplete,      // every movable object is removed
  kNoSafeRemoval, // every removal moves something, even with one object held
  kCannotStand,   // what is left cannot stand as given: no removal can be shown safe
};
std::string toString(PlanOutcome outcome);  // "complete", "no_safe_removal", "cannot_stand"

struct Plan {
  std::vector<PlanStep> steps;
  bool complete = false;  // every movable object is removed
  PlanOutcome outcome = PlanOutcome::kComplete;
  std::string note;       // why the plan stopped early, if it did
};

// Repeatedly remove the safest object (the highest of equal cost). The other
// safe objects of that analysis are taken next, highest first, each after one
// cascade on what is left shows it still moves nothing; once none is left, the
// pile is analysed again (a whole analysis per step would cost N analyses).
// When every removal moves something, a second arm holds an object that
// the removal would move; while it is held, objects that are safe to take with it
// held are taken, and the held one is taken as soon as that moves nothing. If no
// such pair exists, the plan stops and says which objects would move. Only
// determined objects are taken: when nothing left is, the plan stops.
Plan planUnloading(const Scene& scene, const AnalysisOptions& options = {});

}  // namespace unpile
