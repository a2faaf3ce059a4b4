// evaluate: support classifiers and their decision makers on held-out piles,
// next to the random and highest-centre-of-mass DMs (thesis §5.5.4).
#include "commands.hpp"
#include "option_checks.hpp"

#include <unpile/core/error.hpp>
#include <unpile/evaluation/evaluation.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace unpile::cli {
namespace {

struct EvaluateArgs {
  std::string data, out_dir, curve_data, curve_model = "rf";
  std::vector<std::string> models;
  std::vector<double> curve_fractions = {0.125, 0.25, 0.5, 1.0};
  std::uint64_t seed = 1;
  int bins = 10, curve_folds = 3;
};

void checkSameFeatures(const FeatureOptions& expected, const FeatureOptions& got, const std::string& file) {
  if (got.sigma != expected.sigma || got.d != expected.d)
    throw InputError(file, "", "sigma", "sigma and d differ from those of the held-out rows");
}

// `curve_options`: the learning curve's options, each usable only with --curve-data.
int runEvaluate(const EvaluateArgs& a, const std::vector<const CLI::Option*>& curve_options) {
  for (const CLI::Option* option : curve_options)
    if (a.curve_data.empty() && option->count() > 0)
      throw InputError("unpile evaluate", "", option->get_name(), "only with --curve-data");
  const TrainingTable table = readTrainingCsv(a.data);
  if (table.rows.empty()) throw InputError(a.data, "", "rows", "no rows to evaluate on");
  const std::vector<HeldOutSet> sets = heldOutSets(table, a.data);
  std::vector<SupportModel> models;
  for (const std::string& file : a.models) {
    models.push_back(SupportModel::load(file));
    checkSameFeatures(table.options, models.back().featureOptions(), file);
  }
  std::optional<TrainingTable> training;
  if (!a.curve_data.empty()) {
    training = readTrainingCsv(a.curve_data);
    checkSameFeatures(table.options, training->options, a.curve_data);
  }
  // The folder is made only once everything is computed: no empty folder is left after an error.
  const std::filesystem::path dir(a.out_dir);
  const std::string report_file = (dir / "evaluate.json").string(), summary_file = (dir / "summary.csv").string(),
                    bins_file = (dir / "bins.csv").string(), sets_file = (dir / "sets.csv").string(),
                    curve_file = (dir / "learning_curve.csv").string();
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError(a.out_dir, "", "--out-dir", "is not a folder");
  try {
    if (std::filesystem::exists(dir)) {
      for (const std::string& file : {report_file, summary_file, bins_file, sets_file, curve_file})
        checkWritable(file);
    } else {
      checkWritable(a.out_dir);  // its parent folder exists and may be written
    }
  } catch (const std::runtime_error& e) {
    throw InputError(a.out_dir, "", "--out-dir", e.what());
  }

  std::vector<ModelEvaluation> evaluations;
  for (std::size_t k = 0; k < models.size(); ++k)
    evaluations.push_back(evaluateModel(a.models[k], models[k], table, sets, a.seed));
  EvaluationInputs inputs{a.data, a.seed, a.bins, a.curve_data, learnerFromName(a.curve_model)};
  std::vector<LearningCurvePoint> curve;
  if (training) {
    LearnOptions options;
    options.learner = inputs.curve_learner;
    options.seed = a.seed;
    options.folds = a.curve_folds;
    curve = learningCurve(*training, table, options, a.curve_fractions, a.curve_data);
  }
  const nlohmann::json report = evaluationJson(inputs, sets, table, evaluations, curve);
  // Every table is made before the first is written.
  const std::string summary = summaryCsv(report), bins = binsCsv(report), per_set = setsCsv(sets, evaluations);
  std::filesystem::create_directories(dir);
  writeText(summary, summary_file);
  writeText(bins, bins_file);
  writeText(per_set, sets_file);
  if (training) writeText(learningCurveCsv(curve), curve_file);
  else std::filesystem::remove(curve_file);  // an earlier run's curve is not this run's
  writeJson(report, report_file);
  std::cerr << "unpile evaluate: " << models.size() << " models on " << sets.size() << " sets of " << a.data
            << ", written to " << a.out_dir << "\n";
  return 0;
}

}  // namespace

Action addEvaluate(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  app.add_option("--data", a->data, "dataset CSV of held-out piles (unpile dataset on piles of other seeds)")
      ->required();
  app.add_option("--model", a->models, "a model file of unpile learn; repeat for several")->required();
  app.add_option("--out-dir", a->out_dir,
                 "folder for evaluate.json, summary.csv, bins.csv, sets.csv (and learning_curve.csv)")
      ->required();
  app.add_option("--seed", a->seed, "seed of the random DM and of the learning curve's piles and learner")
      ->check(seedValue());
  app.add_option("--bins", a->bins, "bins over [0, 1] of entropy, BER and success rate (thesis Figs. 5.17-5.19)")
      ->check(between(1, 100));
  app.add_option("--curve-data", a->curve_data,
                 "training CSV: also the learning curve (thesis Fig. 5.10), learn on fractions of its piles");
  const std::vector<const CLI::Option*> curve_options = {
      app.add_option("--curve-model", a->curve_model, "learner of the learning curve: rf, svm, mlp or gbdt")
          ->check(CLI::IsMember({"rf", "svm", "mlp", "gbdt"})),
      app.add_option("--curve-fractions", a->curve_fractions, "fractions of the training piles, each in (0, 1]")
          ->check(between(1e-6, 1.0)),
      app.add_option("--curve-folds", a->curve_folds, "cross-validation folds of each learning-curve model")
          ->check(between(2, 20))};
  return [a, curve_options] { return runEvaluate(*a, curve_options); };
}

}  // namespace unpile::cli
