#include "settled_piles.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace unpile::bench {

SceneDocument settledPile(const GenerateOptions& options, const std::string& folder) {
  char name[160];
  std::snprintf(name, sizeof name, "%s%d-seed%llu-side%g-%g.json", toString(options.kind).c_str(), options.objects,
                static_cast<unsigned long long>(options.seed), options.box_side.min, options.box_side.max);
  const std::filesystem::path path = std::filesystem::path(folder) / name;
  if (std::filesystem::exists(path)) return readScene(path.string());
  std::fprintf(stderr, "settling %s (once; cached in %s)\n", name, folder.c_str());
  const GeneratedPile pile = generatePile(options);
  std::filesystem::create_directories(folder);
  std::ofstream(path) << pile.json.dump(1) << "\n";
  return readScene(path.string());
}

}  // namespace unpile::bench
