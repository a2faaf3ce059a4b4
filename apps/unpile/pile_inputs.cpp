// Dataset indexes, generation kinds and cached oracle reports (pile_inputs.hpp).
#include "pile_inputs.hpp"

#include <unpile/core/error.hpp>

#include <filesystem>
#include <fstream>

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
      std::ifstream in(path);
      nlohmann::json index = nlohmann::json::parse(in, nullptr, false);
      if (index.is_object() && index.contains("piles") && !index.contains("objects")) {
        for (const nlohmann::json& e : index["piles"])
          if (e.contains("file") && e["file"].is_string())
            scenes.push_back((std::filesystem::path(path).parent_path() / e["file"].get<std::string>()).string());
        continue;
      }
    }
    scenes.push_back(path);
  }
  return scenes;
}

nlohmann::json readJsonReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", "cannot open the file");
  nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  if (report.is_discarded()) throw InputError(path, "", "", "unreadable JSON");
  return report;
}

OracleResult oracleOf(const std::string& path, const SceneDocument& doc, const OracleOptions& oracle,
                      const std::string& oracle_dir) {
  if (oracle_dir.empty()) return runOracle(doc.scene, oracle);
  const std::filesystem::path cached =
      std::filesystem::path(oracle_dir) / (std::filesystem::path(path).stem().string() + ".oracle.json");
  if (std::filesystem::exists(cached)) {
    const nlohmann::json report = readJsonReport(cached.string());
    try {
      return oracleFromJson(doc.scene, report, oracle);
    } catch (const std::invalid_argument& e) {
      throw InputError(cached.string(), "", "", e.what());
    }
  }
  const OracleResult result = runOracle(doc.scene, oracle);
  std::filesystem::create_directories(oracle_dir);
  writeJson(oracleJson(doc.scene, result, oracle), cached.string());
  return result;
}

}  // namespace unpile::cli
