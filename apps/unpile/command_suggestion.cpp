#include "command_suggestion.hpp"

#include "io/field_typos.hpp"  // the edit distance that also finds misspelt scene fields

namespace unpile::cli {

std::string nearestName(const std::string& typed, const std::vector<std::string>& names) {
  std::string best;
  int best_distance = 0;
  for (const std::string& name : names) {
    const int distance = io::editDistance(typed, name);
    if (best.empty() || distance < best_distance) {
      best = name;
      best_distance = distance;
    }
  }
  const bool typo = best_distance <= 2 && 2 * best_distance < static_cast<int>(typed.size());
  return typo ? best : "";
}

}  // namespace unpile::cli
