#include "search_state.hpp"

#include <algorithm>
#include <cmath>

namespace unpile::refine_detail {
namespace {

Aabb shifted(const Aabb& box, const Vec3& t) { return {box.min + t, box.max + t}; }

double sumDepths(const std::vector<StateOverlap>& overlaps) {
  double total = 0.0;
  for (const StateOverlap& o : overlaps) total += o.penetration.depth;
  return total;
}

}  // namespace

OverlapModel::OverlapModel(const Scene& scene) : scene_(scene) {
  for (const SceneObject& o : scene.objects) base_boxes_.push_back(o.aabb());
}

SearchState OverlapModel::initial() const {
  SearchState s;
  s.translations.assign(scene_.objects.size(), Vec3::Zero());
  for (const PairOverlap& o : findOverlaps(scene_)) s.overlaps.push_back({o.a, o.b, o.penetration});
  s.total_depth = sumDepths(s.overlaps);
  return s;
}

SearchState OverlapModel::apply(const SearchState& state, const Action& action) const {
  SearchState next;
  next.translations = state.translations;
  next.translations[action.object] += action.translation;
  const int k = action.object;
  for (const StateOverlap& o : state.overlaps)
    if (o.a != k && o.b != k) next.overlaps.push_back(o);

  const SceneObject& moved = scene_.objects[k];
  Isometry3 X_k = moved.X_WO;
  X_k.pretranslate(next.translations[k]);
  const Aabb box_k = shifted(base_boxes_[k], next.translations[k]);
  for (int j = 0; j < static_cast<int>(scene_.objects.size()); ++j) {
    if (j == k || (moved.is_static && scene_.objects[j].is_static)) continue;
    if (!box_k.overlaps(shifted(base_boxes_[j], next.translations[j]))) continue;
    Isometry3 X_j = scene_.objects[j].X_WO;
    X_j.pretranslate(next.translations[j]);
    const int a = std::min(j, k), b = std::max(j, k);
    const Penetration p = a == k ? penetration(moved.shape, X_k, scene_.objects[j].shape, X_j)
                                 : penetration(scene_.objects[j].shape, X_j, moved.shape, X_k);
    if (p.depth > kOverlapTolerance) next.overlaps.push_back({a, b, p});
  }
  // Keep the pair order canonical so equal states expand identically.
  std::sort(next.overlaps.begin(), next.overlaps.end(),
            [](const StateOverlap& x, const StateOverlap& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  next.total_depth = sumDepths(next.overlaps);
  return next;
}

std::vector<Action> OverlapModel::actions(const SearchState& state) const {
  std::vector<Action> result;
  for (const StateOverlap& o : state.overlaps) {
    const Vec3 mtv = o.penetration.depth * o.penetration.normal;
    if (!scene_.objects[o.a].is_static) result.push_back({o.a, mtv, o.penetration.depth});
    if (!scene_.objects[o.b].is_static) result.push_back({o.b, -mtv, o.penetration.depth});
  }
  return result;
}

std::uint64_t OverlapModel::key(const Translations& t, double quantum) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the quantised coordinates
  for (const Vec3& v : t) {
    for (int i = 0; i < 3; ++i) {
      const auto q = static_cast<std::int64_t>(std::llround(v[i] / quantum));
      h = (h ^ static_cast<std::uint64_t>(q)) * 1099511628211ull;
    }
  }
  return h;
}

}  // namespace unpile::refine_detail
