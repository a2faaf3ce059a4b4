#pragma once
// Deterministic piles of boxes for tests, benchmarks and examples, until
// physics-settled piles exist: columns of boxes standing on the floor of an
// ISO 20-foot container and on each other, filled from the back wall towards
// the door, with a few centimetres between columns so that pose noise of the
// thesis' size (sigma 0.05 m, 5 deg) makes neighbours inter-penetrate.
#include <unpile/scene/scene.hpp>

#include <cstdint>

namespace unpile {

struct StackedPileOptions {
  int boxes = 20;
  std::uint64_t seed = 1;
  double min_side = 0.40, max_side = 0.65;      // m, footprint sides
  double min_height = 0.30, max_height = 0.60;  // m
  double cell = 0.72;                           // m, column pitch
  int max_per_column = 3;
  double mass_min = 5.0, mass_max = 30.0;       // kg, bounds written to each box
};

// Container walls first, then boxes "B1".."Bn" (all movable).
Scene stackedBoxPile(const StackedPileOptions& options);

}  // namespace unpile
