// dataset and learn: training rows from generated piles and their simulated
// scans, and support classifiers trained on them (thesis §5.3.1-5.3.2, §5.5.1).
#include "commands.hpp"
#include "option_checks.hpp"
#include "pile_inputs.hpp"
#include "progress_bar.hpp"

#include <unpile/core/error.hpp>
#include <unpile/core/random.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/learning/training.hpp>
#include <unpile/learning/training_set.hpp>
#include <unpile/report/scan_report.hpp>
#include <unpile/sensing/scan.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace unpile::cli {
namespace {

struct DatasetArgs {
  std::string piles, out, labels = "analysis", oracle_dir, sensor = "ideal";
  int detected = 5, sets_per_pile = 10;
  std::uint64_t seed = 1;
  double resolution_scale = 1.0;
  FeatureOptions features;
  bool progress = false;
};

// supports[i]: the objects whose label says object i supports them.
std::vector<std::vector<int>> pileLabels(const DatasetArgs& a, const std::string& path, const SceneDocument& doc) {
  if (a.labels == "analysis") return analyzeScene(doc.scene).support.supports;
  std::vector<std::vector<int>> supports(doc.scene.objects.size());
  for (const RemovalOutcome& r : oracleOf(path, doc, OracleOptions{}, a.oracle_dir).removals)
    supports[r.removed] = r.moved;
  return supports;
}

// The rows of one pile: its scan, its visible layer, the drawn sets.
std::vector<TrainingRow> pileRows(const DatasetArgs& a, const std::string& path, std::uint64_t pile_index) {
  const SceneDocument doc = loadScene(path);
  ScanOptions scan_options;
  try {
    scan_options.sensor = sensorModel(a.sensor);
  } catch (const std::invalid_argument& e) {
    throw InputError("unpile dataset", "", "--sensor", e.what());
  }
  scaleResolution(scan_options.sensor, a.resolution_scale);
  scan_options.X_WS = stationPose(doc, ScanStation{}, scan_options.sensor);
  scan_options.seed = splitmix64(a.seed ^ splitmix64(pile_index));
  const ScanResult scanned = scan(doc.scene, scan_options);
  Vec3List cloud_W;
  cloud_W.reserve(scanned.points.size());
  for (const ScanPoint& p : scanned.points) cloud_W.push_back(p.p_W);
  std::vector<int> visible;  // the visible layer (thesis §5.5.1)
  for (int i : doc.scene.movableObjects())
    if (scanned.objects[i].visibleFraction() > 0.0) visible.push_back(i);

  Random random = Random::stream(a.seed, pile_index);
  const std::vector<std::vector<int>> sets = drawDetectedSets(visible, a.detected, a.sets_per_pile, random);
  std::vector<TrainingRow> rows;
  if (sets.empty()) return rows;
  const std::vector<std::vector<int>> supports = pileLabels(a, path, doc);
  const std::string pile = std::filesystem::path(path).stem().string();
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (TrainingRow& row : setRows(pile, generationKind(doc), static_cast<int>(s), doc.scene, sets[s], supports,
                                    cloud_W, a.features))
      rows.push_back(std::move(row));
  return rows;
}

}  // namespace

Action addDataset(CLI::App& app) {
  auto a = std::make_shared<DatasetArgs>();
  app.add_option("--piles", a->piles, "folder of generated piles with its index.json (unpile generate --count)")
      ->required();
  app.add_option("--detected", a->detected, "objects drawn from each pile's visible layer per set (m)")
      ->check(between(2, 1000));
  app.add_option("--sets-per-pile", a->sets_per_pile, "incomplete sets drawn from each pile")
      ->check(between(1, 100000));
  app.add_option("--out", a->out, "the CSV file to write (- for stdout)")->required();
  app.add_option("--labels", a->labels,
                 "analysis: SUPP of the whole pile by analyze; oracle: what moved when X was removed (simulated)")
      ->check(CLI::IsMember({"analysis", "oracle"}));
  app.add_option("--oracle-dir", a->oracle_dir,
                 "oracle labels: reuse the oracle reports in this folder (PILE.oracle.json) and write the missing");
  app.add_option("--seed", a->seed, "seed of the drawn sets and of the scans' noise")->check(seedValue());
  app.add_option("--sensor", a->sensor, "sensor of the simulated scans (see unpile scan)");
  app.add_option("--resolution-scale", a->resolution_scale, "multiply the sensor's resolution")->check(positive());
  app.add_option("--sigma", a->features.sigma, "DBAF Gaussian width sigma, m (eq. 5.10)")->check(between(1e-4, 10.0));
  app.add_option("--dbaf-d", a->features.d, "DBAF interest point offset d, m (eq. 5.11)")->check(between(0.0, 10.0));
  app.add_flag("--progress", a->progress, "show a progress bar on stderr even when it is not a terminal");
  return [a] {
    if (!a->oracle_dir.empty() && a->labels != "oracle") throw InputError("unpile dataset", "", "--oracle-dir",
                                                                          "only with --labels oracle");
    const std::filesystem::path index = std::filesystem::path(a->piles) / "index.json";
    if (!std::filesystem::is_regular_file(index))
      throw InputError(a->piles, "", "--piles", "no index.json (write the piles with unpile generate --count)");
    checkWritable(a->out);
    const std::vector<std::string> piles = expandScenes({index.string()});
    std::string csv = csvHeader();
    long rows = 0, positives = 0;
    ProgressBar bar(a->progress, "dataset", "piles");
    const long n = static_cast<long>(piles.size());
    for (long k = 0; k < n; ++k) {
      bar.update(k, n, std::filesystem::path(piles[k]).filename().string(), static_cast<double>(k) / n);
      for (const TrainingRow& row : pileRows(*a, piles[k], static_cast<std::uint64_t>(k))) {
        csv += csvLine(row, a->features);
        ++rows;
        positives += row.label;
      }
    }
    bar.update(n, n, std::to_string(rows) + " rows");
    bar.finish();
    writeText(csv, a->out);
    std::cerr << "unpile dataset: " << rows << " rows (" << positives << " labelled 1) from " << n << " piles\n";
    return 0;
  };
}

Action addLearn(CLI::App& app) {
  auto data = std::make_shared<std::string>();
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto report = std::make_shared<std::string>();
  auto test = std::make_shared<std::string>();
  auto options = std::make_shared<LearnOptions>();
  app.add_option("data", *data, "the training CSV (unpile dataset)")->required();
  app.add_option("--model", *model, "rf (random forest), svm (RBF, Platt), mlp (3x15 tanh) or gbdt (XGBoost)")
      ->required()
      ->check(CLI::IsMember({"rf", "svm", "mlp", "gbdt"}));
  app.add_option("--out", *out, "the model file to write")->required();
  app.add_option("--report", *report, "write the JSON report here instead of stdout");
  app.add_option("--test", *test, "also measure the model on this CSV (rows of other piles, e.g. other seeds)");
  app.add_option("--seed", options->seed, "seed of the split, the folds and the learner")->check(seedValue());
  app.add_option("--folds", options->folds, "cross-validation folds of the hyper-parameter search")
      ->check(between(2, 20));
  app.add_option("--test-fraction", options->test_fraction, "fraction of the piles held out for the test metrics")
      ->check(between(0.05, 0.9));
  return [=] {
    if (*out == "-") throw InputError("unpile learn", "", "--out", "the model must go to a file");
    options->learner = learnerFromName(*model);
    for (const std::string& path : {*out, *report}) checkWritable(path);
    const TrainingTable table = readTrainingCsv(*data);
    std::optional<TrainingTable> held_out;
    if (!test->empty()) held_out = readTrainingCsv(*test);
    const LearnResult result = learnSupportModel(table, *options, *data);
    nlohmann::json held_out_json = nullptr;
    if (held_out) {
      if (held_out->options.sigma != table.options.sigma || held_out->options.d != table.options.d)
        throw InputError(*test, "", "sigma", "sigma and d differ from the training rows'");
      held_out_json = metricsJson(evaluate(result.model, *held_out));
      held_out_json["data"] = *test;
    }
    result.model.save(*out);
    writeJson(learnReportJson(result, *options, *data, *out, held_out_json), *report);
    return 0;
  };
}

}  // namespace unpile::cli
