#pragma once
// Named geometric tolerances (metres or dimensionless sines of angles).

namespace unpile {

// Two unit axes are treated as the same separating axis when the sine of the
// angle between them is below this: the skipped sliver facets of the Minkowski
// difference change the depth by at most (edge length) * this.
inline constexpr double kParallelAxisSine = 1e-9;

// A cross product of edge directions shorter than this is a parallel pair and
// gives no separating axis of its own (its facet is covered by face normals).
inline constexpr double kParallelEdgeSine = 1e-8;

// Hulls with at most this many vertices are scanned directly for their support
// point; larger ones are hill-climbed over the vertex graph.
inline constexpr int kSupportScanLimit = 24;

}  // namespace unpile
