#pragma once
// The backtracking behind every enumeration of consistent worlds: a consistent
// world of objects 0..k is a consistent world of 0..k-1 plus the way object k is
// inserted, (D, U) = (the objects that support k, the objects k supports), and
// that restriction is unique. An insertion keeps the world transitive over
// distinct triples (eq. 5.20) exactly when
//   D is closed downwards (z supports d in D  =>  z in D),
//   U is closed upwards   (u in U supports z  =>  z in U),
//   every d in D supports every u in U other than itself,
// so only consistent worlds are ever built, never 2^(N(N-1)) vectors filtered.
#include <unpile/worlds/possible_worlds.hpp>

#include <array>
#include <bit>
#include <cstdint>

namespace unpile::worlds_internal {

// A consistent world of the first k objects, both ways round.
struct Relation {
  std::array<std::uint64_t, kMaxExactObjects> supported{};   // bit j of supported[i]: SUPP(i, j)
  std::array<std::uint64_t, kMaxExactObjects> supporters{};  // bit i of supporters[j]: SUPP(i, j)

  // Adds object k with supporters D and supported objects U.
  void insert(int k, std::uint64_t D, std::uint64_t U) {
    supporters[k] = D;
    supported[k] = U;
    for (std::uint64_t m = D; m; m &= m - 1) supported[std::countr_zero(m)] |= std::uint64_t{1} << k;
    for (std::uint64_t m = U; m; m &= m - 1) supporters[std::countr_zero(m)] |= std::uint64_t{1} << k;
  }
};

// At most 2^(kMaxExactObjects - 1) closed sets of the k <= 7 objects already placed.
struct SetList {
  std::array<std::uint64_t, std::size_t{1} << (kMaxExactObjects - 1)> sets;
  int size = 0;
};

// Every subset S of `all` such that j in S implies with[j] in S and j not in S
// implies without[j] not in S (both relations transitive): decided on the lowest
// undecided object, each choice propagated at once, so a dead end costs one test.
inline void closedSets(std::uint64_t all, std::uint64_t in, std::uint64_t out, const std::uint64_t* with,
                       const std::uint64_t* without, SetList& list) {
  const std::uint64_t undecided = all & ~(in | out);
  if (!undecided) {
    list.sets[list.size++] = in;
    return;
  }
  const int j = std::countr_zero(undecided);
  const std::uint64_t bit = std::uint64_t{1} << j;
  if (const std::uint64_t in2 = in | bit | with[j]; !(in2 & out)) closedSets(all, in2, out, with, without, list);
  if (const std::uint64_t out2 = out | bit | without[j]; !(out2 & in)) closedSets(all, in, out2, with, without, list);
}

// Calls visit(D, U) for every consistent way to insert object k into `r`.
template <class Visit>
void forEachInsertion(const Relation& r, int k, Visit&& visit) {
  const std::uint64_t all = (std::uint64_t{1} << k) - 1;
  SetList down, up;
  closedSets(all, 0, 0, r.supporters.data(), r.supported.data(), down);  // D: with its supporters
  closedSets(all, 0, 0, r.supported.data(), r.supporters.data(), up);    // U: with what it supports
  for (int a = 0; a < down.size; ++a) {
    const std::uint64_t D = down.sets[a];
    std::uint64_t below_all = all;  // the objects every d in D supports (or is)
    for (std::uint64_t m = D; m; m &= m - 1) {
      const int d = std::countr_zero(m);
      below_all &= r.supported[d] | (std::uint64_t{1} << d);
    }
    for (int b = 0; b < up.size; ++b)
      if (!(up.sets[b] & ~below_all)) visit(D, up.sets[b]);
  }
}

}  // namespace unpile::worlds_internal
