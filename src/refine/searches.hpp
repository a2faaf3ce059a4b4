#pragma once
// The three refinement searches behind refine(); each returns the translations
// of the best state it reached and how many nodes (or LPs) it used.
#include <unpile/refine/refine.hpp>

namespace unpile::refine_detail {

struct SearchOutcome {
  std::vector<Vec3> translations;
  int nodes = 0;
};

SearchOutcome aStarSearch(const Scene& scene, const RefineOptions& options);
SearchOutcome depthLimitedSearch(const Scene& scene, const RefineOptions& options);
SearchOutcome sequentialLinearProgramming(const Scene& scene, const RefineOptions& options);

// Lowers every movable object straight down until it rests on something, without
// creating overlaps; returns the LPs solved.
int settleDown(const Scene& scene, std::vector<Vec3>& translations);

}  // namespace unpile::refine_detail
