#pragma once
// The three refinement searches behind refine(); each returns the translations
// of the best state it reached and how many nodes (or LPs) it used.
#include <unpile/refine/refine.hpp>

namespace unpile::refine_detail {

// m, left between pairs that overlapped when the searches separate them.
inline constexpr double kClearance = 1e-8;

struct SearchOutcome {
  std::vector<Vec3> translations;
  int nodes = 0;
  int lp_failures = 0;  // LPs CLP could not solve (slp); each kept the point it started from
};

SearchOutcome aStarSearch(const Scene& scene, const RefineOptions& options);
SearchOutcome depthLimitedSearch(const Scene& scene, const RefineOptions& options);
SearchOutcome sequentialLinearProgramming(const Scene& scene, const RefineOptions& options);

struct SettleOutcome {
  int lps = 0;
  bool complete = false;         // nothing moved in the last LP (else the round limit stopped it)
  int lp_failures = 0;           // LPs CLP could not solve; each moved nothing
  std::vector<int> unsupported;  // movable objects with no static object below within kSettleReach
};

// Lowers every grounded movable object straight down until it rests on
// something, without creating overlaps.
SettleOutcome settleDown(const Scene& scene, std::vector<Vec3>& translations);

}  // namespace unpile::refine_detail
