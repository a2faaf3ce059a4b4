// Pose refinement study: thesis Table 4.1 and Figures 4.6-4.7 (§4.3.1) on unpile's
// stacked box piles.
//
// For every N in {10, 20, 30, 40, 50} boxes, 40 piles (fixed seeds) get the thesis'
// detection noise (sigma 0.05 m per translation component, 5 degrees per Euler
// angle, fixed seeds); every method refines the *same* noisy piles with the thesis'
// limits (5000 visited nodes, DLS depth 1000). Per (method, N) the study reports
// the success rate, mean time, mean pose error reduction (PER, eq. 4.3), mean
// total translation and mean number of initial inter-penetrations, as benchmark
// counters of the `Study/<method>/<N>` entries and as a markdown table printed
// after all benchmarks ran. `Refine/<method>` times one refinement of one
// 50-box pile per method.
//
//   build-refine/bin/refine_bench                       # study + single-refine timings
//   build-refine/bin/refine_bench --benchmark_filter=Study/slp   # one method's rows
#include <unpile/refine/perturb.hpp>
#include <unpile/refine/refine.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using unpile::RefineMethod;

constexpr int kSamples = 40;
constexpr int kSizes[] = {10, 20, 30, 40, 50};
constexpr RefineMethod kMethods[] = {RefineMethod::kAStar, RefineMethod::kDls, RefineMethod::kSlp};

struct Sample {
  unpile::Scene truth;
  unpile::Scene noisy;
};

// Pile k of size N: layout seed 1000 N + k, noise seed 7919 + k. Built once, shared
// by every method.
const std::vector<Sample>& samples(int boxes) {
  static std::map<int, std::vector<Sample>> cache;
  auto [it, inserted] = cache.try_emplace(boxes);
  if (inserted) {
    for (int k = 0; k < kSamples; ++k) {
      Sample s;
      s.truth = unpile::stackedBoxPile({.boxes = boxes, .seed = static_cast<std::uint64_t>(1000 * boxes + k)});
      s.noisy = unpile::perturb(s.truth, {.sigma_translation = 0.05, .sigma_rotation_deg = 5.0,
                                          .seed = static_cast<std::uint64_t>(7919 + k)});
      it->second.push_back(std::move(s));
    }
  }
  return it->second;
}

unpile::RefineOptions thesisLimits(RefineMethod method) {
  unpile::RefineOptions options;
  options.method = method;
  options.max_nodes = 5000;
  options.max_depth = 1000;
  return options;
}

struct Row {
  int runs = 0, successes = 0;
  double seconds = 0.0, max_seconds = 0.0;
  double per = 0.0, per_success = 0.0;  // summed PER over all runs / over successful runs
  double translation = 0.0, overlaps = 0.0, nodes = 0.0;
  double ipe = 0.0, rpe = 0.0;
};

std::map<std::pair<RefineMethod, int>, Row>& rows() {
  static std::map<std::pair<RefineMethod, int>, Row> table;
  return table;
}

Row study(RefineMethod method, int boxes) {
  Row row;
  for (const Sample& s : samples(boxes)) {
    const unpile::RefineResult r = unpile::refine(s.noisy, thesisLimits(method));
    const unpile::PoseError e =
        unpile::poseError(unpile::applyTranslations(s.noisy, r.translations), s.truth, s.noisy);
    ++row.runs;
    row.successes += r.success;
    row.seconds += r.seconds;
    row.max_seconds = std::max(row.max_seconds, r.seconds);
    row.per += e.per;
    if (r.success) row.per_success += e.per;
    row.translation += r.total_translation;
    row.overlaps += r.initial_overlaps;
    row.nodes += r.nodes;
    row.ipe += e.ipe;
    row.rpe += e.rpe;
  }
  return row;
}

void BM_Study(benchmark::State& state, RefineMethod method, int boxes) {
  Row row;
  for (auto _ : state) row = study(method, boxes);
  rows()[{method, boxes}] = row;
  const double n = row.runs;
  state.counters["success_pct"] = 100.0 * row.successes / n;
  state.counters["mean_s"] = row.seconds / n;
  state.counters["max_s"] = row.max_seconds;
  state.counters["mean_PER_pct"] = row.per / n;
  state.counters["mean_translation_m"] = row.translation / n;
  state.counters["mean_initial_overlaps"] = row.overlaps / n;
  state.counters["mean_nodes"] = row.nodes / n;
}

void BM_Refine(benchmark::State& state, RefineMethod method) {
  const Sample& s = samples(50).front();
  const unpile::RefineOptions options = thesisLimits(method);
  unpile::RefineResult r;
  for (auto _ : state) {
    r = unpile::refine(s.noisy, options);
    benchmark::DoNotOptimize(r.translations.data());
  }
  state.counters["success"] = r.success;
  state.counters["nodes"] = r.nodes;
  state.counters["initial_overlaps"] = r.initial_overlaps;
}

void registerBenchmarks() {
  for (RefineMethod method : kMethods)
    for (int boxes : kSizes)
      benchmark::RegisterBenchmark(("Study/" + unpile::toString(method) + "/" + std::to_string(boxes)).c_str(),
                                   BM_Study, method, boxes)
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
  for (RefineMethod method : kMethods)
    benchmark::RegisterBenchmark(("Refine/" + unpile::toString(method) + "/50").c_str(), BM_Refine, method)
        ->Unit(benchmark::kMillisecond);
}

void printTable() {
  if (rows().empty()) return;
  std::printf("\n| method | N | success | mean time (s) | max time (s) | mean PER (%%) | mean PER, solved (%%) "
              "| mean total translation (m) | mean initial overlaps | mean nodes |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [key, row] : rows()) {
    const double n = row.runs;
    char solved[32] = "–";
    if (row.successes > 0) std::snprintf(solved, sizeof solved, "%.1f", row.per_success / row.successes);
    std::printf("| %s | %d | %.1f%% | %.4f | %.4f | %.1f | %s | %.3f | %.1f | %.0f |\n",
                unpile::toString(key.first).c_str(), key.second, 100.0 * row.successes / n, row.seconds / n,
                row.max_seconds, row.per / n, solved, row.translation / n, row.overlaps / n, row.nodes / n);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printTable();
  return 0;
}
