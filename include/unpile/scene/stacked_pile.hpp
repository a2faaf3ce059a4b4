#pragma once
// Deterministic piles of boxes for tests, benchmarks and examples, until
// physics-settled piles exist: columns of boxes standing on the floor of an
// ISO 20-foot container and on each other, filled from the back wall towards
// the door, with a few centimetres between columns so that pose noise of the
// thesis' size (sigma 0.05 m, 5 deg) makes neighbours inter-penetrate.
//
// Other kinds use the same columns (thesis §5.5.1 categories CBX, CYL, BRL, MIX):
// upright cylinders and barrels (diameter in [min_side, max_side], height in
// [min_height, max_height]) stand on each other like the boxes; a lying cylinder
// (axis across the container, diameter in [min_height, max_height], length in
// [min_side, max_side]) rests on a facet, only moves along its axis, and only
// lying cylinders go on top of it, so that every column is at rest.
#include <unpile/scene/pile_kind.hpp>
#include <unpile/scene/scene.hpp>

#include <cstdint>
#include <string>

namespace unpile {

// Stacked piles by kind: boxes "B1".."Bn" (the original piles, unchanged),
// upright and lying cylinders "C<k>", upright barrels "R<k>", or a mix.
struct StackedPileOptions {
  int boxes = 20;                               // number of objects, whatever their kind
  std::uint64_t seed = 1;
  double min_side = 0.40, max_side = 0.65;      // m, footprint sides (diameters of upright round objects)
  double min_height = 0.30, max_height = 0.60;  // m
  double cell = 0.72;                           // m, column pitch
  int max_per_column = 3;
  double mass_min = 5.0, mass_max = 30.0;       // kg, bounds written to each object
  PileKind kind = PileKind::kBox;
  int segments = 36;                            // polygon sides of cylinders and barrels
  double barrel_bulge = 1.2;                    // barrel radius at mid height over its end radius
  double lying_fraction = 0.25;                 // chance that a cylinder lies (its column continues lying)
  // m, largest random offset of an object from its column's axis (x and y; lying
  // cylinders only along theirs). With 0 and min_side = max_side = cell the
  // columns touch: a packed pile whose objects also press on their neighbours.
  double jitter = 0.03;
};

// Container walls first, then the objects (all movable), numbered in placement
// order; with kind = kBox the same scene, byte for byte, as before kinds existed.
// Columns fill the floor from the back wall; more objects than the floor's
// columns hold go on top of those columns. Throws std::invalid_argument when the
// objects do not fit under the container's ceiling.
Scene stackedBoxPile(const StackedPileOptions& options);

}  // namespace unpile
