// Fuzz harness: the separating axis test (thesis Alg. 4.1) on two posed hulls.
// The depth is symmetric in (A, B), finite, with a unit normal; and moving A
// by its minimum translation vector (a hair further) separates the pair.
#include <unpile/geometry/sat.hpp>

#include "fuzz_shapes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  fuzz::FuzzInput in(data, size);
  const double scale = in.logUniform(1e-3, 10.0);
  const ConvexPolyhedron A = fuzz::shape(in, scale), B = fuzz::shape(in, scale);
  const Isometry3 X_WA = fuzz::pose(in, scale), X_WB = fuzz::pose(in, scale);
  const Penetration ab = penetration(A, X_WA, B, X_WB, SatMode::kAllAxes);
  const Penetration ba = penetration(B, X_WB, A, X_WA, SatMode::kAllAxes);
  FUZZ_CHECK(std::isfinite(ab.depth) && std::isfinite(ba.depth));
  FUZZ_CHECK(std::abs(ab.normal.norm() - 1.0) < 1e-9);
  const double tolerance = 1e-9 * scale;
  FUZZ_CHECK(std::abs(ab.depth - ba.depth) <= tolerance);
  // The early-exit query agrees on whether the pair overlaps.
  const Penetration quick = penetration(A, X_WA, B, X_WB, SatMode::kEarlyExit);
  FUZZ_CHECK(quick.overlapping() == ab.overlapping() || std::abs(ab.depth) <= tolerance);
  if (ab.depth > tolerance) {
    Isometry3 moved = X_WA;
    moved.pretranslate((ab.depth + 1e-6 * scale) * ab.normal);
    FUZZ_CHECK(penetration(A, moved, B, X_WB, SatMode::kAllAxes).depth <= tolerance);
  }
  return 0;
}
