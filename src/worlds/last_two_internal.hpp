#pragma once
// The last two objects of an enumeration inserted together, so that the
// consistent worlds of the last level are summed by set operations instead of
// being visited one by one (at N = 8 the last level holds 643 million worlds).
//
// Objects a = k and b = k + 1 go into a consistent world r of objects 0..k-1.
// Restricted to 0..k-1, each of them is one of the consistent insertions C into r
// (insertion_internal.hpp). Which pairs (x, y) of C go together depends only on
// the triples of eq. 5.20 holding both a and b, with x = (Dx, Ux) for a and
// y = (Dy, Uy) for b:
//   neither supports the other:  Ux and Dy disjoint, Uy and Dx disjoint;
//   a supports b only:           Dx in Dy, Uy in Ux, Uy and Dx disjoint;
//   b supports a only:           the same with x and y swapped;
//   each supports the other:     x = y.
// The first relation is symmetric in (x, y) and the second is the third
// transposed, which lets a sum over either object be read off the other's rows.
#include "insertion_internal.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <stdexcept>

namespace unpile::worlds_internal {

// A subset of C as a bit set. The antichain of 6 objects has the most
// insertions of any consistent world of k <= kMaxExactObjects - 2 objects (as
// measured over all of them):
// 2 * 2^6 - 1 + 6 = 133 (every down set or up set alone, or joining one object).
inline constexpr int kInsertionWords = 3;
inline constexpr int kMaxInsertions = 64 * kInsertionWords;

struct InsertionSet {  // no member initialiser, so that tables of them are filled, not cleared first
  std::array<std::uint64_t, kInsertionWords> words;

  void add(int x) { words[x / 64] |= std::uint64_t{1} << (x % 64); }
  int count() const {
    int count = 0;
    for (std::uint64_t w : words) count += std::popcount(w);
    return count;
  }
  friend InsertionSet operator|(const InsertionSet& p, const InsertionSet& q) {
    return {{p.words[0] | q.words[0], p.words[1] | q.words[1], p.words[2] | q.words[2]}};
  }
  friend InsertionSet operator&(const InsertionSet& p, const InsertionSet& q) {
    return {{p.words[0] & q.words[0], p.words[1] & q.words[1], p.words[2] & q.words[2]}};
  }
  friend InsertionSet operator~(const InsertionSet& p) { return {{~p.words[0], ~p.words[1], ~p.words[2]}}; }
};

class InsertionPairs {
 public:
  InsertionPairs(const Relation& r, int k) : k_(k) {
    PerObject in_down{}, in_up{};  // in_down[z]: the x whose down set holds z
    forEachInsertion(r, k, [&](std::uint64_t D, std::uint64_t U) {
      if (size_ == kMaxInsertions) throw std::logic_error("more consistent insertions than InsertionPairs holds");
      down_[size_] = D;
      up_[size_] = U;
      for (std::uint64_t m = D; m; m &= m - 1) in_down[std::countr_zero(m)].add(size_);
      for (std::uint64_t m = U; m; m &= m - 1) in_up[std::countr_zero(m)].add(size_);
      all_.add(size_);
      ++size_;
    });
    // Over every set S of objects at once, each from S without its lowest object.
    down_meets_[0] = up_meets_[0] = InsertionSet{};
    down_holds_[0] = up_holds_[0] = all_;
    for (std::size_t set = 1; set < (std::size_t{1} << k); ++set) {
      const std::size_t rest = set & (set - 1);
      const int z = std::countr_zero(set);
      down_meets_[set] = down_meets_[rest] | in_down[z];
      up_meets_[set] = up_meets_[rest] | in_up[z];
      down_holds_[set] = down_holds_[rest] & in_down[z];
      up_holds_[set] = up_holds_[rest] & in_up[z];
    }
  }

  int size() const { return size_; }
  std::uint64_t down(int x) const { return down_[x]; }  // the objects that support the inserted one
  std::uint64_t up(int x) const { return up_[x]; }      // the objects it supports

  // The y that b may take when a takes x and neither supports the other.
  InsertionSet unrelated(int x) const { return all_ & ~(down_meets_[up_[x]] | up_meets_[down_[x]]); }
  // The y that b may take when a takes x and a supports b only.
  InsertionSet aSupportsB(int x) const { return down_holds_[down_[x]] & ~up_meets_[others(up_[x] & ~down_[x])]; }
  // The y that b may take when a takes x and b supports a only.
  InsertionSet bSupportsA(int x) const { return up_holds_[up_[x]] & ~down_meets_[others(down_[x] & ~up_[x])]; }

 private:
  using PerObject = std::array<InsertionSet, kMaxExactObjects>;
  using PerObjectSet = std::array<InsertionSet, std::size_t{1} << (kMaxExactObjects - 2)>;

  std::uint64_t others(std::uint64_t objects) const { return ((std::uint64_t{1} << k_) - 1) & ~objects; }

  int k_;
  int size_ = 0;
  std::array<std::uint64_t, kMaxInsertions> down_, up_;
  InsertionSet all_{};
  // Indexed by a set S of the objects 0..k-1: the x whose down (up) set meets S,
  // and the x whose down (up) set holds all of S.
  PerObjectSet down_meets_, up_meets_, down_holds_, up_holds_;
};

}  // namespace unpile::worlds_internal
