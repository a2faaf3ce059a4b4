#pragma once
// Broad phase: the pairs of boxes that overlap, by sort-and-sweep along the axis
// of largest spread, so a 1000-object scene does not test all pairs.
#include <unpile/geometry/polyhedron.hpp>

#include <utility>
#include <vector>

namespace unpile {

// Index pairs (i < j) of boxes that overlap when grown by `margin` on each side,
// sorted by (i, j) so that callers iterate deterministically.
std::vector<std::pair<int, int>> overlappingBoxPairs(const std::vector<Aabb>& boxes, double margin = 0.0);

}  // namespace unpile
