// Support analysis study: thesis Table 5.4 and Figure 5.12 (§5.5.3) on unpile's
// stacked piles of boxes, cylinders, barrels and mixed objects.
//
// For N = 10, 20, ..., 100 objects of each kind, one deterministic pile per layout
// (stackedBoxPile, seed 1000 N + pile index, in kPiles' order) is analysed:
//   <kind>         columns on a 0.52 m pitch, sides 0.30-0.45 m, heights 0.25-0.45 m,
//                  up to 5 per column, 3 cm jitter: columns never touch, so every
//                  removal only concerns its own column
//   <kind>_packed  sides = pitch = 0.45 m, no jitter: neighbouring columns touch
//                  (vertical contacts, normal forces only), so the pile is one
//                  connected body network, as physics-settled piles are
// Entries:
//   Contacts/<pile>/<N>                 findContacts: the contact point-set network
//                                       (the thesis' "geometrical reasoning", GET)
//   Analysis/<pile>/<N>/cascade         analyzeScene, every removal, cascade (the default)
//   Analysis/<pile>/<N>/cascade_1thread the same on one thread
//   Analysis/<pile>/<N>/local           analyzeScene, thesis Alg. 5.2 + transitive closure
// The analysis entries include contact extraction; the thesis' SET column is the
// static analysis alone (analysis minus contacts). Times are wall-clock; the CPU
// column is the whole process's. Counters: CON contacts, SGL single-point
// (vertex-face + edge-edge), LSG line-segment (edge-face), PLY polygon
// (face-face), ACT and SUPP relations, and whether the pile stands (eq). A
// markdown table of all rows is printed after the benchmarks ran.
//
//   build-perf/bin/analysis_bench                                   # everything
//   build-perf/bin/analysis_bench --benchmark_filter='/100/'        # N = 100 only
//   build-perf/bin/analysis_bench --dump=FILE                       # write every pile's analysis, no timing
#include <unpile/decision/decision.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace {

using unpile::PileKind;

struct PileType {
  const char* name;
  PileKind kind;
  bool packed;
};
constexpr PileType kPiles[] = {
    {"box", PileKind::kBox, false},           {"cylinder", PileKind::kCylinder, false},
    {"barrel", PileKind::kBarrel, false},     {"mix", PileKind::kMix, false},
    {"box_packed", PileKind::kBox, true},     {"cylinder_packed", PileKind::kCylinder, true},
    {"barrel_packed", PileKind::kBarrel, true}, {"mix_packed", PileKind::kMix, true},
};
constexpr int kPileTypes = static_cast<int>(std::size(kPiles));
constexpr int kSizes[] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100};

int pileIndex(const std::string& name) {
  for (int i = 0; i < kPileTypes; ++i)
    if (name == kPiles[i].name) return i;
  return -1;
}

// Objects a little smaller than stackedBoxPile's defaults, in 44 (packed: 65)
// columns of up to five, so that 100 of them fit inside the container (the
// defaults hold about 50).
unpile::StackedPileOptions pileOptions(int type, int n) {
  unpile::StackedPileOptions o;
  o.boxes = n;
  o.seed = static_cast<std::uint64_t>(1000 * n + type);
  o.kind = kPiles[type].kind;
  o.min_side = 0.30;
  o.max_side = 0.45;
  o.min_height = 0.25;
  o.max_height = 0.45;
  o.cell = 0.52;
  o.max_per_column = 5;
  if (kPiles[type].packed) {
    o.min_side = o.max_side = o.cell = 0.45;
    o.jitter = 0.0;
  }
  return o;
}

const unpile::Scene& pile(int type, int n) {
  static std::map<std::pair<int, int>, unpile::Scene> cache;
  auto [it, inserted] = cache.try_emplace({type, n});
  if (inserted) {
    it->second = unpile::stackedBoxPile(pileOptions(type, n));
    for (const unpile::SceneObject& o : it->second.objects)
      if (!o.is_static && o.aabb().min.x() < 0.0)
        std::fprintf(stderr, "warning: %s/%d: %s sticks out of the container\n", kPiles[type].name, n, o.id.c_str());
  }
  return it->second;
}

unpile::AnalysisOptions options(const std::string& mode) {
  unpile::AnalysisOptions o;
  o.support.analysis = mode == "local" ? unpile::SupportAnalysis::kLocal : unpile::SupportAnalysis::kCascade;
  if (mode == "cascade_1thread") o.support.threads = 1;
  return o;
}

struct Counts {
  int con = 0, sgl = 0, lsg = 0, ply = 0, act = 0, supp = 0, direct = 0;
  bool equilibrium = true;
};

Counts count(const unpile::SceneAnalysis& a) {
  Counts c;
  c.con = static_cast<int>(a.contacts.size());
  for (const unpile::Contact& k : a.contacts) {
    if (k.type == unpile::ContactType::kFaceFace) ++c.ply;
    else if (k.type == unpile::ContactType::kEdgeFace) ++c.lsg;
    else ++c.sgl;
  }
  c.act = static_cast<int>(a.support.act.size());
  c.supp = static_cast<int>(a.support.support.size());
  for (const unpile::SupportRelation& s : a.support.support) c.direct += s.direct;
  c.equilibrium = a.support.equilibrium;
  return c;
}

void setCounters(benchmark::State& state, const Counts& c) {
  state.counters["CON"] = c.con;
  state.counters["SGL"] = c.sgl;
  state.counters["LSG"] = c.lsg;
  state.counters["PLY"] = c.ply;
  state.counters["ACT"] = c.act;
  state.counters["SUPP"] = c.supp;
  state.counters["eq"] = c.equilibrium;
}

// Seconds per call, by (kind, N, what): what = "contacts", "cascade", "cascade_1thread", "local".
std::map<std::tuple<int, int, std::string>, double>& seconds() {
  static std::map<std::tuple<int, int, std::string>, double> table;
  return table;
}
std::map<std::pair<int, int>, Counts>& counts() {
  static std::map<std::pair<int, int>, Counts> table;
  return table;
}

void BM_Contacts(benchmark::State& state, int type, int n) {
  const unpile::Scene& scene = pile(type, n);
  std::vector<unpile::Contact> contacts;
  for (auto _ : state) {
    contacts = unpile::findContacts(scene);
    benchmark::DoNotOptimize(contacts.data());
  }
  state.counters["CON"] = static_cast<double>(contacts.size());
}

void BM_Analysis(benchmark::State& state, int type, int n, std::string mode) {
  const unpile::Scene& scene = pile(type, n);
  const unpile::AnalysisOptions o = options(mode);
  unpile::SceneAnalysis a;
  for (auto _ : state) {
    a = unpile::analyzeScene(scene, o);
    benchmark::DoNotOptimize(a.decision.safest.data());
  }
  const Counts c = count(a);
  setCounters(state, c);
  if (mode == "cascade" || !counts().count({type, n})) counts()[{type, n}] = c;
}

// Records each run's real time per iteration for the closing table.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const std::string name = run.benchmark_name();
      char what[32] = "", pile_name[32] = "";
      int n = 0;
      if (std::sscanf(name.c_str(), "Contacts/%31[^/]/%d", pile_name, &n) == 2) std::strcpy(what, "contacts");
      else if (std::sscanf(name.c_str(), "Analysis/%31[^/]/%d/%31[^/ ]", pile_name, &n, what) != 3) continue;
      const int type = pileIndex(pile_name);
      if (type < 0) continue;
      seconds()[{type, n, what}] = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

void registerBenchmarks() {
  for (int type = 0; type < kPileTypes; ++type)
    for (int n : kSizes) {
      const std::string prefix = std::string(kPiles[type].name) + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(("Contacts/" + prefix).c_str(), BM_Contacts, type, n)
          ->Unit(benchmark::kMillisecond);
      for (const char* mode : {"cascade", "cascade_1thread", "local"})
        benchmark::RegisterBenchmark(("Analysis/" + prefix + "/" + mode).c_str(), BM_Analysis, type, n,
                                     std::string(mode))
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MeasureProcessCPUTime();
    }
}

void printTable() {
  if (counts().empty()) return;
  auto ms = [](int kind, int n, const char* what) {
    const auto it = seconds().find({kind, n, what});
    static char text[8][32];
    static int slot = 0;
    char* out = text[slot++ % 8];
    if (it == seconds().end()) std::snprintf(out, 32, "-");
    else std::snprintf(out, 32, "%.2f", 1e3 * it->second);
    return out;
  };
  std::printf("\n| pile | N | CON | SGL | LSG | PLY | ACT | SUPP | stands | contacts (ms) | cascade (ms) "
              "| cascade, 1 thread (ms) | local (ms) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|:---:|---:|---:|---:|---:|\n");
  for (const auto& [key, c] : counts()) {
    const auto [kind, n] = key;
    std::printf("| %s | %d | %d | %d | %d | %d | %d | %d | %s | %s | %s | %s | %s |\n", kPiles[kind].name, n, c.con, c.sgl, c.lsg, c.ply, c.act, c.supp,
                c.equilibrium ? "yes" : "no", ms(kind, n, "contacts"), ms(kind, n, "cascade"),
                ms(kind, n, "cascade_1thread"), ms(kind, n, "local"));
  }
  std::fflush(stdout);
}

// The pile with every movable object turned by up to `max_deg` degrees and moved by up to
// 1 cm (down by up to 3 mm): contacts of every type, some objects that cannot
// stand. Only for comparing builds.
unpile::Scene shaken(const unpile::Scene& scene, std::uint64_t seed, double max_deg) {
  unpile::Scene s = scene;
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (unpile::SceneObject& o : s.objects) {
    if (o.is_static) continue;
    unpile::Vec3 axis, shift;  // one draw per statement: the same numbers with every compiler
    for (int i = 0; i < 3; ++i) axis[i] = uniform(-1, 1);
    const double angle = uniform(0, max_deg) * std::numbers::pi / 180;
    for (int i = 0; i < 3; ++i) shift[i] = i < 2 ? uniform(-0.01, 0.01) : uniform(-0.003, 0.0);
    o.X_WO.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * o.X_WO.linear();
    o.X_WO.translation() += shift;
  }
  return s;
}

// Every pile's contacts and support relations, for comparing builds (no timing).
int dump(const char* path) {
  std::FILE* out = std::fopen(path, "w");
  if (!out) {
    std::perror(path);
    return 1;
  }
  for (int type = 0; type < kPileTypes; ++type)
    for (int n : kSizes)
      for (double shake : {0.0, 0.5, 3.0}) {
        if (shake > 0 && n % 30 != 0 && n != 10 && n != 100) continue;
        const unpile::Scene scene = shake > 0 ? shaken(pile(type, n), 77 + n, shake) : pile(type, n);
        for (const char* mode : {"cascade", "local"}) {
          const unpile::SceneAnalysis a = unpile::analyzeScene(scene, options(mode));
          std::fprintf(out, "# %s %d shaken %g deg %s: equilibrium %d, %zu contacts, %zu act, %zu support\n",
                       kPiles[type].name, n, shake, mode, a.support.equilibrium, a.contacts.size(),
                       a.support.act.size(), a.support.support.size());
          if (std::string(mode) == "cascade")
            for (const unpile::Contact& c : a.contacts) {
              std::fprintf(out, "contact %d %d %s gap %.17g n %.17g %.17g %.17g:", c.a, c.b,
                           unpile::toString(c.type).c_str(), c.gap, c.normal.x(), c.normal.y(), c.normal.z());
              for (const unpile::Vec3& p : c.points) std::fprintf(out, " (%.17g %.17g %.17g)", p.x(), p.y(), p.z());
              std::fprintf(out, "\n");
            }
          std::fprintf(out, "unstable:");
          for (int u : a.support.unstable) std::fprintf(out, " %d", u);
          std::fprintf(out, "\n");
          for (const unpile::SupportRelation& s : a.support.support)
            std::fprintf(out, "supp %s %s%s\n", scene.objects[s.supporter].id.c_str(),
                         scene.objects[s.supported].id.c_str(), s.direct ? " direct" : "");
          for (size_t i = 0; i < scene.objects.size(); ++i) {
            std::fprintf(out, "%s:", scene.objects[i].id.c_str());
            for (int x : a.support.supports[i]) std::fprintf(out, " %s", scene.objects[x].id.c_str());
            std::fprintf(out, "\n");
          }
        }
      }
  std::fclose(out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  unpile::retainLpWorkspace();  // as the CLI does
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--dump=", 7) == 0) return dump(argv[i] + 7);
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  printTable();
  return 0;
}
