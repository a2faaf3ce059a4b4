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
  std::vector<int> supports;
  int cost = 0;
  bool safe() const { return cost == 0; }
};

struct Decision {
  std::vector<ObjectDecision> objects;  // movable objects in scene order
  std::vector<int> safest;              // movable objects of least cost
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
  int cost = 0;                   // objects it supports (without a second arm)
  std::optional<int> hold;        // a second arm holds this one in place during the step
  std::vector<int> moved;         // objects expected to move (the last step of a plan that stops)
};

struct Plan {
  std::vector<PlanStep> steps;
  bool complete = false;  // every movable object is removed
  std::string note;       // why the plan stopped early, if it did
};

// Repeatedly remove the safest object (the highest of equal cost) and analyse
// again. When every removal moves something, a second arm holds an object that
// the removal would move; while it is held, objects that are safe to take with it
// held are taken, and the held one is taken as soon as that moves nothing. If no
// such pair exists, the plan stops and says which objects would move.
Plan planUnloading(const Scene& scene, const AnalysisOptions& options = {});

}  // namespace unpile
