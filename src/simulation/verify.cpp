#include <unpile/simulation/verify.hpp>

#include <algorithm>

namespace unpile {

std::vector<int> verifyRemovals(const Scene& scene, SceneAnalysis& analysis, const VerifyOptions& options) {
  std::vector<ObjectDecision*> candidates;
  for (ObjectDecision& o : analysis.decision.objects)
    if (o.determined) candidates.push_back(&o);
  // Best first: least cost, then highest (what a robot reaches first), then scene order.
  std::stable_sort(candidates.begin(), candidates.end(), [&](const ObjectDecision* a, const ObjectDecision* b) {
    if (a->cost != b->cost) return a->cost < b->cost;
    return scene.objects[a->object].centreOfMass().z() > scene.objects[b->object].centreOfMass().z();
  });
  candidates.resize(std::min<size_t>(candidates.size(), static_cast<size_t>(std::max(0, options.candidates))));
  if (candidates.empty()) return {};
  OracleOptions oracle = options.oracle;
  oracle.removals.clear();
  for (const ObjectDecision* o : candidates) oracle.removals.push_back(o->object);
  const OracleResult result = runOracle(scene, oracle);
  for (size_t k = 0; k < candidates.size(); ++k) {
    candidates[k]->verified_moved = result.removals[k].moved;
    candidates[k]->verified_moved_ids = result.removals[k].moved_ids;
  }
  analysis.decision.rankSafest();
  return oracle.removals;
}

}  // namespace unpile
