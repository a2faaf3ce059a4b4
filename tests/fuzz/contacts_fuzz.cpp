// Fuzz harness: contact extraction (thesis §5.2.1) between two posed hulls. A
// contact has a unit normal, finite points and a gap within the tolerance;
// contactBetween(A, B) and (B, A) agree on whether the two touch and on the gap,
// except at an exact touch (see below).
#include <unpile/contacts/contacts.hpp>

#include "fuzz_shapes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  fuzz::FuzzInput in(data, size);
  const double scale = in.logUniform(1e-2, 2.0);
  const ConvexPolyhedron A = fuzz::shape(in, scale), B = fuzz::shape(in, scale);
  const Isometry3 X_WA = fuzz::pose(in, scale), X_WB = fuzz::pose(in, scale);
  ContactOptions options;
  const auto ab = contactBetween(A, X_WA, B, X_WB, options);
  const auto ba = contactBetween(B, X_WB, A, X_WA, options);
  for (const auto& c : {ab, ba}) {
    if (!c) continue;
    FUZZ_CHECK(std::abs(c->normal.norm() - 1.0) < 1e-9);
    FUZZ_CHECK(c->gap <= options.tolerance + 1e-12);
    FUZZ_CHECK(!c->points.empty());
    for (const Vec3& p : c->points) FUZZ_CHECK(p.allFinite());
  }
  // Away from the edges of the tolerance band the answer does not depend on the
  // order. Not at an exact touch (gap 0): there several separating axes tie and
  // the one SAT keeps depends on the order, and with it the contact found
  // (docs/hardening.md, open findings; tests/fuzz/open/).
  const double margin = 1e-9 * scale;
  if (ab && ba) {
    FUZZ_CHECK(std::abs(ab->gap - ba->gap) <= margin);
  } else if (ab || ba) {
    const double gap = ab ? ab->gap : ba->gap;
    FUZZ_CHECK(std::abs(gap - options.tolerance) <= margin || std::abs(gap) <= margin);
  }
  return 0;
}
