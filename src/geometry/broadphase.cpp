#include <unpile/geometry/broadphase.hpp>

#include <algorithm>
#include <numeric>

namespace unpile {

std::vector<std::pair<int, int>> overlappingBoxPairs(const std::vector<Aabb>& boxes, double margin) {
  std::vector<std::pair<int, int>> pairs;
  if (boxes.size() < 2) return pairs;

  // Sweep along the axis on which the box centres spread the most.
  Aabb centres;
  for (const Aabb& b : boxes) centres.extend(Vec3(0.5 * (b.min + b.max)));
  int axis = 0;
  (centres.max - centres.min).maxCoeff(&axis);

  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return boxes[a].min[axis] < boxes[b].min[axis] || (boxes[a].min[axis] == boxes[b].min[axis] && a < b);
  });
  for (size_t k = 0; k < order.size(); ++k) {
    const Aabb& a = boxes[order[k]];
    for (size_t m = k + 1; m < order.size(); ++m) {
      const Aabb& b = boxes[order[m]];
      if (b.min[axis] > a.max[axis] + 2.0 * margin) break;
      if (a.overlaps(b, 2.0 * margin)) pairs.emplace_back(std::minmax(order[k], order[m]));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace unpile
