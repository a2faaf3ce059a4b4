#include <unpile/worlds/expected_cost.hpp>

#include <unpile/core/error.hpp>

#include <algorithm>
#include <numeric>

namespace unpile {

PayoffMatrix payoffMatrix(const SupportMatrix& probabilities) {
  checkSupportMatrix(probabilities);
  const int n = probabilities.n;
  PayoffMatrix payoff;
  payoff.worlds = consistentWorlds(n);
  double total = 0.0;
  for (const World& w : payoff.worlds) {
    double joint = 1.0;  // eq. 5.19
    std::vector<int>& cost = payoff.cost.emplace_back(n);
    for (int i = 0; i < n; ++i) {
      cost[i] = w.cost(i);
      for (int j = 0; j < n; ++j)
        if (i != j) joint *= w.supports(i, j) ? probabilities(i, j) : 1.0 - probabilities(i, j);
    }
    payoff.probability.push_back(joint);
    total += joint;
  }
  if (!(total > 0.0))
    throw InputError("", "", "p", "the support probabilities give every consistent world probability 0");
  for (double& p : payoff.probability) p /= total;  // beta of eq. 5.21
  return payoff;
}

std::vector<double> expectedCosts(const PayoffMatrix& payoff) {
  const std::size_t n = payoff.cost.empty() ? 0 : payoff.cost.front().size();
  std::vector<double> ec(n, 0.0);
  for (std::size_t j = 0; j < payoff.cost.size(); ++j)
    for (std::size_t k = 0; k < n; ++k) ec[k] += payoff.probability[j] * payoff.cost[j][k];
  return ec;
}

int leastExpectedCost(const std::vector<double>& expected_cost, const std::vector<double>& heights,
                      const std::vector<int>& candidates) {
  std::vector<int> pool = candidates;
  if (pool.empty()) {
    pool.resize(expected_cost.size());
    std::iota(pool.begin(), pool.end(), 0);
  }
  if (pool.empty()) return -1;
  double least = expected_cost[pool.front()];
  for (int k : pool) least = std::min(least, expected_cost[k]);
  int best = -1;
  for (int k : pool) {
    if (expected_cost[k] > least + kExpectedCostTie) continue;
    if (best < 0 || (!heights.empty() && heights[k] > heights[best])) best = k;
  }
  return best;
}

std::string toString(DecisionMethod method) {
  switch (method) {
    case DecisionMethod::kAuto: return "auto";
    case DecisionMethod::kExact: return "exact";
    case DecisionMethod::kSampled: return "sampled";
    case DecisionMethod::kDropLowest: return "drop-lowest";
  }
  return "?";
}

namespace {

std::vector<int> highest(const std::vector<double>& heights, int keep) {
  std::vector<int> order(heights.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return heights[a] > heights[b]; });
  order.resize(std::min<std::size_t>(order.size(), keep));
  std::sort(order.begin(), order.end());  // back to the objects' own order
  return order;
}

}  // namespace

RemovalDecision decideRemoval(const SupportMatrix& probabilities, const std::vector<double>& heights,
                              const RemovalOptions& options) {
  checkSupportMatrix(probabilities);
  const int n = probabilities.n;
  if (!heights.empty() && static_cast<int>(heights.size()) != n)
    throw InputError("", "", "heights", "one height per object is needed");
  RemovalDecision d;
  d.method = options.method;
  if (d.method == DecisionMethod::kAuto)
    d.method = n <= kAutoExactObjects ? DecisionMethod::kExact : DecisionMethod::kSampled;
  d.considered.resize(n);
  std::iota(d.considered.begin(), d.considered.end(), 0);
  if (d.method == DecisionMethod::kDropLowest) {
    if (heights.empty()) throw InputError("", "", "heights", "drop-lowest needs the objects' heights");
    if (options.keep < 1 || options.keep > kMaxExactObjects)
      throw InputError("", "", "keep", "drop-lowest keeps 1 to " + std::to_string(kMaxExactObjects) + " objects");
    d.considered = highest(heights, options.keep);
  }
  const SupportMatrix kept = probabilities.submatrix(d.considered);
  d.worlds = d.method == DecisionMethod::kSampled ? sampleWorlds(kept, options.sampling) : exactWorlds(kept);
  d.expected_cost.assign(n, std::nullopt);
  d.standard_error.assign(n, std::nullopt);
  std::vector<double> ec(n, 0.0);
  for (std::size_t a = 0; a < d.considered.size(); ++a) {
    const int k = d.considered[a];
    ec[k] = d.worlds.expected_cost[a];
    d.expected_cost[k] = ec[k];
    if (!d.worlds.standard_error.empty()) d.standard_error[k] = d.worlds.standard_error[a];
  }
  d.choice = leastExpectedCost(ec, heights, d.considered);
  return d;
}

}  // namespace unpile
