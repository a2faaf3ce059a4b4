#pragma once
// The kinds of pile that unpile builds: stacked test piles (stacked_pile.hpp)
// and physics-settled ones (simulation/generate.hpp).
#include <string>

namespace unpile {

enum class PileKind {
  kBox,       // cartons
  kCylinder,  // cylinders, upright or lying
  kBarrel,    // barrels
  kMix,       // any of the above, chosen per object (equal shares)
};
std::string toString(PileKind kind);                   // "box", "cylinder", "barrel", "mix"
PileKind pileKindFromString(const std::string& name);  // throws std::invalid_argument

}  // namespace unpile
