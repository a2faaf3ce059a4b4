#include <unpile/scene/pile_kind.hpp>

#include <stdexcept>

namespace unpile {

std::string toString(PileKind kind) {
  switch (kind) {
    case PileKind::kBox: return "box";
    case PileKind::kCylinder: return "cylinder";
    case PileKind::kBarrel: return "barrel";
    case PileKind::kMix: return "mix";
  }
  return "box";
}

PileKind pileKindFromString(const std::string& name) {
  for (PileKind k : {PileKind::kBox, PileKind::kCylinder, PileKind::kBarrel, PileKind::kMix})
    if (toString(k) == name) return k;
  throw std::invalid_argument("unknown pile kind '" + name + "' (box, cylinder, barrel, mix)");
}

}  // namespace unpile
