#pragma once
// "did you mean ...?" for a mistyped subcommand.
#include <string>
#include <vector>

namespace unpile::cli {

// The name in `names` nearest to `typed`, or "" when none is near enough to be
// a typo of it (at most two edits, and fewer than half of `typed`'s letters).
std::string nearestName(const std::string& typed, const std::vector<std::string>& names);

}  // namespace unpile::cli
