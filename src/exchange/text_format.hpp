#pragma once
// Numbers and names as the exported text formats write them.
#include <unpile/core/decimal.hpp>
#include <unpile/core/types.hpp>

#include <string>

namespace unpile::exchange {

inline std::string numbers(const Vec3& v) {
  return shortestDecimal(v.x()) + " " + shortestDecimal(v.y()) + " " + shortestDecimal(v.z());
}

// Text for an XML attribute value; control characters, which XML 1.0 cannot hold, become '_'.
inline std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += static_cast<unsigned char>(c) < 0x20 ? '_' : c;
    }
  }
  return out;
}

}  // namespace unpile::exchange
