#pragma once
// Shapes and poses from fuzzer bytes, for the geometry harnesses: boxes (the
// 15-axis fast path) and hulls of a few points (the general SAT), near each
// other so that overlapping, touching and apart pairs are all common.
#include <unpile/geometry/polyhedron.hpp>

#include "fuzz_input.hpp"

#include <stdexcept>

namespace unpile::fuzz {

inline ConvexPolyhedron shape(FuzzInput& in, double scale) {
  if (in.byte() % 2 == 0) {
    const double x = in.logUniform(1e-3, 1.0), y = in.logUniform(1e-3, 1.0);
    return ConvexPolyhedron::box(scale * Vec3(x, y, in.logUniform(1e-3, 1.0)));
  }
  Vec3List points;
  const int n = 4 + in.byte() % 12;
  for (int i = 0; i < n; ++i) points.push_back(in.vec3(scale));
  try {
    return ConvexPolyhedron::hull(points);
  } catch (const std::invalid_argument&) {
    return ConvexPolyhedron::box(Vec3::Constant(scale));
  }
}

inline Isometry3 pose(FuzzInput& in, double scale) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = in.orientation().toRotationMatrix();
  X.translation() = in.vec3(scale);
  return X;
}

}  // namespace unpile::fuzz
