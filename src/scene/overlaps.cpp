#include <unpile/geometry/broadphase.hpp>
#include <unpile/scene/overlaps.hpp>

namespace unpile {

std::vector<PairOverlap> findOverlaps(const Scene& scene, const std::vector<Vec3>& offsets, double min_depth) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<Isometry3> poses(n);
  std::vector<Aabb> boxes(n);
  for (int i = 0; i < n; ++i) {
    poses[i] = scene.objects[i].X_WO;
    if (!offsets.empty()) poses[i].pretranslate(offsets[i]);
    boxes[i] = scene.objects[i].shape.aabb(poses[i]);
  }
  std::vector<PairOverlap> result;
  for (auto [a, b] : overlappingBoxPairs(boxes)) {
    if (scene.objects[a].is_static && scene.objects[b].is_static) continue;
    const Penetration p = penetration(scene.objects[a].shape, poses[a], scene.objects[b].shape, poses[b]);
    if (p.depth > min_depth) result.push_back({a, b, scene.objects[a].id, scene.objects[b].id, p});
  }
  return result;
}

}  // namespace unpile
