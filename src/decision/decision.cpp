#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <climits>

namespace unpile {

Decision decide(const Scene& scene, const SupportReport& report) {
  Decision d;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (scene.objects[i].is_static) continue;
    const bool determined = !std::binary_search(report.undetermined.begin(), report.undetermined.end(), i);
    ObjectDecision& o = d.objects.emplace_back();
    o.object = i;
    o.id = scene.objects[i].id;
    o.supports = report.supports[i];
    o.supports_ids = scene.idsOf(report.supports[i]);
    o.cost = static_cast<int>(report.supports[i].size());
    o.determined = determined;
  }
  d.rankSafest();
  return d;
}

void Decision::rankSafest() {
  auto eligible = [](const ObjectDecision& o) {
    return o.determined && (!o.verified_moved || o.verified_moved->empty());
  };
  int least = INT_MAX;
  for (const ObjectDecision& o : objects)
    if (eligible(o)) least = std::min(least, o.cost);
  safest.clear();
  safest_ids.clear();
  for (const ObjectDecision& o : objects)
    if (eligible(o) && o.cost == least) {
      safest.push_back(o.object);
      safest_ids.push_back(o.id);
    }
}

SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options) {
  SceneAnalysis a;
  a.contacts = findContacts(scene, options.contacts);
  a.support = analyzeSupport(scene, a.contacts, options.support);
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
