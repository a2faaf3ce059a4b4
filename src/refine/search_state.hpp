#pragma once
// What A* and depth-limited search share: states as per-object translations,
// the actions of Definition 4.2, and incremental overlap updates (an action
// moves one object, so only that object's pairs are tested again).
#include <unpile/refine/refine.hpp>
#include <unpile/scene/overlaps.hpp>

#include <cstdint>
#include <vector>

namespace unpile::refine_detail {

using Translations = std::vector<Vec3>;

struct Action {
  int object = 0;
  Vec3 translation = Vec3::Zero();
  double cost = 0.0;  // the depth of penetration the action resolves, DOP(a)
};

// An overlapping pair of a search state: PairOverlap without the ids, which
// every expanded state would copy.
struct StateOverlap {
  int a = 0, b = 0;  // object indices, a < b
  Penetration penetration;
};

struct SearchState {
  Translations translations;
  std::vector<StateOverlap> overlaps;
  double total_depth = 0.0;  // h(s) of eq. 4.2
};

class OverlapModel {
 public:
  explicit OverlapModel(const Scene& scene);

  SearchState initial() const;
  SearchState apply(const SearchState& state, const Action& action) const;
  // Definition 4.2: each overlapping pair offers moving either object along its
  // MTV (the first by +MTV, the second by -MTV); static objects offer nothing.
  std::vector<Action> actions(const SearchState& state) const;
  // Hash key of the translations quantised to `quantum` metres.
  std::uint64_t key(const Translations& t, double quantum) const;

 private:
  const Scene& scene_;
  std::vector<Aabb> base_boxes_;
};

}  // namespace unpile::refine_detail
