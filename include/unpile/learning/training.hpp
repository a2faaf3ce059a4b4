#pragma once
// Training a SupportModel (`unpile learn`): a held-out test split and k folds,
// both grouped by pile (the pairs of one pile never straddle two parts), a small
// hyper-parameter grid chosen by the folds' mean log-loss, the model trained on
// the whole training split with the best point, and its test metrics.
#include <unpile/learning/support_model.hpp>
#include <unpile/learning/training_set.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace unpile {

struct LearnOptions {
  Learner learner = Learner::gbdt;
  int folds = 3;                 // >= 2
  double test_fraction = 0.25;   // of the piles, held out
  std::uint64_t seed = 1;
  std::vector<nlohmann::json> grid;  // empty: hyperGrid(learner)
};

// The piles of the rows in order of first appearance, then shuffled by the seed
// (the order the test split and the folds take them in).
std::vector<std::string> shuffledPiles(const std::vector<TrainingRow>& rows, std::uint64_t seed);

// Binary classification metrics at the threshold 0.5 (success rate = accuracy,
// thesis §5.5.1; balanced error rate eq. 5.30), and of the probabilities.
struct ClassifierMetrics {
  int rows = 0, positives = 0;
  int true_positives = 0, false_positives = 0, true_negatives = 0, false_negatives = 0;
  double accuracy = 0, precision = 0, recall = 0, balanced_error_rate = 0;
  double auc = 0;       // area under the ROC curve (ties count half)
  double log_loss = 0;  // mean -log p(true label), p clamped to [1e-15, 1 - 1e-15]
};
ClassifierMetrics classifierMetrics(const std::vector<double>& p, const std::vector<int>& labels);
nlohmann::json metricsJson(const ClassifierMetrics& m);

struct GridPoint {
  nlohmann::json params;
  double cv_log_loss = 0, cv_accuracy = 0;  // means over the folds
};

struct LearnResult {
  SupportModel model;
  std::vector<GridPoint> grid;
  int best = 0;  // index into grid
  int train_piles = 0, test_piles = 0, train_rows = 0;
  ClassifierMetrics test;
};

// Throws InputError (naming `name`) when the rows cannot be split (fewer than
// folds + 1 piles, or a training part with only one label).
LearnResult learnSupportModel(const TrainingTable& table, const LearnOptions& options, const std::string& name);

// The model's metrics on other rows (held-out piles of their own).
ClassifierMetrics evaluate(const SupportModel& model, const TrainingTable& table);

// The learn report (docs/format.md, "learn report"); `held_out` when --test was given.
nlohmann::json learnReportJson(const LearnResult& result, const LearnOptions& options, const std::string& data,
                               const std::string& model_file, const nlohmann::json& held_out = nullptr);

}  // namespace unpile
