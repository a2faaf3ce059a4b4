// Grouped splits, cross-validated grid search and metrics for `unpile learn`.
#include <unpile/core/error.hpp>
#include <unpile/learning/training.hpp>

#include "learning/classifier.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace unpile {
namespace {

struct Part {
  std::vector<PairFeatures> x;
  std::vector<int> y;
  void add(const TrainingRow& r) {
    x.push_back(r.features);
    y.push_back(r.label);
  }
  bool bothLabels() const {
    const int positives = std::accumulate(y.begin(), y.end(), 0);
    return positives > 0 && positives < static_cast<int>(y.size());
  }
};

SupportModel trainModel(Learner learner, const FeatureOptions& features, const nlohmann::json& params,
                        const Part& part, std::uint64_t seed) {
  const FeatureScaling scaling = FeatureScaling::fit(part.x);
  std::vector<PairFeatures> scaled;
  for (const PairFeatures& f : part.x) scaled.push_back(scaling.apply(f));
  return SupportModel(learner, features, scaling, params,
                      trainClassifier(learner, params, scaled, part.y, seed));
}

}  // namespace

std::vector<std::string> shuffledPiles(const std::vector<TrainingRow>& rows, std::uint64_t seed) {
  std::vector<std::string> piles;
  for (const TrainingRow& r : rows)
    if (std::find(piles.begin(), piles.end(), r.pile) == piles.end()) piles.push_back(r.pile);
  Random random(seed);
  for (int k = static_cast<int>(piles.size()) - 1; k > 0; --k) std::swap(piles[k], piles[random.index(k + 1)]);
  return piles;
}

ClassifierMetrics classifierMetrics(const std::vector<double>& p, const std::vector<int>& labels) {
  ClassifierMetrics m;
  m.rows = static_cast<int>(labels.size());
  double loss = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const bool predicted = p[i] >= 0.5, actual = labels[i] == 1;
    m.positives += actual;
    m.true_positives += predicted && actual;
    m.false_positives += predicted && !actual;
    m.true_negatives += !predicted && !actual;
    m.false_negatives += !predicted && actual;
    const double q = std::clamp(actual ? p[i] : 1.0 - p[i], 1e-15, 1.0 - 1e-15);
    loss -= std::log(q);
  }
  const int negatives = m.rows - m.positives;
  m.log_loss = m.rows > 0 ? loss / m.rows : 0.0;
  m.accuracy = m.rows > 0 ? double(m.true_positives + m.true_negatives) / m.rows : 0.0;
  const int called = m.true_positives + m.false_positives;
  m.precision = called > 0 ? double(m.true_positives) / called : 0.0;
  m.recall = m.positives > 0 ? double(m.true_positives) / m.positives : 0.0;
  const double fpr = negatives > 0 ? double(m.false_positives) / negatives : 0.0;
  m.balanced_error_rate = 0.5 * ((1.0 - m.recall) + fpr);
  // AUC by ranks (Mann-Whitney U), tied probabilities sharing their mean rank.
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  double rank_sum = 0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && p[order[j]] == p[order[i]]) ++j;
    const double rank = (i + 1 + j) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (labels[order[k]] == 1) rank_sum += rank;
    i = j;
  }
  if (m.positives > 0 && negatives > 0)
    m.auc = (rank_sum - m.positives * (m.positives + 1) / 2.0) / (double(m.positives) * negatives);
  return m;
}

nlohmann::json metricsJson(const ClassifierMetrics& m) {
  return {{"rows", m.rows}, {"positives", m.positives},
          {"confusion", {{"tp", m.true_positives}, {"fp", m.false_positives},
                         {"tn", m.true_negatives}, {"fn", m.false_negatives}}},
          {"accuracy", m.accuracy}, {"precision", m.precision}, {"recall", m.recall},
          {"balanced_error_rate", m.balanced_error_rate}, {"auc", m.auc}, {"log_loss", m.log_loss}};
}

LearnResult learnSupportModel(const TrainingTable& table, const LearnOptions& options, const std::string& name) {
  const std::vector<std::string> piles = shuffledPiles(table.rows, options.seed);
  const int n_test = static_cast<int>(std::ceil(options.test_fraction * piles.size()));
  if (static_cast<int>(piles.size()) - n_test < options.folds)
    throw InputError(name, "", "pile", std::to_string(piles.size()) + " piles: too few for a test split and " +
                                           std::to_string(options.folds) + " folds");
  // Part of each pile: -1 test, else its fold.
  std::map<std::string, int> part_of;
  for (int k = 0; k < static_cast<int>(piles.size()); ++k)
    part_of[piles[k]] = k < n_test ? -1 : (k - n_test) % options.folds;

  Part train, test;
  std::vector<Part> fold_train(options.folds), fold_test(options.folds);
  for (const TrainingRow& r : table.rows) {
    const int part = part_of[r.pile];
    (part < 0 ? test : train).add(r);
    if (part < 0) continue;
    for (int f = 0; f < options.folds; ++f) (f == part ? fold_test : fold_train)[f].add(r);
  }
  for (const Part* p : {&train, &test})
    if (!p->bothLabels()) throw InputError(name, "", "label", "the training or test split has only one label");
  for (const Part& p : fold_train)
    if (!p.bothLabels()) throw InputError(name, "", "label", "a cross-validation fold has only one label");

  const std::vector<nlohmann::json> grid = options.grid.empty() ? hyperGrid(options.learner) : options.grid;
  std::vector<GridPoint> points;
  int best = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    GridPoint point{grid[g]};
    for (int f = 0; f < options.folds; ++f) {
      const SupportModel model = trainModel(options.learner, table.options, grid[g], fold_train[f], options.seed);
      const ClassifierMetrics m = classifierMetrics(model.probabilities(fold_test[f].x), fold_test[f].y);
      point.cv_log_loss += m.log_loss / options.folds;
      point.cv_accuracy += m.accuracy / options.folds;
    }
    points.push_back(point);
    if (point.cv_log_loss < points[best].cv_log_loss) best = static_cast<int>(g);
  }
  SupportModel model = trainModel(options.learner, table.options, grid[best], train, options.seed);
  const ClassifierMetrics metrics = classifierMetrics(model.probabilities(test.x), test.y);
  return LearnResult{std::move(model), points, best, static_cast<int>(piles.size()) - n_test, n_test,
                     static_cast<int>(train.y.size()), metrics};
}

ClassifierMetrics evaluate(const SupportModel& model, const TrainingTable& table) {
  Part part;
  for (const TrainingRow& r : table.rows) part.add(r);
  return classifierMetrics(model.probabilities(part.x), part.y);
}

nlohmann::json learnReportJson(const LearnResult& result, const LearnOptions& options, const std::string& data,
                               const std::string& model_file, const nlohmann::json& held_out) {
  nlohmann::json grid = nlohmann::json::array();
  for (const GridPoint& g : result.grid)
    grid.push_back({{"params", g.params}, {"cv_log_loss", g.cv_log_loss}, {"cv_accuracy", g.cv_accuracy}});
  return {{"data", data},
          {"model", model_file},
          {"learner", learnerName(options.learner)},
          {"seed", options.seed},
          {"folds", options.folds},
          {"test_fraction", options.test_fraction},
          {"features", {{"sigma", result.model.featureOptions().sigma}, {"d", result.model.featureOptions().d}}},
          {"piles", {{"train", result.train_piles}, {"test", result.test_piles}}},
          {"train_rows", result.train_rows},
          {"grid", grid},
          {"params", result.grid[result.best].params},
          {"test", metricsJson(result.test)},
          {"held_out", held_out}};
}

}  // namespace unpile
