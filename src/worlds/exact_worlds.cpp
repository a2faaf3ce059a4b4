// Exact sums over the consistent worlds: one pass of the insertion backtracking
// (insertion_internal.hpp) that carries each partial world's probability down and
// returns the sum over its completions up, so that an insertion's contribution to
// the marginals (prefix x insertion x completions) is added once per tree node
// instead of once per world and pair.
#include <unpile/worlds/support_marginals.hpp>

#include <unpile/core/error.hpp>

#include "insertion_internal.hpp"

#include <algorithm>
#include <array>
#include <bit>

namespace unpile {
namespace {

using worlds_internal::forEachInsertion;
using worlds_internal::Relation;

constexpr std::size_t kSubsets = std::size_t{1} << (kMaxExactObjects - 1);

class ExactSum {
 public:
  explicit ExactSum(const SupportMatrix& m) : n_(m.n) {
    // Each pair's two values are scaled by the likelier one's probability, so the
    // likeliest world has weight near 1 and no product of 56 factors underflows
    // while a world of any weight is left; the scale cancels in the normalisation.
    for (int k = 0; k < n_; ++k)
      for (std::size_t s = 0; s < (std::size_t{1} << k); ++s) {
        double d = 1.0, u = 1.0;
        for (int y = 0; y < k; ++y) {
          d *= scaled(m(y, k), (s >> y) & 1U);
          u *= scaled(m(k, y), (s >> y) & 1U);
        }
        supporters_weight_[k][s] = d;
        supported_weight_[k][s] = u;
      }
  }

  // The sum over every completion of `r` (objects 0..k-1 placed) of the product of
  // the insertions' weights; `prefix` is the weight of r itself.
  double sum(const Relation& r, int k, double prefix) {
    double total = 0.0;
    forEachInsertion(r, k, [&](std::uint64_t D, std::uint64_t U) {
      const double w = supporters_weight_[k][D] * supported_weight_[k][U];
      double completions = 1.0;
      if (k + 1 < n_) {
        Relation next = r;
        next.insert(k, D, U);
        completions = sum(next, k + 1, prefix * w);
      } else {
        ++worlds_;
      }
      const double mass = prefix * w * completions;
      supporters_mass_[k][D] += mass;
      supported_mass_[k][U] += mass;
      total += w * completions;
    });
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

  // The consistent worlds summed: the insertions of the last object.
  std::uint64_t worlds() const { return worlds_; }

 private:
  static double scaled(double p, bool holds) { return (holds ? p : 1.0 - p) / std::max(p, 1.0 - p); }

  int n_;
  std::array<std::array<double, kSubsets>, kMaxExactObjects> supporters_weight_{}, supported_weight_{};
  std::array<std::array<double, kSubsets>, kMaxExactObjects> supporters_mass_{}, supported_mass_{};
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
