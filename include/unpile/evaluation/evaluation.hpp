#pragma once
// `unpile evaluate` (thesis §5.5.4): support classifiers and their decision
// makers measured on the rows of held-out piles (a dataset CSV of other seeds),
// per kind of pile, next to the random and the highest-centre-of-mass DMs.
#include <unpile/evaluation/metrics.hpp>
#include <unpile/learning/support_model.hpp>
#include <unpile/learning/training.hpp>
#include <unpile/learning/training_set.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace unpile {

// One held-out incomplete set I_m,j: its objects and where their pairs are.
struct HeldOutSet {
  std::string pile, kind;
  int set = 0;
  std::vector<std::string> ids;  // its objects, in order of first appearance
  std::vector<double> heights;   // of each centroid above the floor (h_x, eq. 5.15)
  std::vector<int> rows;         // rows[i * n + j]: the table row of the pair (i, j); -1 on the diagonal
  std::vector<int> true_cost;    // removing each object in the labelled world: how many of the set it supports (5.23)
};
// The sets of the table in order of first appearance. Throws InputError naming
// `name` and the set when a set lacks a pair or repeats one.
std::vector<HeldOutSet> heldOutSets(const TrainingTable& table, const std::string& name);

// One set as one model's DM and the two baselines saw it.
struct SetOutcome {
  double entropy = 0, balanced_error_rate = 0, success_rate = 0;  // of the model's pairs
  int least_cost = 0;                                              // MPC_j of eq. 5.28
  int model_cost = 0, random_cost = 0, highest_cost = 0;           // DMC_j of each DM
};

struct ModelEvaluation {
  std::string name;              // as given (the model file)
  Learner learner = Learner::gbdt;
  std::vector<double> p;         // P(SUPP) of every table row
  std::vector<SetOutcome> sets;  // parallel to the held-out sets
};

// The random DM of set k draws from Random::stream(seed, k): the same for every model.
ModelEvaluation evaluateModel(const std::string& name, const SupportModel& model, const TrainingTable& table,
                              const std::vector<HeldOutSet>& sets, std::uint64_t seed);

// Figs. 5.17-5.19: the sets binned by a criterion of the model's pairs.
enum class Criterion { kEntropy, kBalancedErrorRate, kSuccessRate };
const char* criterionName(Criterion criterion);  // "entropy", "balanced_error_rate", "success_rate"

struct LearningCurvePoint {
  double fraction = 0;
  int piles = 0, rows = 0;
  ClassifierMetrics held_out;
};
// Fig. 5.10: `learn` (learnSupportModel, which holds its own test split out of
// what it is given) on the first ceil(f * piles) piles of `training`, shuffled by
// the seed, for each fraction f, measured on `held_out`. rows: the rows trained on.
std::vector<LearningCurvePoint> learningCurve(const TrainingTable& training, const TrainingTable& held_out,
                                              const LearnOptions& options, const std::vector<double>& fractions,
                                              const std::string& name);

// The files of an evaluation (docs/format.md, "evaluate report").
struct EvaluationInputs {
  std::string data;
  std::uint64_t seed = 1;
  int bins = 10;
  std::string curve_data;  // empty: no learning curve
  Learner curve_learner = Learner::rf;
};
nlohmann::json evaluationJson(const EvaluationInputs& inputs, const std::vector<HeldOutSet>& sets,
                              const TrainingTable& table, const std::vector<ModelEvaluation>& models,
                              const std::vector<LearningCurvePoint>& curve);
// summary.csv: one line per model and kind (and "all"); bins.csv: per model, kind,
// criterion and bin; sets.csv: per model and set; learning_curve.csv.
std::string summaryCsv(const nlohmann::json& report);
std::string binsCsv(const nlohmann::json& report);
std::string setsCsv(const std::vector<HeldOutSet>& sets, const std::vector<ModelEvaluation>& models);
std::string learningCurveCsv(const std::vector<LearningCurvePoint>& curve);

}  // namespace unpile
