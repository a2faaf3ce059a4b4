// Fuzz harness: contact extraction (thesis §5.2.1) between two posed hulls. A
// contact has a unit normal, finite points and a gap within the tolerance;
// contactBetween(A, B) and (B, A) give the same contact, seen from either side.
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
  // The same contact in either order, the normal reversed: exactly, also at an
  // exact touch where several separating axes tie (the input that showed the
  // order dependence is corpus/contacts/exact_touch_asymmetry). Two identical
  // hulls at one pose have no side to point from: either normal is right, and
  // both orders give the same contact.
  bool identical = A.vertices().size() == B.vertices().size();
  for (std::size_t k = 0; identical && k < A.vertices().size(); ++k)
    identical = X_WA * A.vertices()[k] == X_WB * B.vertices()[k];
  FUZZ_CHECK(ab.has_value() == ba.has_value());
  if (ab && ba) {
    const Vec3List reversed(ba->points.rbegin(), ba->points.rend());
    FUZZ_CHECK(ab->type == ba->type && ab->gap == ba->gap);
    FUZZ_CHECK(identical ? ab->normal == ba->normal && ab->points == ba->points
                         : ab->normal == -ba->normal && ab->points == reversed);
  }
  return 0;
}
