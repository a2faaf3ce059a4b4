#include <unpile/report/decide_report.hpp>

namespace unpile {

using nlohmann::json;

json worldsJson(int objects) {
  return {{"objects", objects},
          {"pairs", objects * (objects - 1)},
          {"all", allWorldCount(objects)},
          {"consistent", consistentWorldCount(objects)}};
}

json decideJson(const std::vector<std::string>& ids, const SupportMatrix& probabilities,
                const RemovalDecision& d, const std::string& source, const std::optional<SamplingOptions>& sampling) {
  const int n = probabilities.n;
  // Position of each object among the considered ones (drop-lowest leaves some out).
  std::vector<int> slot(n, -1);
  for (std::size_t a = 0; a < d.considered.size(); ++a) slot[d.considered[a]] = static_cast<int>(a);
  const int kept = static_cast<int>(d.considered.size());
  json pairs = json::array();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      json pair = {{"from", ids[i]}, {"to", ids[j]}, {"p", probabilities(i, j)}};
      if (slot[i] >= 0 && slot[j] >= 0)
        pair["marginal"] = d.worlds.marginal[static_cast<std::size_t>(slot[i]) * kept + slot[j]];
      pairs.push_back(pair);
    }
  json objects = json::array();
  for (int k = 0; k < n; ++k) {
    json o = {{"id", ids[k]}, {"expected_cost", d.expected_cost[k] ? json(*d.expected_cost[k]) : json(nullptr)}};
    if (d.method == DecisionMethod::kSampled) o["standard_error"] = *d.standard_error[k];
    objects.push_back(o);
  }
  json report = {{"case", "incomplete"},
                 {"method", toString(d.method)},
                 {"source", source},
                 {"pairs", pairs},
                 {"objects", objects},
                 {"choice", d.choice >= 0 ? json(ids[d.choice]) : json(nullptr)},
                 {"worlds", d.worlds.worlds}};
  if (sampling) report["sampling"] = {{"samples", sampling->samples}, {"burn_in", sampling->burn_in},
                                      {"seed", sampling->seed}, {"batches", sampling->batches}};
  return report;
}

int completeChoice(const Scene& scene, const Decision& decision) {
  std::vector<double> cost(decision.objects.size()), height(decision.objects.size());
  std::vector<int> determined;
  for (std::size_t k = 0; k < decision.objects.size(); ++k) {
    const ObjectDecision& o = decision.objects[k];
    cost[k] = o.cost;
    height[k] = scene.objects[o.object].centreOfMass().z();
    if (o.determined) determined.push_back(static_cast<int>(k));
  }
  if (determined.empty()) return -1;
  return decision.objects[leastExpectedCost(cost, height, determined)].object;
}

json completeDecideJson(const Scene& scene, const SceneAnalysis& analysis) {
  json pairs = json::array();
  for (const SupportRelation& s : analysis.support.support)
    if (!scene.objects[s.supporter].is_static && !scene.objects[s.supported].is_static)
      pairs.push_back({{"from", s.supporter_id}, {"to", s.supported_id}, {"p", 1.0}, {"marginal", 1.0}});
  json objects = json::array();
  for (const ObjectDecision& o : analysis.decision.objects) {
    json entry = {{"id", o.id}, {"expected_cost", o.cost}};
    if (!o.determined) entry["determined"] = false;
    objects.push_back(entry);
  }
  const int choice = completeChoice(scene, analysis.decision);
  return {{"case", "complete"},
          {"method", "exact"},
          {"source", "analysis"},
          {"pairs", pairs},
          {"objects", objects},
          {"choice", choice >= 0 ? json(scene.objects[choice].id) : json(nullptr)},
          {"worlds", 1}};
}

}  // namespace unpile
