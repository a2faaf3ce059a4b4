#pragma once
// The decision under incomplete detection (thesis §5.4): the payoff matrix of
// Table 5.3, the cost of removing X in a world (eq. 5.23, the number of detected
// objects X supports), the expected cost (eq. 5.25) and the choice of least
// expected cost (eq. 5.24).
#include <unpile/worlds/support_marginals.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile {

// Table 5.3 written out: one row per consistent world, its normalised
// probability (eq. 5.21) and the cost of each action A_k (eq. 5.23). For small N
// (the rows are the consistent worlds: 6942 at N = 5).
struct PayoffMatrix {
  std::vector<World> worlds;
  std::vector<double> probability;
  std::vector<std::vector<int>> cost;  // cost[j][k]: removing object k in world j
};
PayoffMatrix payoffMatrix(const SupportMatrix& probabilities);
// EC(A_k) = sum_j P(w_j) c_jk (eq. 5.25), straight from the matrix.
std::vector<double> expectedCosts(const PayoffMatrix& payoff);

// Expected costs closer than this are a tie.
inline constexpr double kExpectedCostTie = 1e-9;

// argmin_k EC(A_k) (eq. 5.24) over the candidates (every object when empty).
// Ties go to the highest object (largest `heights`, as `plan` takes the highest of
// equal cost), then to the first in order; without heights, to the first.
int leastExpectedCost(const std::vector<double>& expected_cost, const std::vector<double>& heights = {},
                      const std::vector<int>& candidates = {});

enum class DecisionMethod {
  kAuto,        // exact up to kAutoExactObjects, sampled beyond
  kExact,       // every consistent world (N <= kMaxExactObjects)
  kSampled,     // MCMC estimate with standard errors (sampleWorlds)
  kDropLowest,  // the thesis' heuristic (end of §5.4): exact over the `keep` highest objects only
};
std::string toString(DecisionMethod method);  // "auto", "exact", "sampled", "drop-lowest"

// Exact sums at 8 objects take about 0.7 s (642779354 worlds, docs/benchmarks.md), at 7 about 12 ms.
inline constexpr int kAutoExactObjects = kMaxExactObjects;

struct RemovalOptions {
  DecisionMethod method = DecisionMethod::kAuto;
  SamplingOptions sampling;
  int keep = kAutoExactObjects;  // drop-lowest: the objects kept, highest first
};

struct RemovalDecision {
  DecisionMethod method = DecisionMethod::kExact;  // the one used (never kAuto)
  std::vector<int> considered;                     // the objects the worlds were built over, in order
  WorldSummary worlds;                             // over `considered` (indices into it)
  // Per object: expected cost, and for sampled its standard error; none for an
  // object that drop-lowest left out.
  std::vector<std::optional<double>> expected_cost;
  std::vector<std::optional<double>> standard_error;
  int choice = -1;                                 // -1 when there is no object
};

// `heights`: of each object above the floor (drop-lowest keeps the highest; ties
// of expected cost go to the highest); may be empty unless the method is drop-lowest.
RemovalDecision decideRemoval(const SupportMatrix& probabilities, const std::vector<double>& heights,
                              const RemovalOptions& options = {});

}  // namespace unpile
