// Simulation costs (docs/benchmarks.md, "Simulation"):
//   BM_GenerateAndSettle/<kind>/<N>  one physics-settled pile per iteration (new seed each time)
//   BM_OracleVsAnalyze/<kind>/<N>    on one settled pile: the oracle's time per removal (its runs,
//                                    control included, divided by the removals) next to the time
//                                    analyze takes per removal (local and cascade), and the ratio.
// Everything runs on one thread and is timed by that thread's CPU clock, so the
// ratio compares work, not cores, and holds on a loaded machine; the oracle's
// default spreads its runs over all cores.
#include <unpile/decision/decision.hpp>
#include <unpile/simulation/generate.hpp>
#include <unpile/simulation/oracle.hpp>

#include "thread_cpu_clock.hpp"

#include <benchmark/benchmark.h>

#include <map>

namespace unpile {
namespace {

constexpr std::uint64_t kSeed = 1;

PileKind kindOf(const benchmark::State& state) { return static_cast<PileKind>(state.range(0)); }

const GeneratedPile& settledPile(PileKind kind, int objects) {
  static std::map<std::pair<int, int>, GeneratedPile> cache;
  const auto key = std::make_pair(static_cast<int>(kind), objects);
  auto it = cache.find(key);
  if (it == cache.end()) {
    GenerateOptions o;
    o.kind = kind;
    o.objects = objects;
    o.seed = kSeed;
    it = cache.emplace(key, generatePile(o)).first;
  }
  return it->second;
}

void BM_GenerateAndSettle(benchmark::State& state) {
  GenerateOptions o;
  o.kind = kindOf(state);
  o.objects = static_cast<int>(state.range(1));
  o.seed = kSeed;
  double simulated = 0.0, settled = 0.0, penetration = 0.0;
  for (auto _ : state) {
    const GeneratedPile pile = generatePile(o);
    simulated += pile.stats.simulated_time;
    settled += pile.stats.settled ? 1.0 : 0.0;
    penetration = std::max(penetration, pile.stats.max_penetration);
    ++o.seed;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["simulated_s"] = simulated / n;
  state.counters["settled"] = settled / n;
  state.counters["max_pen_mm"] = 1e3 * penetration;
  state.SetLabel(toString(o.kind));
}

void BM_OracleVsAnalyze(benchmark::State& state) {
  const Scene& scene = settledPile(kindOf(state), static_cast<int>(state.range(1))).scene;
  const double removals = scene.movableCount();
  retainLpWorkspace();  // as the CLI does
  OracleOptions oracle;
  oracle.threads = 1;
  AnalysisOptions local, cascade;
  local.support.analysis = SupportAnalysis::kLocal;
  cascade.support.analysis = SupportAnalysis::kCascade;
  local.support.threads = cascade.support.threads = 1;
  double t_oracle = 0, t_local = 0, t_cascade = 0, simulated = 0;
  for (auto _ : state) {
    const double t0 = bench::threadCpuSeconds();
    const OracleResult truth = runOracle(scene, oracle);
    const double t1 = bench::threadCpuSeconds();
    benchmark::DoNotOptimize(analyzeScene(scene, local));
    const double t2 = bench::threadCpuSeconds();
    benchmark::DoNotOptimize(analyzeScene(scene, cascade));
    const double t3 = bench::threadCpuSeconds();
    t_oracle += t1 - t0;
    t_local += t2 - t1;
    t_cascade += t3 - t2;
    for (const RemovalOutcome& r : truth.removals) simulated += r.simulated_time;
  }
  const double k = static_cast<double>(state.iterations()) * removals;
  state.counters["oracle_ms"] = 1e3 * t_oracle / k;
  state.counters["local_ms"] = 1e3 * t_local / k;
  state.counters["cascade_ms"] = 1e3 * t_cascade / k;
  state.counters["oracle/local"] = t_oracle / t_local;
  state.counters["oracle/cascade"] = t_oracle / t_cascade;
  state.counters["sim_s"] = simulated / k;  // simulated seconds per removal run (early exit)
  state.SetLabel(toString(kindOf(state)));
}

void kinds(benchmark::internal::Benchmark* b, std::initializer_list<int> sizes) {
  for (PileKind k : {PileKind::kBox, PileKind::kCylinder, PileKind::kBarrel, PileKind::kMix})
    for (int n : sizes) b->Args({static_cast<int>(k), n});
}

BENCHMARK(BM_GenerateAndSettle)
    ->Apply([](benchmark::internal::Benchmark* b) { kinds(b, {50}); })
    ->Unit(benchmark::kSecond)
    ->Iterations(2);
BENCHMARK(BM_OracleVsAnalyze)
    ->Apply([](benchmark::internal::Benchmark* b) { kinds(b, {20, 50}); })
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace unpile
