// Pose refinement study: thesis Table 4.1 and Figures 4.6-4.7 (§4.3.1) on unpile's
// stacked box piles, or with --piles=settled on physics-settled ones (as the
// thesis' were: boxes dropped into the container and simulated to rest).
//
// For every N in {10, 20, 30, 40, 50} boxes, 40 piles (fixed seeds) get the thesis'
// detection noise (sigma 0.05 m per translation component, 5 degrees per Euler
// angle, fixed seeds); every method refines the *same* noisy piles with the thesis'
// limits (5000 visited nodes, DLS depth 1000). Per (method, N) the study reports
// the success rate, mean and worst time, mean pose error reduction (PER, eq. 4.3),
// on how many piles PER is at least DLS's, mean total translation and mean number
// of initial inter-penetrations, as counters of the `Study/<method>/<N>`
// benchmarks and as a markdown table printed after all benchmarks ran.
// `slp+settle` is the default method followed by the settling step
// (RefineOptions::settle), an extra row that is not in the thesis.
// `Refine/<method>/50` times one refinement of one 50-box pile per method.
//
//   build-refine/bin/refine_bench                                   # everything
//   build-refine/bin/refine_bench --benchmark_filter='Study/(dls|slp)/'  # some rows
//   build-refine/bin/refine_bench --benchmark_filter=Study --sigma_r_deg=0  # translation noise only
//   build-refine/bin/refine_bench --benchmark_filter=Study --piles=settled  # on settled piles
// --samples=K, --sigma_t=M and --sigma_r_deg=D change the study for diagnostics.
#include <unpile/refine/perturb.hpp>
#include <unpile/refine/refine.hpp>
#include <unpile/scene/stacked_pile.hpp>
#include <unpile/simulation/generate.hpp>
#include <unpile/statics/equilibrium.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using unpile::RefineMethod;

constexpr int kSizes[] = {10, 20, 30, 40, 50};

struct Variant {
  const char* name;
  RefineMethod method;
  bool settle;
};
constexpr Variant kVariants[] = {{"astar", RefineMethod::kAStar, false},
                                 {"dls", RefineMethod::kDls, false},
                                 {"slp", RefineMethod::kSlp, false},
                                 {"slp+settle", RefineMethod::kSlp, true}};
constexpr int kDlsVariant = 1;
constexpr int kTimedVariants = 3;  // Refine/<method>/50 for the three methods

struct StudySettings {
  int samples = 40;
  double sigma_translation = 0.05;  // m
  double sigma_rotation_deg = 5.0;
  bool settled = false;  // physics-settled piles (generatePile) instead of stacked ones
};
StudySettings settings;

struct Sample {
  unpile::Scene truth;
  unpile::Scene noisy;
};

// Pile k of size N: layout seed 1000 N + k, noise seed 7919 + k. Built once and
// shared by every method.
const std::vector<Sample>& samples(int boxes) {
  static std::map<int, std::vector<Sample>> cache;
  auto [it, inserted] = cache.try_emplace(boxes);
  if (inserted) {
    for (int k = 0; k < settings.samples; ++k) {
      Sample s;
      const auto seed = static_cast<std::uint64_t>(1000 * boxes + k);
      s.truth = settings.settled
                    ? unpile::generatePile({.kind = unpile::PileKind::kBox, .objects = boxes, .seed = seed}).scene
                    : unpile::stackedBoxPile({.boxes = boxes, .seed = seed});
      s.noisy = unpile::perturb(s.truth, {.sigma_translation = settings.sigma_translation,
                                          .sigma_rotation_deg = settings.sigma_rotation_deg,
                                          .seed = static_cast<std::uint64_t>(7919 + k)});
      it->second.push_back(std::move(s));
    }
  }
  return it->second;
}

unpile::RefineOptions thesisLimits(const Variant& variant) {
  unpile::RefineOptions options;
  options.method = variant.method;
  options.max_nodes = 5000;
  options.max_depth = 1000;
  options.settle = variant.settle;
  return options;
}

struct Row {
  int runs = 0, successes = 0;
  double seconds = 0.0, max_seconds = 0.0;
  double per = 0.0, per_success = 0.0;  // summed PER over all runs / over successful runs
  double translation = 0.0, overlaps = 0.0, nodes = 0.0;
  double ipe = 0.0, rpe = 0.0;
  std::vector<double> per_of_sample;  // to compare methods pile by pile
};

std::map<std::pair<int, int>, Row>& rows() {  // (variant, N)
  static std::map<std::pair<int, int>, Row> table;
  return table;
}

Row study(const Variant& variant, int boxes) {
  Row row;
  for (const Sample& s : samples(boxes)) {
    const unpile::RefineResult r = unpile::refine(s.noisy, thesisLimits(variant));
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
    row.per_of_sample.push_back(e.per);
  }
  return row;
}

void BM_Study(benchmark::State& state, int variant, int boxes) {
  samples(boxes);  // built outside the timing of the first row
  Row row;
  for (auto _ : state) row = study(kVariants[variant], boxes);
  rows()[{variant, boxes}] = row;
  const double n = row.runs;
  state.counters["success_pct"] = 100.0 * row.successes / n;
  state.counters["mean_s"] = row.seconds / n;
  state.counters["max_s"] = row.max_seconds;
  state.counters["mean_PER_pct"] = row.per / n;
  state.counters["mean_translation_m"] = row.translation / n;
  state.counters["mean_initial_overlaps"] = row.overlaps / n;
  state.counters["mean_nodes"] = row.nodes / n;
}

void BM_Refine(benchmark::State& state, int variant) {
  const Sample& s = samples(50).front();
  const unpile::RefineOptions options = thesisLimits(kVariants[variant]);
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
  for (int v = 0; v < static_cast<int>(std::size(kVariants)); ++v)
    for (int boxes : kSizes)
      benchmark::RegisterBenchmark(("Study/" + std::string(kVariants[v].name) + "/" + std::to_string(boxes)).c_str(),
                                   BM_Study, v, boxes)
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
  for (int v = 0; v < kTimedVariants; ++v)
    benchmark::RegisterBenchmark(("Refine/" + std::string(kVariants[v].name) + "/50").c_str(), BM_Refine, v)
        ->Unit(benchmark::kMillisecond);
}

void printTable() {
  if (rows().empty()) return;
  std::printf("\n%d %s piles per N, sigma %.3g m / %.3g deg, limits 5000 nodes / depth 1000\n\n", settings.samples,
              settings.settled ? "settled" : "stacked", settings.sigma_translation, settings.sigma_rotation_deg);
  std::printf("| method | N | success | mean time (s) | max time (s) | mean PER (%%) | mean PER, solved (%%) "
              "| piles with PER >= DLS | mean IPE (m) | mean total translation (m) | mean initial overlaps "
              "| mean nodes |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [key, row] : rows()) {
    const auto [variant, boxes] = key;
    const double n = row.runs;
    char solved[32] = "-";
    if (row.successes > 0) std::snprintf(solved, sizeof solved, "%.1f", row.per_success / row.successes);
    char versus[32] = "-";
    const auto dls = rows().find({kDlsVariant, boxes});
    if (variant != kDlsVariant && dls != rows().end()) {
      int at_least = 0;
      for (size_t k = 0; k < row.per_of_sample.size(); ++k)
        at_least += row.per_of_sample[k] >= dls->second.per_of_sample[k];
      std::snprintf(versus, sizeof versus, "%d/%d", at_least, row.runs);
    }
    std::printf("| %s | %d | %.1f%% | %.4f | %.4f | %.1f | %s | %s | %.3f | %.3f | %.1f | %.0f |\n",
                kVariants[variant].name, boxes, 100.0 * row.successes / n, row.seconds / n, row.max_seconds,
                row.per / n, solved, versus, row.ipe / n, row.translation / n, row.overlaps / n, row.nodes / n);
  }
  std::fflush(stdout);
}

// Takes --name=value off the command line before Google Benchmark sees it;
// the value, or null when the flag is not there.
const char* takeFlag(int& argc, char** argv, const char* name) {
  const size_t length = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, length) != 0 || argv[i][length] != '=') continue;
    const char* value = argv[i] + length + 1;
    std::copy(argv + i + 1, argv + argc, argv + i);
    --argc;
    return value;
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* v = takeFlag(argc, argv, "--samples")) settings.samples = std::max(1, std::atoi(v));
  if (const char* v = takeFlag(argc, argv, "--sigma_t")) settings.sigma_translation = std::atof(v);
  if (const char* v = takeFlag(argc, argv, "--sigma_r_deg")) settings.sigma_rotation_deg = std::atof(v);
  if (const char* v = takeFlag(argc, argv, "--piles")) {
    if (std::strcmp(v, "settled") != 0 && std::strcmp(v, "stacked") != 0) {
      std::fprintf(stderr, "refine_bench: --piles must be settled or stacked, not %s\n", v);
      return 2;
    }
    settings.settled = std::strcmp(v, "settled") == 0;
  }
  unpile::retainLpWorkspace();  // as the CLI does
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printTable();
  return 0;
}
