#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <numeric>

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

}  // namespace

Plan planUnloading(const Scene& scene, const AnalysisOptions& options) {
  Plan plan;
  std::vector<char> removed(scene.objects.size(), 0);
  int in_hand = -1;  // held by the second arm: taken next
  while (true) {
    std::vector<int> original;
    const Scene rest = remaining(scene, removed, original);
    if (rest.movableCount() == 0) break;
    const SceneAnalysis analysis = analyzeScene(rest, options);
    const std::vector<Contact>& contacts = analysis.contacts;
    const SupportReport& report = analysis.support;
    const Decision& decision = analysis.decision;
    auto local = [&](int index) {
      return static_cast<int>(std::find(original.begin(), original.end(), index) - original.begin());
    };

    PlanStep step;
    if (in_hand >= 0) {
      step.object = in_hand;
      step.cost = static_cast<int>(report.supports[local(in_hand)].size());
      in_hand = -1;
    } else if (report.supports[decision.safest.front()].empty()) {
      const int pick = highest(rest, decision.safest);
      step.object = original[pick];
    } else {
      // Nothing is free: find a removal that is safe while one object is held.
      const EquilibriumSolver solver(rest, contacts, options.support.statics);
      std::vector<int> order(decision.objects.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return decision.objects[a].cost < decision.objects[b].cost; });
      bool found = false;
      for (int k : order) {
        const ObjectDecision& candidate = decision.objects[k];
        for (int held : candidate.supports) {
          if (fallingAfterRemoval(solver, rest, {candidate.object}, {held}).empty()) {
            step.object = original[candidate.object];
            step.cost = candidate.cost;
            step.hold = original[held];
            in_hand = original[held];
            found = true;
            break;
          }
        }
        if (found) break;
      }
      if (!found) {
        const ObjectDecision& least = decision.objects[order.front()];
        step.object = original[least.object];
        step.cost = least.cost;
        for (int x : least.supports) step.moved.push_back(original[x]);
        plan.steps.push_back(step);
        plan.note = "no removal is safe, even with one object held: removing " + scene.objects[step.object].id +
                    " moves " + std::to_string(step.moved.size()) + " objects; the plan stops here";
        return plan;
      }
    }
    removed[step.object] = 1;
    plan.steps.push_back(step);
  }
  plan.complete = true;
  return plan;
}

}  // namespace unpile
