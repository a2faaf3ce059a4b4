#include <unpile/refine/refine.hpp>
#include <unpile/scene/overlaps.hpp>

#include "searches.hpp"

#include <chrono>
#include <stdexcept>

namespace unpile {

std::string toString(RefineMethod method) {
  switch (method) {
    case RefineMethod::kAStar: return "astar";
    case RefineMethod::kDls: return "dls";
    case RefineMethod::kSlp: return "slp";
    case RefineMethod::kAuto: return "auto";
  }
  return "?";
}

RefineMethod refineMethodFromString(const std::string& name) {
  for (RefineMethod m : {RefineMethod::kAStar, RefineMethod::kDls, RefineMethod::kSlp, RefineMethod::kAuto})
    if (toString(m) == name) return m;
  throw std::invalid_argument("unknown refinement method '" + name + "' (astar, dls, slp, auto)");
}

Scene applyTranslations(const Scene& scene, const std::vector<Vec3>& translations) {
  Scene moved = scene;
  for (size_t i = 0; i < moved.objects.size(); ++i) moved.objects[i].X_WO.pretranslate(translations[i]);
  return moved;
}

namespace {

// kAuto tries DLS first on scenes with at most this many overlapping pairs; on
// more, each DLS expansion (a SAT query per pair and child) costs more than SLP.
constexpr int kAutoDlsMaxOverlaps = 16;

bool overlapFree(const Scene& scene, const std::vector<Vec3>& translations) {
  return findOverlaps(scene, translations).empty();
}

}  // namespace

RefineResult refine(const Scene& scene, const RefineOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const int initial_overlaps = static_cast<int>(findOverlaps(scene).size());
  refine_detail::SearchOutcome outcome;
  RefineMethod method = options.method;
  if (method == RefineMethod::kAuto) {
    method = RefineMethod::kSlp;
    if (initial_overlaps <= kAutoDlsMaxOverlaps) {
      RefineOptions at_once = options;  // about one move per overlapping pair, little backing up
      at_once.max_nodes = 2 * initial_overlaps + 1;
      at_once.max_depth = at_once.max_nodes;
      outcome = refine_detail::depthLimitedSearch(scene, at_once);
      if (overlapFree(scene, outcome.translations)) method = RefineMethod::kDls;
    }
    if (method == RefineMethod::kSlp) outcome = refine_detail::sequentialLinearProgramming(scene, options);
  } else {
    switch (method) {
      case RefineMethod::kAStar: outcome = refine_detail::aStarSearch(scene, options); break;
      case RefineMethod::kDls: outcome = refine_detail::depthLimitedSearch(scene, options); break;
      case RefineMethod::kSlp: outcome = refine_detail::sequentialLinearProgramming(scene, options); break;
      case RefineMethod::kAuto: break;
    }
  }
  RefineResult result;
  if (options.settle) {
    const refine_detail::SettleOutcome settled = refine_detail::settleDown(scene, outcome.translations);
    result.settle_lps = settled.lps;
    result.settle_complete = settled.complete;
    result.lp_failures += settled.lp_failures;
    result.unsupported = settled.unsupported;
    for (int i : settled.unsupported) result.unsupported_ids.push_back(scene.objects[i].id);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.method = method;
  result.nodes = outcome.nodes;
  result.lp_failures += outcome.lp_failures;
  result.translations = std::move(outcome.translations);
  for (size_t i = 0; i < result.translations.size(); ++i) {
    if (scene.objects[i].is_static && !result.translations[i].isZero())
      throw std::logic_error("refinement moved static object " + scene.objects[i].id);
    result.total_translation += result.translations[i].norm();
  }
  result.initial_overlaps = initial_overlaps;
  const std::vector<PairOverlap> left = findOverlaps(scene, result.translations);
  result.remaining_overlaps = static_cast<int>(left.size());
  for (const PairOverlap& o : left) result.remaining_depth += o.penetration.depth;
  result.success = left.empty();
  return result;
}

}  // namespace unpile
