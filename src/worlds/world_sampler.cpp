// Markov chain Monte Carlo over consistent worlds, for more objects than the
// exact sums take. Single pair flips mix badly, and do not even connect the
// consistent worlds (three objects that all support each other cannot lose one
// pair without breaking transitivity). A step picks an object x, a side ("x
// supports ..." or "... supports x") and another object y, and changes all of x's
// pairs on that side that transitivity ties to y, the others' relations held:
//   y not on the side: add y with everything it supports (with its supporters);
//   y on the side: take y away with everything on the side that supports y
//   (that y supports).
// The side stays closed, so only "every supporter of x supports whatever x
// supports" is left to check. Several y can propose the same change and the
// reverse change may have another count, so the Metropolis-Hastings ratio has
// both counts. Every world reaches the empty one (take everything from each
// object) and back (add each object's relations to those before it), so eq. 5.19's
// product, restricted to consistent worlds, is the chain's only stationary law.
#include <unpile/worlds/support_marginals.hpp>

#include <unpile/core/error.hpp>
#include <unpile/core/random.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

namespace unpile {
namespace {

class WorldChain {
 public:
  WorldChain(const SupportMatrix& m, std::uint64_t seed)
      : n_(m.n), p_(m.p), supported_(m.n, 0), supporters_(m.n, 0), random_(seed) {}

  void sweep() {
    for (int step = 0; step < n_ * (n_ - 1); ++step) this->step();
  }

  const std::vector<std::uint64_t>& supported() const { return supported_; }

 private:
  static std::uint64_t bit(int i) { return std::uint64_t{1} << i; }
  double p(int i, int j) const { return p_[static_cast<std::size_t>(i) * n_ + j]; }

  // The side mask after the step for y (the rule at the top of this file).
  static std::uint64_t stepped(std::uint64_t side, int y, std::uint64_t tied_by_adding,
                               std::uint64_t tied_by_removing) {
    return (side >> y) & 1U ? side & ~(bit(y) | tied_by_removing) : side | bit(y) | tied_by_adding;
  }

  // How many y lead from `from` to `to` (x's side masks, the others held).
  int ways(int x, bool x_supports, std::uint64_t from, std::uint64_t to) const {
    int count = 0;
    for (int y = 0; y < n_; ++y)
      if (y != x && stepped(from, y, tiedByAdding(x, y, x_supports), tiedByRemoving(x, y, x_supports)) == to)
        ++count;
    return count;
  }
  std::uint64_t tiedByAdding(int x, int y, bool x_supports) const {
    return (x_supports ? supported_[y] : supporters_[y]) & ~bit(x);
  }
  std::uint64_t tiedByRemoving(int x, int y, bool x_supports) const {
    return (x_supports ? supporters_[y] : supported_[y]) & ~bit(x);
  }

  void step() {
    const int x = random_.index(n_);
    int y = random_.index(n_ - 1);
    if (y >= x) ++y;
    const bool x_supports = random_.uniform() < 0.5;  // the side: what x supports, else what supports x
    const std::uint64_t before = x_supports ? supported_[x] : supporters_[x];
    const std::uint64_t after =
        stepped(before, y, tiedByAdding(x, y, x_supports), tiedByRemoving(x, y, x_supports));
    const std::uint64_t D = x_supports ? supporters_[x] : after, U = x_supports ? after : supported_[x];
    for (std::uint64_t m = D; m; m &= m - 1) {  // d supports x supports u: d must support u
      const int d = std::countr_zero(m);
      if (U & ~bit(d) & ~supported_[d]) return;
    }
    // Metropolis-Hastings on eq. 5.19's products: only the changed pairs count.
    double now = 1.0, proposed = 1.0;
    for (std::uint64_t m = before ^ after; m; m &= m - 1) {
      const int k = std::countr_zero(m);
      const double q = x_supports ? p(x, k) : p(k, x);
      const bool holds = (before >> k) & 1U;
      now *= holds ? q : 1.0 - q;
      proposed *= holds ? 1.0 - q : q;
    }
    now *= ways(x, x_supports, before, after);
    proposed *= ways(x, x_supports, after, before);
    if (!(random_.uniform() * now < proposed)) return;
    for (std::uint64_t m = before ^ after; m; m &= m - 1) {
      const int k = std::countr_zero(m);
      if (x_supports) supporters_[k] ^= bit(x);
      else supported_[k] ^= bit(x);
    }
    (x_supports ? supported_[x] : supporters_[x]) = after;
  }

  int n_;
  std::vector<double> p_;
  std::vector<std::uint64_t> supported_, supporters_;
  Random random_;
};

}  // namespace

WorldSummary sampleWorlds(const SupportMatrix& probabilities, const SamplingOptions& options) {
  checkSupportMatrix(probabilities);
  const int n = probabilities.n;
  if (n > kMaxWorldObjects)
    throw InputError("", "", "objects", "possible worlds are sampled for at most " +
                                            std::to_string(kMaxWorldObjects) + " objects, not " + std::to_string(n));
  if (options.batches < 2 || options.samples < static_cast<std::uint64_t>(options.batches))
    throw InputError("", "", "samples", "sampling needs at least 2 batches and a sample per batch");
  WorldSummary s;
  s.method = WorldMethod::kSampled;
  s.marginal.assign(static_cast<std::size_t>(n) * n, 0.0);
  s.expected_cost.assign(n, 0.0);
  s.standard_error.assign(n, 0.0);
  s.worlds = options.samples;
  if (n < 2) return s;

  WorldChain chain(probabilities, options.seed);
  for (std::uint64_t k = 0; k < options.burn_in; ++k) chain.sweep();
  // Batch means: the chain's samples are correlated, the means of long batches
  // nearly are not, so their spread gives the standard error.
  const std::uint64_t per_batch = options.samples / options.batches;
  std::vector<std::uint64_t> pair_count(static_cast<std::size_t>(n) * n, 0);
  std::vector<double> batch_sum(n, 0.0), mean_sum(n, 0.0), mean_square_sum(n, 0.0);
  for (std::uint64_t k = 0; k < options.samples; ++k) {
    chain.sweep();
    const std::vector<std::uint64_t>& supported = chain.supported();
    for (int i = 0; i < n; ++i) {
      batch_sum[i] += std::popcount(supported[i]);
      for (std::uint64_t m = supported[i]; m; m &= m - 1) ++pair_count[static_cast<std::size_t>(i) * n + std::countr_zero(m)];
    }
    // The last batch takes the remainder.
    const bool batch_ends = (k + 1) % per_batch == 0 && (k + 1) / per_batch < static_cast<std::uint64_t>(options.batches);
    if (batch_ends || k + 1 == options.samples) {
      const double length = batch_ends ? per_batch : per_batch + options.samples % options.batches;
      for (int i = 0; i < n; ++i) {
        const double mean = batch_sum[i] / length;
        mean_sum[i] += mean;
        mean_square_sum[i] += mean * mean;
        batch_sum[i] = 0.0;
      }
    }
  }
  const double samples = static_cast<double>(options.samples), batches = options.batches;
  for (std::size_t k = 0; k < pair_count.size(); ++k) s.marginal[k] = pair_count[k] / samples;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) s.expected_cost[i] += s.marginal[static_cast<std::size_t>(i) * n + j];
    const double mean = mean_sum[i] / batches;
    const double variance = std::max(0.0, (mean_square_sum[i] - batches * mean * mean) / (batches - 1.0));
    s.standard_error[i] = std::sqrt(variance / batches);
  }
  return s;
}

}  // namespace unpile
