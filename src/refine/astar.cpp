// A* pose refinement, thesis Algorithm 4.2. Unlike the thesis' public code,
// g(s) is kept (so this is A*, not greedy best-first) and the open set is a
// binary heap, not a list scanned for its minimum. Only expanded states are
// stored whole; the open set holds (parent, action) and a child's state is
// rebuilt when it is expanded, so memory grows with --max-nodes times the size
// of one state, not with every child generated (150 overlapping boxes offer
// thousands of children per expansion).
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
  int parent;  // expanded node the action applies to; -1 for the initial state
  Action action;
  double g;
  std::uint64_t key;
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
  const SearchState initial = model.initial();
  std::vector<Node> expanded_nodes;  // closed states, in expansion order
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  std::unordered_map<std::uint64_t, double> best_g;  // over open and closed states
  std::unordered_set<std::uint64_t> closed;
  long order = 0;
  const std::uint64_t initial_key = model.key(initial.translations, options.position_quantum);
  open.push({initial.total_depth, order++, -1, Action{}, 0.0, initial_key});
  best_g[initial_key] = 0.0;

  int best = -1;
  while (!open.empty() && static_cast<int>(expanded_nodes.size()) < options.max_nodes) {
    const OpenEntry entry = open.top();
    open.pop();
    if (!closed.insert(entry.key).second) continue;  // a stale duplicate
    expanded_nodes.push_back(
        {entry.parent < 0 ? initial : model.apply(expanded_nodes[entry.parent].state, entry.action), entry.g});
    const int current = static_cast<int>(expanded_nodes.size()) - 1;
    if (best < 0 || better(expanded_nodes[current], expanded_nodes[best])) best = current;
    if (expanded_nodes[current].state.overlaps.empty()) break;  // goal: inter-penetration free

    for (const Action& action : model.actions(expanded_nodes[current].state)) {
      const SearchState next = model.apply(expanded_nodes[current].state, action);
      const std::uint64_t key = model.key(next.translations, options.position_quantum);
      const double g = expanded_nodes[current].g + action.cost;
      if (closed.count(key)) continue;
      auto [it, inserted] = best_g.try_emplace(key, g);
      if (!inserted && it->second <= g) continue;
      it->second = g;
      open.push({g + next.total_depth, order++, current, action, g, key});
    }
  }
  if (best < 0) return {initial.translations, 0, 0};  // a budget of no nodes
  return {expanded_nodes[best].state.translations, static_cast<int>(expanded_nodes.size()), 0};
}

}  // namespace unpile::refine_detail
