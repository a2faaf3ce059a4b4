#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <climits>

namespace unpile {

Decision decide(const Scene& scene, const SupportReport& report) {
  Decision d;
  int least = INT_MAX;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (scene.objects[i].is_static) continue;
    const bool determined = !std::binary_search(report.undetermined.begin(), report.undetermined.end(), i);
    ObjectDecision o{i, report.supports[i], static_cast<int>(report.supports[i].size()), determined};
    if (determined) least = std::min(least, o.cost);
    d.objects.push_back(std::move(o));
  }
  for (const ObjectDecision& o : d.objects)
    if (o.determined && o.cost == least) d.safest.push_back(o.object);
  return d;
}

SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options) {
  SceneAnalysis a;
  a.contacts = findContacts(scene, options.contacts);
  a.support = analyzeSupport(scene, a.contacts, options.support);
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
