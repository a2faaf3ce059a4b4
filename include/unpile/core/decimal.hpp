#pragma once
// The shortest decimal text that reads back to the very same double: how the
// dataset and evaluate CSVs and the MJCF/URDF/OBJ exports write numbers, so that
// a number survives a write and a read bit for bit.
#include <charconv>
#include <string>

namespace unpile {

// std::to_chars without a format: the fewest characters that read back to x (the
// fewest significant digits; a whole number written out in full where that is no
// longer), "-0" for negative zero, "inf"/"nan" for those (callers that cannot hold
// them refuse them first).
inline std::string shortestDecimal(double x) {
  char buffer[32];  // the longest shortest form, -2.2250738585072014e-308, takes 24
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr};
}

}  // namespace unpile
