#pragma once
// Inputs shared by the commands that work on many generated piles (agree,
// dataset): dataset indexes, the kind a pile was generated as, cached oracles.
#include <unpile/io/scene_io.hpp>
#include <unpile/simulation/oracle.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace unpile::cli {

// The "generation" kind of a generated pile ("box", "mix", ...), "-" when unknown.
std::string generationKind(const SceneDocument& doc);

// Scene files to run; a dataset index (a JSON object with "piles" and no
// "objects") stands for the piles it lists. A failed pile's entry has "file": null.
std::vector<std::string> expandScenes(const std::vector<std::string>& inputs);

// The oracle of a pile: read from `oracle_dir`/<pile>.oracle.json when it is
// there, else simulated (and written there, when a folder is given, and then
// read back from what was written: reused or new, a report answers the same).
OracleResult oracleOf(const std::string& path, const SceneDocument& doc, const OracleOptions& oracle,
                      const std::string& oracle_dir);

}  // namespace unpile::cli
