// Possible worlds (thesis §5.3.3) and the expected-cost decision (§5.4):
// enumerating consistent worlds, exact marginals and the decision for N = 3..8,
// and the sampled estimate at N = 10 and 20 (docs/benchmarks.md).
#include <unpile/core/random.hpp>
#include <unpile/worlds/expected_cost.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>

namespace unpile {
namespace {

// Probabilities as a classifier gives them: independent per pair, anywhere in (0, 1).
SupportMatrix classifierLike(int n) {
  Random random(1000 + n);
  SupportMatrix m(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) m(i, j) = random.uniform(0.02, 0.98);
  return m;
}

void BM_CountConsistentWorlds(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::uint64_t count = 0;
  for (auto _ : state) benchmark::DoNotOptimize(count = consistentWorldCount(n));
  state.counters["worlds"] = static_cast<double>(count);
}
BENCHMARK(BM_CountConsistentWorlds)->DenseRange(3, 8)->Unit(benchmark::kMillisecond);

// Exact marginals and expected costs, and the choice: what `decide --method exact` computes.
void BM_ExactDecision(benchmark::State& state) {
  const SupportMatrix m = classifierLike(static_cast<int>(state.range(0)));
  RemovalOptions options;
  options.method = DecisionMethod::kExact;
  for (auto _ : state) benchmark::DoNotOptimize(decideRemoval(m, {}, options).choice);
}
BENCHMARK(BM_ExactDecision)->DenseRange(3, 8)->Unit(benchmark::kMillisecond);

// The default sampled estimate (20000 worlds after 1000 sweeps).
void BM_SampledDecision(benchmark::State& state) {
  const SupportMatrix m = classifierLike(static_cast<int>(state.range(0)));
  RemovalOptions options;
  options.method = DecisionMethod::kSampled;
  double largest_error = 0.0;
  for (auto _ : state) {
    const RemovalDecision d = decideRemoval(m, {}, options);
    for (const auto& se : d.standard_error) largest_error = std::max(largest_error, *se);
  }
  state.counters["largest_standard_error"] = largest_error;
}
BENCHMARK(BM_SampledDecision)->Arg(7)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unpile
