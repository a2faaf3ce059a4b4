// A* pose refinement, thesis Algorithm 4.2. Unlike the thesis' public code,
// g(s) is kept (so this is A*, not greedy best-first) and the open set is a
// binary heap, not a list scanned for its minimum.
#include "search_state.hpp"
#include "searches.hpp"

#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace unpile::refine_detail {
namespace {

struct OpenEntry {
  double f;
  long order;  // insertion order breaks ties, so runs are deterministic
  int node;
  bool operator>(const OpenEntry& other) const { return f != other.f ? f > other.f : order > other.order; }
};

struct Node {
  SearchState state;
  double g = 0.0;
};

// Better: less total depth left, then less distance travelled.
bool better(const Node& a, const Node& b) {
  return a.state.total_depth != b.state.total_depth ? a.state.total_depth < b.state.total_depth : a.g < b.g;
}

}  // namespace

SearchOutcome aStarSearch(const Scene& scene, const RefineOptions& options) {
  const OverlapModel model(scene);
  std::vector<Node> nodes{{model.initial(), 0.0}};
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  std::unordered_map<std::uint64_t, double> best_g;  // over open and closed states
  std::unordered_set<std::uint64_t> closed;
  long order = 0;
  open.push({nodes[0].state.total_depth, order++, 0});
  best_g[model.key(nodes[0].state.translations, options.position_quantum)] = 0.0;

  int best = 0, expanded = 0;
  while (!open.empty() && expanded < options.max_nodes) {
    const int current = open.top().node;
    open.pop();
    const std::uint64_t current_key = model.key(nodes[current].state.translations, options.position_quantum);
    if (!closed.insert(current_key).second) continue;  // a stale duplicate
    ++expanded;
    if (better(nodes[current], nodes[best])) best = current;
    if (nodes[current].state.overlaps.empty()) break;  // goal: inter-penetration free

    for (const Action& action : model.actions(nodes[current].state)) {
      SearchState next = model.apply(nodes[current].state, action);
      const std::uint64_t key = model.key(next.translations, options.position_quantum);
      const double g = nodes[current].g + action.cost;
      if (closed.count(key)) continue;
      auto [it, inserted] = best_g.try_emplace(key, g);
      if (!inserted && it->second <= g) continue;
      it->second = g;
      nodes.push_back({std::move(next), g});
      const int index = static_cast<int>(nodes.size()) - 1;
      open.push({g + nodes[index].state.total_depth, order++, index});
    }
  }
  return {nodes[best].state.translations, expanded};
}

}  // namespace unpile::refine_detail
