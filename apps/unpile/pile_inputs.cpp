// Dataset indexes, generation kinds and cached oracle reports (pile_inputs.hpp).
#include "pile_inputs.hpp"

#include "commands.hpp"

#include <unpile/core/error.hpp>

#include <filesystem>

namespace unpile::cli {

std::string generationKind(const SceneDocument& doc) {
  const auto g = doc.json.find("generation");
  if (g != doc.json.end() && g->is_object() && g->contains("kind") && (*g)["kind"].is_string())
    return (*g)["kind"].get<std::string>();
  return "-";
}

std::vector<std::string> expandScenes(const std::vector<std::string>& inputs) {
  std::vector<std::string> scenes;
  for (const std::string& path : inputs) {
    if (path != "-" && std::filesystem::path(path).filename() == "index.json") {
      const nlohmann::json index = readJsonFile(path);
      if (index.is_object() && index.contains("piles") && !index.contains("objects")) {
        const nlohmann::json& piles = index["piles"];
        if (!piles.is_array()) throw InputError(path, "", "piles", "must be an array of pile entries");
        for (size_t k = 0; k < piles.size(); ++k) {
          const nlohmann::json& e = piles[k];
          const std::string field = "piles[" + std::to_string(k) + "].file";
          if (!e.is_object() || !e.contains("file")) throw InputError(path, "", field, "missing");
          if (e["file"].is_null()) continue;  // a pile that failed to generate
          if (!e["file"].is_string() || e["file"].get<std::string>().empty())
            throw InputError(path, "", field, "must be a file name (or null for a failed pile)");
          scenes.push_back((std::filesystem::path(path).parent_path() / e["file"].get<std::string>()).string());
        }
        continue;
      }
    }
    scenes.push_back(path);
  }
  return scenes;
}

OracleResult oracleOf(const std::string& path, const SceneDocument& doc, const OracleOptions& oracle,
                      const std::string& oracle_dir) {
  if (oracle_dir.empty()) return runOracle(doc.scene, oracle);
  const std::filesystem::path cached =
      std::filesystem::path(oracle_dir) / (std::filesystem::path(path).stem().string() + ".oracle.json");
  if (std::filesystem::exists(cached)) {
    const nlohmann::json report = readJsonFile(cached.string());
    try {
      return oracleFromJson(doc.scene, report, oracle);
    } catch (const std::invalid_argument& e) {
      throw InputError(cached.string(), "", "", e.what());
    }
  }
  // Judged from the report as it is written, so that a run resumed with the
  // reports of an earlier one answers the same bytes as one that simulated all.
  const nlohmann::json report = oracleJson(doc.scene, runOracle(doc.scene, oracle), oracle);
  std::filesystem::create_directories(oracle_dir);
  writeJson(report, cached.string());
  return oracleFromJson(doc.scene, report, oracle);
}

}  // namespace unpile::cli
