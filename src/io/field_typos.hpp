#pragma once
// Unknown fields are kept (docs/format.md), so a misspelt known field would be
// silently ignored; one that is one edit away from a known name is reported.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace unpile::io {

// Optimal string alignment distance: insertions, deletions, substitutions and
// swaps of neighbours each count one.
int editDistance(const std::string& a, const std::string& b);

// One warning line per unknown field of `scene` one edit away from a field that
// the scene format knows at that place, e.g.
// "scene.json: object 'B1': field 'pose.positon': unknown, kept as is; did you mean 'position'?"
std::vector<std::string> likelyTypos(const nlohmann::json& scene, const std::string& file);

}  // namespace unpile::io
