// generate, oracle and agree: physics-settled piles, removal ground truth by
// simulation, and the agreement of the analysis with it (thesis §4.3.1, §5.5).
#include "analysis_options.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "pile_inputs.hpp"
#include "progress_bar.hpp"
#include "stop_signals.hpp"

#include <unpile/core/error.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/io/limits.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/simulation/agreement.hpp>
#include <unpile/simulation/dataset.hpp>
#include <unpile/simulation/generate.hpp>
#include <unpile/simulation/oracle.hpp>
#include <unpile/simulation/verify.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

namespace unpile::cli {
namespace {

[[noreturn]] void badOption(const std::string& option, const std::string& problem) {
  throw InputError("unpile", "", option, problem);
}

// "MIN:MAX" or a single value.
Interval parseInterval(const std::string& option, const std::string& text) {
  auto number = [&](const std::string& s) {
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    badOption(option, "expected MIN:MAX or a number, got '" + text + "'");
  };
  const size_t colon = text.find(':');
  if (colon == std::string::npos) {
    const double v = number(text);
    return {v, v};
  }
  return {number(text.substr(0, colon)), number(text.substr(colon + 1))};
}

std::string showInterval(const Interval& i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g:%g", i.min, i.max);
  return buf;
}

struct IntervalFlag {
  const char* name;
  Interval* target;
  std::string text;
};

// Oracle settings shared by oracle and agree.
struct OracleFlags {
  OracleOptions options;
  bool full_duration = false;
  bool progress = false;
  std::string contact_normal = "sat";
};

void addOracleOptions(CLI::App& app, OracleFlags& f) {
  OracleOptions& o = f.options;
  app.add_option("--duration", o.duration, "simulated seconds after each removal")->check(positive());
  app.add_option("--translation-threshold", o.translation_threshold,
                 "an object moved when its centre of mass deviates more than this from the control run, m")
      ->check(positive());
  app.add_option("--rotation-threshold-deg", o.rotation_threshold_deg,
                 "... or it turned more than this against the control run, degrees")
      ->check(positive());
  app.add_option("--runs", o.runs,
                 "majority vote over this many runs, each after the first from poses perturbed by up to "
                 "--perturbation (1: one run)")
      ->check(between(1, 99));
  app.add_option("--perturbation", o.perturbation,
                 "largest pose perturbation of the extra runs, m and rad")
      ->check(between(0.0, 0.01));
  app.add_option("--sample-interval", o.sample_interval, "poses are compared every this many seconds")
      ->check(positive());
  app.add_flag("--full-duration", f.full_duration,
               "always simulate the whole duration (default: stop a run once everything is at rest again)");
  app.add_option("--time-step", o.physics.time_step, "physics time step, s (default 1/240)")->check(between(1e-5, 0.1));
  app.add_option("--solver-iterations", o.physics.solver_iterations, "Bullet solver iterations")->check(positive());
  app.add_option("--contact-normal", f.contact_normal,
                 "contact normals: sat (default: unpile's exact SAT), gjk-epa or bullet-sat (Bullet's; slow)")
      ->check(CLI::IsMember({"sat", "gjk-epa", "bullet-sat"}));
  app.add_option("--threads", o.threads, "worlds simulated in parallel (0: all cores)")->check(nonNegative());
  app.add_flag("--progress", f.progress, "show a progress bar on stderr even when it is not a terminal");
}

OracleOptions resolved(const OracleFlags& f) {
  OracleOptions o = f.options;
  o.early_exit = !f.full_duration;
  o.physics.contact_normal = contactNormalFromString(f.contact_normal);
  return o;
}

PileAgreement agreeOne(const std::string& path, const AnalysisOptions& analysis, const OracleOptions& oracle,
                       const std::string& oracle_dir = "", int verify = 0) {
  const SceneDocument doc = loadScene(path);
  AnalysisOptions local = analysis, cascade = analysis;
  local.support.analysis = SupportAnalysis::kLocal;
  cascade.support.analysis = SupportAnalysis::kCascade;
  SceneAnalysis a_local = analyzeScene(doc.scene, local);
  SceneAnalysis a_cascade = analyzeScene(doc.scene, cascade);
  if (verify > 0) {
    const VerifyOptions v{verify, oracle};
    verifyRemovals(doc.scene, a_local, v);
    verifyRemovals(doc.scene, a_cascade, v);
  }
  const OracleResult truth = oracleOf(path, doc, oracle, oracle_dir);
  return comparePile(path, generationKind(doc), doc.scene, a_local, a_cascade, truth, oracle);
}

}  // namespace

Action addGenerate(CLI::App& app) {
  auto opts = std::make_shared<GenerateOptions>();
  auto kind = std::make_shared<std::string>("box");
  auto objects = std::make_shared<std::string>("20");
  auto container = std::make_shared<std::string>("iso20");
  auto out = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto count = std::make_shared<long>(0);
  auto seed_range = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto threads = std::make_shared<int>(0);
  auto progress = std::make_shared<bool>(false);
  auto contact_normal = std::make_shared<std::string>("sat");
  auto intervals = std::make_shared<std::vector<IntervalFlag>>(std::vector<IntervalFlag>{
      {"--box-side", &opts->box_side, ""},
      {"--cylinder-radius", &opts->cylinder_radius, ""},
      {"--cylinder-height", &opts->cylinder_height, ""},
      {"--barrel-radius", &opts->barrel_radius, ""},
      {"--barrel-bulge", &opts->barrel_bulge, ""},
      {"--barrel-height", &opts->barrel_height, ""},
      {"--mass", &opts->mass, ""},
      {"--friction", &opts->friction, ""},
  });
  const char* interval_help[] = {
      "carton side lengths, m",
      "cylinder radius, m",
      "cylinder height, m",
      "barrel radius at its ends, m",
      "barrel widest radius (mid height) / end radius",
      "barrel height, m",
      "mass of each object, kg",
      "friction coefficient of each object",
  };
  app.add_option("--kind", *kind,
                 "box, cylinder, barrel or mix (equal shares); with --count also a comma list or all");
  app.add_option("--objects", *objects,
                 "objects per pile; with --count also a list N1,N2,... (cycled by seed) or MIN:MAX "
                 "(drawn from the seed)");
  app.add_option("--seed", opts->seed, "random seed; with --count the first seed")->check(seedValue());
  app.add_option("--container", *container, "iso20 (default; ISO 20-foot container), floor or pallet (EUR pallet)")
      ->check(CLI::IsMember({"iso20", "floor", "pallet"}));
  app.add_flag("--upright", opts->upright, "drop objects with a random yaw only (default: random orientation)");
  for (size_t k = 0; k < intervals->size(); ++k) {
    IntervalFlag& f = (*intervals)[k];
    app.add_option(f.name, f.text, std::string(interval_help[k]) + ", MIN:MAX or one value (default " +
                                       showInterval(*f.target) + ")");
  }
  app.add_option("--segments", opts->segments, "polygon edges of cylinders and barrels")->check(between(3, kMaxSegments));
  app.add_option("--base-friction", opts->base_friction, "friction of floor, walls and pallet")->check(nonNegative());
  app.add_option("--time-step", opts->physics.time_step, "physics time step, s (default 1/240)")
      ->check(between(1e-5, 0.1));
  app.add_option("--solver-iterations", opts->physics.solver_iterations, "Bullet solver iterations")->check(positive());
  app.add_option("--contact-normal", *contact_normal,
                 "contact normals: sat (default: unpile's exact SAT), gjk-epa or bullet-sat (Bullet's; slow)")
      ->check(CLI::IsMember({"sat", "gjk-epa", "bullet-sat"}));
  app.add_option("--rest-speed", opts->rest.linear_speed,
                 "at rest when no object moved faster than this on average, m/s")
      ->check(positive());
  app.add_option("--rest-angular-deg", opts->rest.angular_speed_deg,
                 "... nor turned faster than this, deg/s")
      ->check(positive());
  app.add_option("--rest-time", opts->rest.hold_time, "... over the last this many seconds")->check(nonNegative());
  app.add_option("--settle-time", opts->settle_time,
                 "longest final settling, s; a pile not at rest by then is reported as not settled")
      ->check(positive());
  app.add_option("--batch-time", opts->batch_time, "longest wait for one dropped batch, s")->check(positive());
  app.add_option("--drop-gap", opts->drop_gap, "clearance between dropped objects and the pile, m")
      ->check(nonNegative());
  app.add_option("--out", *out, "write the pile here instead of stdout");
  app.add_option("--count", *count,
                 "dataset: this many piles per kind, seeds --seed, --seed + 1, ... (default: one pile)")
      ->check(between(1, kMaxDatasetSeeds))
      ->default_str("");  // 0 stands for "no dataset", not a count to show
  app.add_option("--seed-range", *seed_range, "dataset: the seeds A, ..., B-1 (A:B; instead of --seed/--count)");
  app.add_option("--out-dir", *out_dir, "dataset: folder for the piles and index.json");
  app.add_flag("--resume", *resume,
               "dataset: keep the piles already in the folder's index, make only the others (after a run was "
               "stopped or killed: the folder ends as after one uninterrupted run)");
  app.add_option("--threads", *threads, "dataset: piles generated in parallel (0: all cores)")->check(nonNegative());
  app.add_flag("--progress", *progress, "show a progress bar on stderr even when it is not a terminal");
  app.footer("A dataset run stopped by SIGINT or SIGTERM drops the piles in progress, keeps those written (listed "
             "in index.json) and exits 130 (143); killed in any way, it leaves whole files only. The same command "
             "with --resume makes the rest: the folder ends byte for byte as after one uninterrupted run.");

  return [=] {
    GenerateOptions o = *opts;
    for (const IntervalFlag& f : *intervals)
      if (!f.text.empty()) *f.target = parseInterval(f.name, f.text);
    o = *opts;
    o.base = pileBaseFromString(*container);
    o.physics.contact_normal = contactNormalFromString(*contact_normal);
    const bool dataset = *count > 0 || !seed_range->empty() || !out_dir->empty();
    std::vector<PileKind> kinds;
    try {
      if (*kind == "all") {
        kinds = {PileKind::kBox, PileKind::kCylinder, PileKind::kBarrel, PileKind::kMix};
      } else {
        size_t start = 0;
        while (true) {
          const size_t comma = kind->find(',', start);
          kinds.push_back(pileKindFromString(kind->substr(start, comma == std::string::npos ? comma : comma - start)));
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
      }
    } catch (const std::invalid_argument& e) {
      badOption("--kind", e.what());
    }
    PileSizes sizes;
    try {
      sizes = parsePileSizes(*objects);
      validate(o);
    } catch (const std::invalid_argument& e) {
      badOption("", e.what());
    }

    if (!dataset) {
      if (kinds.size() != 1) badOption("--kind", "one kind per pile (lists need --count or --out-dir)");
      if (sizes.list.size() != 1) badOption("--objects", "one number per pile (lists need --count or --out-dir)");
      o.kind = kinds.front();
      o.objects = sizes.list.front();
      ProgressBar bar(*progress, "generate", "objects dropped");
      o.progress = [&](int dropped, int total, double t) {
        char note[64];
        std::snprintf(note, sizeof note, "t = %.1f s", t);
        bar.update(dropped, total, note);
      };
      const GeneratedPile pile = generatePile(o);
      bar.finish();
      writeJson(pile.json, *out);
      if (!pile.stats.settled)
        std::cerr << "unpile generate: the pile did not come to rest within " << o.settle_time << " s\n";
      return 0;
    }

    if (out_dir->empty()) badOption("--out-dir", "a dataset (--count or --seed-range) needs an output folder");
    if (!out->empty()) badOption("--out", "not used with --out-dir");
    DatasetOptions d;
    d.pile = o;
    d.kinds = kinds;
    d.sizes = sizes;
    d.out_dir = *out_dir;
    d.resume = *resume;
    d.threads = *threads;
    if (!seed_range->empty()) {
      const size_t colon = seed_range->find(':');
      try {
        if (colon == std::string::npos) throw std::invalid_argument("");
        size_t used_a = 0, used_b = 0;
        const std::string a = seed_range->substr(0, colon), b = seed_range->substr(colon + 1);
        d.first_seed = std::stoull(a, &used_a);
        d.end_seed = std::stoull(b, &used_b);
        if (a.empty() || b.empty() || a[0] == '-' || b[0] == '-' || used_a != a.size() || used_b != b.size() ||
            d.end_seed <= d.first_seed)
          throw std::invalid_argument("");
      } catch (const std::exception&) {
        badOption("--seed-range", "expected A:B with A < B, got '" + *seed_range + "'");
      }
      if (d.end_seed - d.first_seed > static_cast<std::uint64_t>(kMaxDatasetSeeds))
        badOption("--seed-range", "at most " + std::to_string(kMaxDatasetSeeds) + " seeds, got '" + *seed_range + "'");
    } else {
      if (*count > 0 && o.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(*count))
        badOption("--seed", "with --count " + std::to_string(*count) + " the last seed would pass 2^64 - 1");
      d.first_seed = o.seed;
      d.end_seed = o.seed + static_cast<std::uint64_t>(*count > 0 ? *count : 1);
    }
    ProgressBar bar(*progress, "generate", "piles");
    int written = 0, wanted = 0;
    d.progress = [&](int done, int total, const std::string& file) {
      written = done;
      wanted = total;
      bar.update(done, total, file);
    };
    const StopOnSignals stop;
    d.stop_requested = StopOnSignals::requested;
    nlohmann::json index;
    try {
      index = writeDataset(d);
    } catch (const Interrupted&) {
      bar.finish();
      std::cerr << "unpile generate: stopped by " << StopOnSignals::signalName() << " after " << written
                << (wanted ? " of " + std::to_string(wanted) : "") << " piles, listed in " << *out_dir
                << "/index.json; the same command with --resume makes the rest\n";
      return StopOnSignals::exitStatus();
    }
    bar.finish();
    int failed = 0, unsettled = 0;
    for (const nlohmann::json& e : index["piles"]) {
      if (e["file"].is_null()) ++failed;
      else if (!e.value("settled", true)) ++unsettled;
    }
    std::cerr << "unpile generate: " << index["piles"].size() << " piles in " << *out_dir << "/index.json";
    if (unsettled) std::cerr << ", " << unsettled << " not settled";
    if (failed) std::cerr << ", " << failed << " failed (see index.json)";
    std::cerr << "\n";
    return 0;
  };
}

Action addOracle(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto flags = std::make_shared<OracleFlags>();
  auto agree = std::make_shared<bool>(false);
  auto format = std::make_shared<std::string>("json");
  auto analysis = std::make_shared<AnalysisFlags>();
  app.add_option("scene", *scene, "settled scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  CLI::Option* agree_flag = app.add_flag(
      "--agree", *agree, "also run analyze (local and cascade) and report the agreement, as `unpile agree`");
  app.add_option("--format", *format, "with --agree: json or table")
      ->check(CLI::IsMember({"json", "table"}))
      ->needs(agree_flag);  // the oracle report itself is JSON only: a format without --agree is a mistake
  addOracleOptions(app, *flags);
  addAnalysisOptions(app, *analysis, false);
  app.footer("Stopped by SIGINT or SIGTERM, it writes nothing and exits 130 (143): run it again (many piles resume "
             "pile by pile with `unpile agree --oracle-dir`).");
  return [=] {
    OracleOptions o = resolved(*flags);
    ProgressBar bar(flags->progress, "oracle", "simulations");
    o.progress = [&](int done, int total) { bar.update(done, total); };
    const StopOnSignals stop;
    o.stop_requested = StopOnSignals::requested;
    removeStaleTemporaries(*out);
    try {
      if (*agree) {
        const std::vector<PileAgreement> piles = {agreeOne(*scene, resolved(*analysis), o)};
        bar.finish();
        if (*format == "table") writeText(agreementTable(piles), *out);
        else writeJson(agreementJson(piles), *out);
        return 0;
      }
      const SceneDocument doc = loadScene(*scene);
      const OracleResult result = runOracle(doc.scene, o);
      bar.finish();
      writeJson(oracleJson(doc.scene, result, o), *out);
    } catch (const Interrupted&) {
      bar.finish();
      std::cerr << "unpile oracle: stopped by " << StopOnSignals::signalName()
                << " before the report was written; run it again for the whole report\n";
      return StopOnSignals::exitStatus();
    }
    return 0;
  };
}

Action addAgree(CLI::App& app) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("json");
  auto merge = std::make_shared<bool>(false);
  auto listed = std::make_shared<int>(200);
  auto flags = std::make_shared<OracleFlags>();
  auto analysis = std::make_shared<AnalysisFlags>();
  app.add_option("scenes", *inputs, "settled scene files, or a dataset's index.json")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  app.add_option("--format", *format, "json (default) or table (confusion matrices and disagreements)")
      ->check(CLI::IsMember({"json", "table"}));
  app.add_flag("--merge", *merge, "the inputs are agree reports (JSON): combine them without simulating");
  auto oracle_dir = std::make_shared<std::string>();
  auto verify = std::make_shared<int>(0);
  app.add_option("--verify", *verify,
                 "verify the K best candidates of each analysis by simulation, as `analyze --verify K` does "
                 "(the oracle's own simulator: an upper bound of what verifying buys)")
      ->check(between(0, 10000));
  app.add_option("--oracle-dir", *oracle_dir,
                 "reuse the oracle reports in this folder (PILE.oracle.json, as `unpile oracle` writes them) and "
                 "write there the ones that are missing: judging another analysis then simulates nothing, and "
                 "a run stopped or killed resumes where it was when started again");
  app.add_option("--max-listed", *listed, "table: disagreements listed per analysis")->check(nonNegative());
  addOracleOptions(app, *flags);
  addAnalysisOptions(app, *analysis, false);
  app.footer("Stopped by SIGINT or SIGTERM, it drops the pile in progress, writes no report and exits 130 (143); "
             "with --oracle-dir the oracle reports of the piles done are kept, and the same command again reuses "
             "them and writes the report one uninterrupted run would.");
  return [=] {
    std::vector<PileAgreement> piles;
    if (*merge) {
      for (const std::string& path : *inputs) {
        const nlohmann::json report = readJsonFile(path);
        try {
          for (PileAgreement& p : agreementFromJson(report)) piles.push_back(std::move(p));
        } catch (const std::invalid_argument& e) {
          throw InputError(path, "", "", e.what());
        }
      }
    } else {
      const std::vector<std::string> scenes = expandScenes(*inputs);
      OracleOptions o = resolved(*flags);
      ProgressBar bar(flags->progress, "agree", "piles");
      const long n = static_cast<long>(scenes.size());
      long removals = 0;  // judged in the piles done
      const StopOnSignals stop;
      o.stop_requested = StopOnSignals::requested;
      if (!oracle_dir->empty() && std::filesystem::is_directory(*oracle_dir)) removeStaleTemporariesIn(*oracle_dir);
      removeStaleTemporaries(*out);
      // Stopped, the run keeps the oracle reports of the piles done (in --oracle-dir).
      auto stopped = [&](long done) {
        bar.finish();
        std::cerr << "unpile agree: stopped by " << StopOnSignals::signalName() << " after " << done << " of " << n
                  << " piles; "
                  << (oracle_dir->empty() ? "nothing written (with --oracle-dir the oracle reports of the piles "
                                            "done are kept and reused by the next run)"
                                          : "their oracle reports are in " + *oracle_dir +
                                                ": the same command again reuses them")
                  << "\n";
        return StopOnSignals::exitStatus();
      };
      for (long k = 0; k < n; ++k) {
        if (StopOnSignals::requested()) return stopped(k);
        const std::string name = std::filesystem::path(scenes[k]).filename().string();
        auto show = [&, k](long in_pile, double pile_fraction) {
          bar.update(k, n, std::to_string(removals + in_pile) + " removals, " + name, (k + pile_fraction) / n);
        };
        show(0, 0.0);
        // The oracle counts its simulations (a control and one per removal, per run).
        o.progress = [&show, runs = o.runs](int done, int total) {
          show(static_cast<long>(done) * (total / runs - 1) / total, static_cast<double>(done) / total);
        };
        try {
          piles.push_back(agreeOne(scenes[k], resolved(*analysis), o, *oracle_dir, *verify));
        } catch (const Interrupted&) {
          return stopped(k);  // the pile in progress is dropped: its oracle report is not written
        }
        removals += piles.back().local.removal.total();
      }
      bar.update(n, n, std::to_string(removals) + " removals");
      bar.finish();
    }
    if (*format == "table") writeText(agreementTable(piles, *listed), *out);
    else writeJson(agreementJson(piles), *out);
    return 0;
  };
}

}  // namespace unpile::cli
