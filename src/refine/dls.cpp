// Depth-limited search pose refinement, thesis Algorithm 4.3, iteratively
// rather than recursively so a depth of 1000 cannot exhaust the stack.
// Children are tried in order of least remaining total depth (the thesis leaves
// the order open; this is what makes a single deep branch find a goal), and a
// state already on the current path is not entered again (Fig. 4.2's back-move).
#include "search_state.hpp"
#include "searches.hpp"

#include <algorithm>
#include <unordered_set>

namespace unpile::refine_detail {
namespace {

struct Frame {
  SearchState state;
  std::uint64_t key = 0;
  std::vector<SearchState> children;  // sorted, best first
  size_t next_child = 0;
};

}  // namespace

SearchOutcome depthLimitedSearch(const Scene& scene, const RefineOptions& options) {
  const OverlapModel model(scene);
  auto expand = [&](const SearchState& state) {
    std::vector<SearchState> children;
    for (const Action& action : model.actions(state)) children.push_back(model.apply(state, action));
    std::stable_sort(children.begin(), children.end(),
                     [](const SearchState& a, const SearchState& b) { return a.total_depth < b.total_depth; });
    return children;
  };

  SearchState initial = model.initial();
  SearchState best = initial;
  std::vector<Frame> path;
  std::unordered_set<std::uint64_t> on_path;
  int visited = 1;
  const std::uint64_t initial_key = model.key(initial.translations, options.position_quantum);
  path.push_back({initial, initial_key, expand(initial), 0});
  on_path.insert(initial_key);
  if (initial.overlaps.empty()) return {initial.translations, visited, 0};

  while (!path.empty() && visited < options.max_nodes) {
    Frame& top = path.back();
    const bool at_limit = static_cast<int>(path.size()) > options.max_depth;
    if (at_limit || top.next_child >= top.children.size()) {  // cutoff or exhausted: back up
      on_path.erase(top.key);
      path.pop_back();
      continue;
    }
    SearchState child = std::move(top.children[top.next_child++]);
    const std::uint64_t key = model.key(child.translations, options.position_quantum);
    if (on_path.count(key)) continue;
    ++visited;
    if (child.total_depth < best.total_depth) best = child;
    if (child.overlaps.empty()) return {child.translations, visited, 0};
    std::vector<SearchState> grandchildren = expand(child);
    on_path.insert(key);
    path.push_back({std::move(child), key, std::move(grandchildren), 0});
  }
  return {best.translations, visited, 0};
}

}  // namespace unpile::refine_detail
