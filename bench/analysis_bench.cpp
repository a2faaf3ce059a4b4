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
//   Settled/<kind>/<N>/<mode>           a physics-settled pile (`unpile generate --kind K
//                                       --objects N --seed 3`), one thread, CPU time:
//                                       local, cascade (the default), plain (cascade with
//                                       every joint check one LP per component: what the
//                                       regional certificates must agree with) and oracle
//                                       (every removal simulated in Bullet)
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
//   build-perf/bin/analysis_bench --benchmark_filter=Settled         # settled piles only; options:
//       --settled-piles=DIR  cache of settled piles (default settled-piles; settling runs once)
//       --plain-up-to=N      run the plain cascade up to N objects (default 50; it is slow)
//       --oracle-up-to=N     run the oracle up to N objects (default 100)
//       --with-1000          also a pile of 1,000 cartons of 0.1-0.2 m
#include "settled_piles.hpp"

#include <unpile/decision/decision.hpp>
#include <unpile/scene/stacked_pile.hpp>
#include <unpile/simulation/oracle.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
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

// ------------------------------------------------------------------ settled piles

struct SettledConfig {
  std::string folder = "settled-piles";
  int plain_up_to = 50, oracle_up_to = 100;
  bool thousand = false;  // also the 1,000 small cartons (slow: see docs/benchmarks.md)
};
SettledConfig& settledConfig() {
  static SettledConfig config;
  return config;
}

struct SettledPile {
  const char* name;
  PileKind kind;
  int n;
  unpile::Interval box_side{0.20, 0.55};
};
std::vector<SettledPile> settledPiles() {
  std::vector<SettledPile> piles;
  for (auto [name, kind] : {std::pair{"box", PileKind::kBox}, std::pair{"cylinder", PileKind::kCylinder},
                            std::pair{"barrel", PileKind::kBarrel}, std::pair{"mix", PileKind::kMix}})
    for (int n : {10, 25, 50, 75, 100}) piles.push_back({name, kind, n});
  if (settledConfig().thousand) piles.push_back({"small_box", PileKind::kBox, 1000, {0.10, 0.20}});
  return piles;
}

const unpile::Scene& settled(const SettledPile& p) {
  static std::map<std::string, unpile::SceneDocument> cache;
  const std::string key = std::string(p.name) + std::to_string(p.n);
  auto it = cache.find(key);
  if (it == cache.end()) {
    unpile::GenerateOptions o;
    o.kind = p.kind;
    o.objects = p.n;
    o.seed = 3;
    o.box_side = p.box_side;
    it = cache.emplace(key, unpile::bench::settledPile(o, settledConfig().folder)).first;
  }
  return it->second.scene;
}

struct SettledRow {
  int objects = 0, contacts = 0, supp = 0;
  bool equilibrium = true;
  std::string model;  // the friction model that answered (frictionModelName)
  std::map<std::string, double> cpu;  // s, by mode
  std::map<std::string, unpile::LpCounts> lps;
  std::map<std::string, std::vector<std::vector<int>>> supports;
};
std::map<std::pair<std::string, int>, SettledRow>& settledRows() {
  static std::map<std::pair<std::string, int>, SettledRow> rows;
  return rows;
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_Settled(benchmark::State& state, SettledPile p, std::string mode) {
  const unpile::Scene& scene = settled(p);
  SettledRow& row = settledRows()[{p.name, p.n}];
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    if (mode == "oracle") {
      unpile::OracleOptions o;
      o.threads = 1;
      const unpile::OracleResult r = unpile::runOracle(scene, o);
      benchmark::DoNotOptimize(r.removals.data());
    } else {
      unpile::AnalysisOptions o;
      o.support.threads = 1;
      o.support.analysis = mode == "local" ? unpile::SupportAnalysis::kLocal : unpile::SupportAnalysis::kCascade;
      o.support.statics.regional_certificates = mode != "plain";
      const unpile::SceneAnalysis a = unpile::analyzeScene(scene, o);
      row.objects = scene.movableCount();
      row.contacts = static_cast<int>(a.contacts.size());
      row.lps[mode] = a.support.lps;
      row.supports[mode] = a.support.supports;
      if (mode == "cascade") {
        row.supp = static_cast<int>(a.support.support.size());
        row.equilibrium = a.support.equilibrium;
        row.model = unpile::frictionModelName(a.support);
      }
      const unpile::LpCounts& lps = a.support.lps;
      state.counters["LPs"] = static_cast<double>(lps.plain + lps.regional + lps.residual);
    }
    const double seconds = threadCpuSeconds() - start;
    row.cpu[mode] = seconds;
    state.SetIterationTime(seconds);
  }
}

void registerSettled() {
  for (const SettledPile& p : settledPiles())
    for (const char* mode : {"local", "cascade", "plain", "oracle"}) {
      if (std::string(mode) == "plain" && p.n > settledConfig().plain_up_to) continue;
      if (std::string(mode) == "oracle" && p.n > settledConfig().oracle_up_to) continue;
      const std::string name = std::string("Settled/") + p.name + "/" + std::to_string(p.n) + "/" + mode;
      benchmark::RegisterBenchmark(name.c_str(), BM_Settled, p, std::string(mode))
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime()
          ->Iterations(1);
    }
}

void printSettledTable() {
  if (settledRows().empty()) return;
  auto ms = [](const SettledRow& r, const char* mode) -> std::string {
    const auto it = r.cpu.find(mode);
    if (it == r.cpu.end()) return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", 1e3 * it->second);
    return text;
  };
  std::printf("\n| settled pile | N | contacts | stands | model | SUPP | local (ms) | cascade (ms) | LPs: whole / regional "
              "/ residual | columns per LP | plain (ms) | same as plain | oracle (ms) | oracle / cascade |\n");
  std::printf("|---|---:|---:|:---:|---|---:|---:|---:|---|---:|---:|:---:|---:|---:|\n");
  for (const auto& [key, r] : settledRows()) {
    const auto lp = r.lps.count("cascade") ? r.lps.at("cascade") : unpile::LpCounts{};
    const long count = lp.plain + lp.regional + lp.residual;
    std::string same = "-", ratio = "-";
    if (r.supports.count("plain") && r.supports.count("cascade"))
      same = r.supports.at("plain") == r.supports.at("cascade") ? "yes" : "**no**";
    if (r.cpu.count("oracle") && r.cpu.count("cascade")) {
      char text[32];
      std::snprintf(text, sizeof text, "%.0f", r.cpu.at("oracle") / r.cpu.at("cascade"));
      ratio = text;
    }
    std::printf("| %s | %d | %d | %s | %s | %d | %s | %s | %ld / %ld / %ld | %.0f | %s | %s | %s | %s |\n",
                key.first.c_str(), r.objects, r.contacts, r.equilibrium ? "yes" : "no",
                r.model.c_str(), r.supp, ms(r, "local").c_str(), ms(r, "cascade").c_str(),
                lp.plain, lp.regional, lp.residual, count ? static_cast<double>(lp.columns) / count : 0.0,
                ms(r, "plain").c_str(), same.c_str(), ms(r, "oracle").c_str(), ratio.c_str());
  }
  std::fflush(stdout);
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
  std::vector<char*> rest;  // our own options out, Google Benchmark's left
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--dump=", 7) == 0) return dump(argv[i] + 7);
    if (std::strncmp(argv[i], "--settled-piles=", 16) == 0) settledConfig().folder = argv[i] + 16;
    else if (std::strncmp(argv[i], "--plain-up-to=", 14) == 0) settledConfig().plain_up_to = std::atoi(argv[i] + 14);
    else if (std::strncmp(argv[i], "--oracle-up-to=", 15) == 0) settledConfig().oracle_up_to = std::atoi(argv[i] + 15);
    else if (std::strcmp(argv[i], "--with-1000") == 0) settledConfig().thousand = true;
    else rest.push_back(argv[i]);
  }
  argc = static_cast<int>(rest.size());
  argv = rest.data();
  registerBenchmarks();
  registerSettled();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  printTable();
  printSettledTable();
  return 0;
}
