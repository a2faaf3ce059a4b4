#pragma once
// The distribution over consistent possible worlds (thesis §5.3.3) and what the
// decision needs from it: the marginals P(SUPP(X, Y) | consistent).
//
// A world's joint probability is the product of its pairs' probabilities
// (eq. 5.19); normalised over the consistent worlds (eqs. 5.21-5.22), its
// expected cost of removing X (eq. 5.25 with eq. 5.23) is sum over Y of the
// marginal P(SUPP(X, Y) | consistent), so marginals are all that is summed.
#include <unpile/worlds/possible_worlds.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace unpile {

// Pairwise support probabilities of n objects, row-major: p[i * n + j] is
// P(SUPP(i, j)), "i supports j", as a classifier estimates it independently for
// each ordered pair (§5.3.1). The diagonal is ignored.
struct SupportMatrix {
  int n = 0;
  std::vector<double> p;

  SupportMatrix() = default;
  SupportMatrix(int objects, double value) : n(objects), p(static_cast<std::size_t>(objects) * objects, value) {}
  double operator()(int i, int j) const { return p[static_cast<std::size_t>(i) * n + j]; }
  double& operator()(int i, int j) { return p[static_cast<std::size_t>(i) * n + j]; }
  // The matrix of the objects `keep`, in that order.
  SupportMatrix submatrix(const std::vector<int>& keep) const;
};

// Throws InputError (field "p", naming the pair) unless p has n*n entries and
// every off-diagonal one is a probability in [0, 1].
void checkSupportMatrix(const SupportMatrix& probabilities);

enum class WorldMethod { kExact, kSampled };
std::string toString(WorldMethod method);  // "exact", "sampled"

struct WorldSummary {
  WorldMethod method = WorldMethod::kExact;
  std::vector<double> marginal;       // n*n row-major, P(SUPP(i, j) | consistent); 0 on the diagonal
  std::vector<double> expected_cost;  // EC of removing each object (eq. 5.25)
  // Sampled only: the standard error of each expected cost (batch means).
  std::vector<double> standard_error;
  std::uint64_t worlds = 0;           // consistent worlds summed (exact) or sampled worlds (sampled)
};

// Sums over every consistent world, N <= kMaxExactObjects. Throws InputError when
// no consistent world has a non-zero probability (probabilities of exactly 0 and 1
// that contradict transitivity).
WorldSummary exactWorlds(const SupportMatrix& probabilities);

struct SamplingOptions {
  std::uint64_t samples = 20000;  // worlds recorded, one per sweep
  std::uint64_t burn_in = 1000;   // sweeps discarded first
  std::uint64_t seed = 0;
  int batches = 20;               // batch means for the standard errors
};

// Markov chain Monte Carlo over consistent worlds (N <= kMaxWorldObjects): each
// step proposes to flip how one object X relates to one class of mutually
// supporting objects of the others (all of the class at once, so that the chain
// reaches every consistent world) and accepts by Metropolis on eq. 5.19's
// product. A sweep is N(N-1) steps. Same options, same result bits.
WorldSummary sampleWorlds(const SupportMatrix& probabilities, const SamplingOptions& options = {});

}  // namespace unpile
