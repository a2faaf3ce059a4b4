#pragma once
// Inter-penetrating object pairs of a scene (broad phase, then exact SAT).
#include <unpile/geometry/sat.hpp>
#include <unpile/scene/scene.hpp>

#include <string>
#include <vector>

namespace unpile {

// Depths at or below this (metres) count as touching, not inter-penetrating.
inline constexpr double kOverlapTolerance = 1e-7;

struct PairOverlap {
  int a = 0, b = 0;         // object indices, a < b
  std::string a_id, b_id;
  Penetration penetration;  // translating a by depth * normal separates the pair
};

// Pairs that overlap deeper than `min_depth`, with each object i translated by
// offsets[i] (empty: the poses as given). Pairs of two static objects are skipped.
std::vector<PairOverlap> findOverlaps(const Scene& scene, const std::vector<Vec3>& offsets = {},
                                      double min_depth = kOverlapTolerance);

}  // namespace unpile
