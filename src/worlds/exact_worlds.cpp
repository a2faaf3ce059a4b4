// Exact sums over the consistent worlds: one pass of the insertion backtracking
// (insertion_internal.hpp) that carries each partial world's probability down and
// returns the sum over its completions up, so that an insertion's contribution to
// the marginals (prefix x insertion x completions) is added once per tree node
// instead of once per world and pair. The last two objects are inserted together
// (last_two_internal.hpp), so the last level's worlds are summed by rows of set
// bits and never visited one by one.
#include <unpile/worlds/support_marginals.hpp>

#include <unpile/core/error.hpp>

#include "insertion_internal.hpp"
#include "last_two_internal.hpp"

#include <algorithm>
#include <array>
#include <bit>

namespace unpile {
namespace {

using worlds_internal::forEachInsertion;
using worlds_internal::InsertionPairs;
using worlds_internal::InsertionSet;
using worlds_internal::kMaxInsertions;
using worlds_internal::Relation;

constexpr std::size_t kSubsets = std::size_t{1} << (kMaxExactObjects - 1);

// The weights of the insertions C of one level summed over sets of C, four
// members at a time: a table of the 16 subsets of each group of four, so that a
// sum over a set costs |C|/4 look-ups instead of a chain of one add per member.
class SetSums {
 public:
  struct Sums {  // no member initialisers: the table is filled, not cleared, on every call
    double a, b;  // of the weights of a and of b
    std::uint64_t members;
  };

  SetSums(const std::array<double, kMaxInsertions>& wa, const std::array<double, kMaxInsertions>& wb, int size)
      : groups_((size + 3) / 4) {
    for (int g = 0; g < groups_; ++g) {
      table_[g][0] = Sums{};
      for (int s = 1; s < 16; ++s) {
        const int y = 4 * g + std::countr_zero(static_cast<unsigned>(s));
        const Sums& rest = table_[g][s & (s - 1)];
        table_[g][s] = y < size ? Sums{rest.a + wa[y], rest.b + wb[y], rest.members + 1} : rest;
      }
    }
  }

  Sums over(const InsertionSet& set) const {
    Sums even{}, odd{};  // two chains of adds, not one
    for (int g = 0; g < groups_; g += 2) {
      const Sums& e = table_[g][group(set, g)];
      even.a += e.a;
      even.b += e.b;
      even.members += e.members;
      if (g + 1 == groups_) break;
      const Sums& o = table_[g + 1][group(set, g + 1)];
      odd.a += o.a;
      odd.b += o.b;
      odd.members += o.members;
    }
    return {even.a + odd.a, even.b + odd.b, even.members + odd.members};
  }

 private:
  static unsigned group(const InsertionSet& set, int g) { return (set.words[g / 16] >> (4 * (g % 16))) & 15U; }

  int groups_;
  std::array<std::array<Sums, 16>, kMaxInsertions / 4> table_;
};

class ExactSum {
 public:
  explicit ExactSum(const SupportMatrix& m) : n_(m.n) {
    // Each pair's two values are scaled by the likelier one's probability, so the
    // likeliest world has weight near 1 and no product of 56 factors underflows
    // while a world of any weight is left; the scale cancels in the normalisation.
    // The last object's tables leave out the pair it makes with the one before,
    // whose four values sumLastTwo multiplies in for each relation of the two.
    for (int k = 0; k < n_; ++k) {
      const int before = k + 1 == n_ ? k - 1 : k;
      for (std::size_t s = 0; s < (std::size_t{1} << before); ++s) {
        double d = 1.0, u = 1.0;
        for (int y = 0; y < before; ++y) {
          d *= scaled(m(y, k), (s >> y) & 1U);
          u *= scaled(m(k, y), (s >> y) & 1U);
        }
        supporters_weight_[k][s] = d;
        supported_weight_[k][s] = u;
      }
    }
    if (n_ >= 2)
      for (bool holds : {false, true}) {
        last_supports_next_[holds] = scaled(m(n_ - 2, n_ - 1), holds);
        next_supports_last_[holds] = scaled(m(n_ - 1, n_ - 2), holds);
      }
  }

  // The sum over every completion of `r` (objects 0..k-1 placed) of the product of
  // the insertions' weights; `prefix` is the weight of r itself.
  double sum(const Relation& r, int k, double prefix) {
    if (k + 2 == n_) return sumLastTwo(r, k, prefix);
    double total = 0.0;
    forEachInsertion(r, k, [&](std::uint64_t D, std::uint64_t U) {
      const double w = supporters_weight_[k][D] * supported_weight_[k][U];
      Relation next = r;
      next.insert(k, D, U);
      const double completions = sum(next, k + 1, prefix * w);
      const double mass = prefix * w * completions;
      supporters_mass_[k][D] += mass;
      supported_mass_[k][U] += mass;
      total += w * completions;
    });
    return total;
  }

  // Objects a = k and b = k + 1 = n - 1 into r: for each insertion x of a, the
  // insertions of b that go with it under each of the four relations between a
  // and b, summed as sets of C (last_two_internal.hpp). b's masses come from the
  // same rows, the relations being symmetric or each other's transpose.
  double sumLastTwo(const Relation& r, int k, double prefix) {
    const InsertionPairs c(r, k);
    const int b = k + 1;
    const std::uint64_t a_bit = std::uint64_t{1} << k;
    std::array<double, kMaxInsertions> wa, wb;  // x's weight for a, and for b without the pairs of a and b
    for (int x = 0; x < c.size(); ++x) {
      wa[x] = supporters_weight_[k][c.down(x)] * supported_weight_[k][c.up(x)];
      wb[x] = supporters_weight_[b][c.down(x)] * supported_weight_[b][c.up(x)];
    }
    // Eq. 5.19's factors of the pairs (a, b) and (b, a) under each relation of the two.
    const double pair_none = last_supports_next_[false] * next_supports_last_[false];
    const double pair_ab = last_supports_next_[true] * next_supports_last_[false];
    const double pair_ba = last_supports_next_[false] * next_supports_last_[true];
    const double pair_mutual = last_supports_next_[true] * next_supports_last_[true];
    const SetSums set_sums(wa, wb, c.size());
    const auto sums = [&](const InsertionSet& set) {
      const SetSums::Sums s = set_sums.over(set);
      worlds_ += s.members;
      return s;
    };
    double total = 0.0;
    for (int x = 0; x < c.size(); ++x) {
      const SetSums::Sums none = sums(c.unrelated(x)), ab = sums(c.aSupportsB(x)), ba = sums(c.bSupportsA(x));
      ++worlds_;  // b = x, supporting each other
      const double completions = pair_none * none.b + pair_ab * ab.b + pair_ba * ba.b + pair_mutual * wb[x];
      const double a_mass = prefix * wa[x] * completions;
      supporters_mass_[k][c.down(x)] += a_mass;
      supported_mass_[k][c.up(x)] += a_mass;
      // b takes x: a takes a y of the same rows, read the other way round.
      const double b_mass = prefix * wb[x];
      supporters_mass_[b][c.down(x)] += b_mass * (pair_none * none.a + pair_ba * ab.a);
      supported_mass_[b][c.up(x)] += b_mass * (pair_none * none.a + pair_ab * ba.a);
      supporters_mass_[b][c.down(x) | a_bit] += b_mass * (pair_ab * ba.a + pair_mutual * wa[x]);
      supported_mass_[b][c.up(x) | a_bit] += b_mass * (pair_ba * ab.a + pair_mutual * wa[x]);
      total += wa[x] * completions;
    }
    return total;
  }

  // Marginals from the masses of each object's supporter and supported sets.
  std::vector<double> marginals(double z) const {
    std::vector<double> marginal(static_cast<std::size_t>(n_) * n_, 0.0);
    for (int k = 0; k < n_; ++k)
      for (std::size_t s = 0; s < (std::size_t{1} << k); ++s)
        for (int y = 0; y < k; ++y)
          if ((s >> y) & 1U) {
            marginal[static_cast<std::size_t>(y) * n_ + k] += supporters_mass_[k][s] / z;
            marginal[static_cast<std::size_t>(k) * n_ + y] += supported_mass_[k][s] / z;
          }
    return marginal;
  }

  // The consistent worlds summed.
  std::uint64_t worlds() const { return worlds_; }

 private:
  static double scaled(double p, bool holds) { return (holds ? p : 1.0 - p) / std::max(p, 1.0 - p); }

  int n_;
  std::array<std::array<double, kSubsets>, kMaxExactObjects> supporters_weight_{}, supported_weight_{};
  std::array<std::array<double, kSubsets>, kMaxExactObjects> supporters_mass_{}, supported_mass_{};
  std::array<double, 2> last_supports_next_{}, next_supports_last_{};  // pair (n-2, n-1) and (n-1, n-2)
  std::uint64_t worlds_ = 0;
};

}  // namespace

WorldSummary exactWorlds(const SupportMatrix& probabilities) {
  checkSupportMatrix(probabilities);
  const int n = probabilities.n;
  if (n > kMaxExactObjects)
    throw InputError("", "", "objects", "exact sums over possible worlds take at most " +
                                            std::to_string(kMaxExactObjects) + " objects, not " + std::to_string(n));
  WorldSummary s;
  s.method = WorldMethod::kExact;
  s.expected_cost.assign(n, 0.0);
  s.marginal.assign(static_cast<std::size_t>(n) * n, 0.0);
  s.worlds = 1;
  if (n < 2) return s;
  ExactSum sum(probabilities);
  const double z = sum.sum(Relation{}, 0, 1.0);
  s.worlds = sum.worlds();
  if (!(z > 0.0))
    throw InputError("", "", "p", "the support probabilities give every consistent world probability 0 "
                                  "(certainties that contradict transitivity)");
  s.marginal = sum.marginals(z);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.expected_cost[i] += s.marginal[static_cast<std::size_t>(i) * n + j];
  return s;
}

}  // namespace unpile
