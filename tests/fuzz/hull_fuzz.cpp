// Fuzz harness: convex hulls of 4 to 67 points at scales from 1e-6 to 1e3 m,
// many of them coplanar or repeated (the grid of FuzzInput::symmetric). A hull
// either is refused as flat (std::invalid_argument) or is a closed convex
// polytope that contains every input point and whose support is the maximum.
#include <unpile/geometry/polyhedron.hpp>

#include "fuzz_input.hpp"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  fuzz::FuzzInput in(data, size);
  const int n = 4 + in.byte() % 64;
  const double scale = in.logUniform(1e-6, 1e3);
  Vec3List points;
  for (int i = 0; i < n; ++i) points.push_back(in.vec3(scale));
  ConvexPolyhedron hull;
  try {
    hull = ConvexPolyhedron::hull(points);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  FUZZ_CHECK(hull.volume() > 0.0);
  const long v = static_cast<long>(hull.vertices().size()), e = static_cast<long>(hull.edges().size()),
             f = static_cast<long>(hull.faces().size());
  FUZZ_CHECK(v - e + f == 2);  // Euler: a closed polytope
  const double tolerance = 1e-6 * scale;
  for (const Face& face : hull.faces()) {
    FUZZ_CHECK(std::abs(face.normal.norm() - 1.0) < 1e-9);
    for (const Vec3& p : points) FUZZ_CHECK(face.normal.dot(p) <= face.offset + tolerance);
  }
  for (int k = 0; k < 4; ++k) {
    const Vec3 d = in.vec3(1.0);
    if (d.isZero()) continue;
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : hull.vertices()) best = std::max(best, d.dot(p));
    FUZZ_CHECK(d.dot(hull.vertices()[hull.support(d)]) >= best - 1e-12 * scale);
  }
  return 0;
}
