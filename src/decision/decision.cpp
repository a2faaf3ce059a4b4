#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <climits>

namespace unpile {

Decision decide(const Scene& scene, const SupportReport& report) {
  Decision d;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (scene.objects[i].is_static) continue;
    const bool determined = !std::binary_search(report.undetermined.begin(), report.undetermined.end(), i);
    d.objects.push_back({i, report.supports[i], static_cast<int>(report.supports[i].size()), determined, {}});
  }
  d.safest = safestOf(d.objects);
  return d;
}

std::vector<int> safestOf(const std::vector<ObjectDecision>& objects) {
  auto eligible = [](const ObjectDecision& o) {
    return o.determined && (!o.verified_moved || o.verified_moved->empty());
  };
  int least = INT_MAX;
  for (const ObjectDecision& o : objects)
    if (eligible(o)) least = std::min(least, o.cost);
  std::vector<int> safest;
  for (const ObjectDecision& o : objects)
    if (eligible(o) && o.cost == least) safest.push_back(o.object);
  return safest;
}

SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options) {
  SceneAnalysis a;
  a.contacts = findContacts(scene, options.contacts);
  a.support = analyzeSupport(scene, a.contacts, options.support);
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
