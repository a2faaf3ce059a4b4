#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <optional>
#include <string>

namespace unpile {
namespace {

// The scene without the removed objects, and the map back to original indices.
Scene remaining(const Scene& scene, const std::vector<char>& removed, std::vector<int>& original) {
  Scene rest;
  original.clear();
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
    if (!removed[i]) {
      rest.objects.push_back(scene.objects[i]);
      original.push_back(i);
    }
  return rest;
}

// Among `candidates`, the object a robot reaches first: the highest centre of
// mass, then the first in scene order.
int highest(const Scene& scene, const std::vector<int>& candidates) {
  return *std::max_element(candidates.begin(), candidates.end(), [&](int a, int b) {
    const double za = scene.objects[a].centreOfMass().z(), zb = scene.objects[b].centreOfMass().z();
    return za != zb ? za < zb : a > b;
  });
}

// Whether some removal moves nothing: the safest objects cost 0.
bool someRemovalIsSafe(const SceneAnalysis& analysis) {
  const std::vector<int>& safest = analysis.decision.safest;
  return !safest.empty() && analysis.support.supports[safest.front()].empty();
}

std::string idList(const Scene& scene, const std::vector<int>& objects) {
  std::string s;
  for (int i : objects) s += (s.empty() ? "" : " ") + scene.objects[i].id;
  return s;
}

// The safe objects of the last whole analysis of a pile that stood, not yet
// taken (original indices), each checked again before it is taken with one
// cascade on what is left instead of analysing every removal again. It works on
// the whole scene with what was taken gone: nothing moved, so the contacts of
// what is left are the scene's, and each step moves the solver's reference on by
// a region around the object taken rather than solving the whole pile again.
class StillSafe {
 public:
  StillSafe(const Scene& scene, const std::vector<Contact>& contacts, const StaticsOptions& statics,
            const std::vector<char>& removed, std::vector<int> candidates)
      : scene_(scene), solver_(scene, contacts, statics), candidates_(std::move(candidates)) {
    if (!solver_.setReference(left(removed), removed)) candidates_.clear();
  }

  // The highest candidate (dropped as they are tried) whose removal moves nothing.
  std::optional<int> take(const std::vector<char>& removed) {
    std::vector<int> gone;
    for (int i = 0; i < static_cast<int>(removed.size()); ++i)
      if (removed[i]) gone.push_back(i);
    while (!candidates_.empty()) {
      const int pick = highest(scene_, candidates_);
      std::erase(candidates_, pick);
      gone.push_back(pick);
      if (!firstToMove(solver_, scene_, gone)) {
        std::vector<char> after = removed;
        after[pick] = 1;
        if (!solver_.advanceReference(left(after), after)) candidates_.clear();
        return pick;
      }
      gone.pop_back();
    }
    return std::nullopt;
  }

 private:
  std::vector<int> left(const std::vector<char>& removed) const {
    std::vector<int> free;
    for (int i : scene_.movableObjects())
      if (!removed[i]) free.push_back(i);
    return free;
  }

  const Scene& scene_;
  EquilibriumSolver solver_;
  std::vector<int> candidates_;
};

}  // namespace

std::string toString(PlanOutcome outcome) {
  switch (outcome) {
    case PlanOutcome::kComplete: return "complete";
    case PlanOutcome::kNoSafeRemoval: return "no_safe_removal";
    case PlanOutcome::kCannotStand: return "cannot_stand";
  }
  return "?";
}

namespace {

// The plan, its steps naming objects by index only.
Plan planByIndex(const Scene& scene, const AnalysisOptions& options) {
  Plan plan;
  std::vector<char> removed(scene.objects.size(), 0);
  StaticsOptions statics = options.support.statics;  // the model of the last analysis
  int in_hand = -1;  // held in place by the second arm (original index), until it can be taken
  const std::vector<Contact> contacts = findContacts(scene, options.contacts);
  std::optional<StillSafe> still_safe;
  while (true) {
    std::vector<int> original;
    const Scene rest = remaining(scene, removed, original);
    if (rest.movableCount() == 0) break;
    auto local = [&](int index) {
      return static_cast<int>(std::find(original.begin(), original.end(), index) - original.begin());
    };
    auto toOriginal = [&](std::vector<int> objects) {
      for (int& x : objects) x = original[x];
      return objects;
    };

    PlanStep step;
    if (in_hand >= 0) {
      // Take the held object as soon as that moves nothing; until then, remove
      // whatever is safe while it stays held.
      const std::vector<Contact> contacts = findContacts(rest, options.contacts);
      const EquilibriumSolver solver(rest, contacts, statics);
      const int held = local(in_hand);
      std::vector<int> free_while_held;
      if (!firstToMove(solver, rest, {held})) {
        step.object = in_hand;
        in_hand = -1;
      } else {
        for (int z = 0; z < static_cast<int>(rest.objects.size()); ++z)
          if (!rest.objects[z].is_static && z != held && !firstToMove(solver, rest, {z}, {held}))
            free_while_held.push_back(z);
        if (free_while_held.empty()) {
          step.object = in_hand;
          step.moved = toOriginal(fallingAfterRemoval(solver, rest, {held}));
          step.cost = static_cast<int>(step.moved.size());
          plan.steps.push_back(step);
          plan.note = "nothing more can be taken while " + scene.objects[in_hand].id +
                      " is held, and releasing it moves " + std::to_string(step.moved.size()) +
                      " objects; the plan stops here";
          plan.outcome = PlanOutcome::kNoSafeRemoval;
          return plan;
        }
        const int pick = highest(rest, free_while_held);
        step.object = original[pick];
        step.cost = static_cast<int>(fallingAfterRemoval(solver, rest, {pick}).size());  // without the second arm
        step.hold = in_hand;
      }
    } else if (const std::optional<int> next = still_safe ? still_safe->take(removed) : std::nullopt) {
      step.object = *next;
    } else {
      // Which removals are safe is all a step needs; the costs of the unsafe
      // ones only when none is (for the second arm's choice). A pile that
      // cannot stand stops the plan with what this pass already found.
      AnalysisOptions safety = options;
      safety.support.first_mover_only = true;
      SceneAnalysis analysis = analyzeScene(rest, safety);
      if (!analysis.decision.safest.empty() && !someRemovalIsSafe(analysis)) analysis = analyzeScene(rest, options);
      const Decision& decision = analysis.decision;
      statics.side_friction = analysis.support.side_friction;
      statics.friction_scale = analysis.support.friction_scale;
      still_safe.reset();  // what is left of the previous analysis' list (a reference that failed) is stale
      if (decision.safest.empty()) {
        plan.outcome = PlanOutcome::kCannotStand;
        plan.note = "what is left cannot stand as given (" + idList(rest, analysis.support.unstable) +
                    " cannot); no removal can be shown safe, the plan stops here";
        return plan;
      }
      if (someRemovalIsSafe(analysis)) {
        step.object = original[highest(rest, decision.safest)];
        // The quick re-check uses the pile's own contacts: not where the band answered.
        if (analysis.support.equilibrium && !analysis.support.contact_band) {
          std::vector<int> others;
          for (const ObjectDecision& o : decision.objects)
            if (o.safe() && original[o.object] != step.object) others.push_back(original[o.object]);
          std::vector<char> after = removed;
          after[step.object] = 1;
          still_safe.emplace(scene, contacts, statics, after, std::move(others));
        }
      } else {
        // Nothing is free: find a removal that is safe while a second arm holds
        // one of the objects it supports.
        const EquilibriumSolver solver(rest, analysis.contacts, statics);
        std::vector<int> order;  // the determined objects, cheapest first
        for (int k = 0; k < static_cast<int>(decision.objects.size()); ++k)
          if (decision.objects[k].determined) order.push_back(k);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return decision.objects[a].cost < decision.objects[b].cost; });
        for (int k : order) {
          const ObjectDecision& candidate = decision.objects[k];
          for (int held : candidate.supports)
            if (!step.hold && !firstToMove(solver, rest, {candidate.object}, {held})) {
              step.object = original[candidate.object];
              step.cost = candidate.cost;
              step.hold = original[held];
              in_hand = original[held];
            }
          if (step.hold) break;
        }
        if (!step.hold) {
          const ObjectDecision& least = decision.objects[order.front()];
          step.object = original[least.object];
          step.cost = least.cost;
          step.moved = toOriginal(least.supports);
          plan.steps.push_back(step);
          plan.note = "no removal is safe, even with one object held: removing " + scene.objects[step.object].id +
                      " moves " + std::to_string(step.moved.size()) + " objects; the plan stops here";
          plan.outcome = PlanOutcome::kNoSafeRemoval;
          return plan;
        }
      }
    }
    removed[step.object] = 1;
    plan.steps.push_back(step);
  }
  plan.complete = true;
  return plan;
}

}  // namespace

Plan planUnloading(const Scene& scene, const AnalysisOptions& options) {
  Plan plan = planByIndex(scene, options);
  for (PlanStep& step : plan.steps) {
    step.id = scene.objects[step.object].id;
    if (step.hold) step.hold_id = scene.objects[*step.hold].id;
    step.moved_ids = scene.idsOf(step.moved);
  }
  return plan;
}

}  // namespace unpile
