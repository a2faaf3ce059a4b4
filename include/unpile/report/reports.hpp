#pragma once
// JSON reports and human-readable summaries (docs/format.md field names), shared by
// the CLI and the Python module so that both write the same JSON.
// Geometry in reports is in the scene file's own frame.
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/refine.hpp>

#include <string>

namespace unpile {

nlohmann::json refinementJson(const RefineResult& result);
nlohmann::json analysisJson(const SceneDocument& doc, const SceneAnalysis& analysis);
nlohmann::json planJson(const Plan& plan);

// The movable objects grouped by removal cost, cheapest first (thesis Table 5.5).
std::string costTable(const SceneAnalysis& analysis);
// The unloading steps in order (removed object, cost, the one a second arm holds,
// what the last step of a plan that stops would move), then the outcome.
std::string planTable(const Plan& plan);
std::string refineSummary(const SceneDocument& doc, const RefineResult& result);
std::string runSummary(const SceneDocument& doc, const RefineResult& refined, const SceneAnalysis& analysis,
                       const Plan& plan);

}  // namespace unpile
