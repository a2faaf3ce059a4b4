#pragma once
// The reports of `unpile worlds` and `unpile decide` (docs/format.md, "worlds
// report", "decide report").
#include <unpile/decision/decision.hpp>
#include <unpile/worlds/expected_cost.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile {

// {"objects": N, "pairs": N(N-1), "all": 2^(N(N-1)), "consistent": q'} (Table 5.2).
nlohmann::json worldsJson(int objects);

// Incomplete detection: `ids` name the matrix's objects; `source` says where the
// probabilities came from ("model" or "probabilities"); `sampling` is given when
// the worlds were sampled.
nlohmann::json decideJson(const std::vector<std::string>& ids, const SupportMatrix& probabilities,
                          const RemovalDecision& decision, const std::string& source,
                          const std::optional<SamplingOptions>& sampling);

// Complete detection (the CSO case of §5.4): the one world of the analysis'
// SUPP, probability 1; the choice is the least cost among the determined objects,
// ties to the highest. Returns the choice's scene index, or -1.
int completeChoice(const Scene& scene, const Decision& decision);
nlohmann::json completeDecideJson(const Scene& scene, const SceneAnalysis& analysis);

}  // namespace unpile
