// The evaluate report and its CSV tables (docs/format.md, "evaluate report").
#include <unpile/core/csv.hpp>
#include <unpile/core/decimal.hpp>
#include <unpile/evaluation/evaluation.hpp>

#include <algorithm>
#include <cmath>

namespace unpile {
namespace {

std::vector<std::string> kindsOf(const std::vector<HeldOutSet>& sets) {
  std::vector<std::string> kinds = {"all"};
  for (const HeldOutSet& s : sets)
    if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) kinds.push_back(s.kind);
  return kinds;
}

bool inKind(const HeldOutSet& s, const std::string& kind) { return kind == "all" || s.kind == kind; }

nlohmann::json costErrors(const std::vector<const SetOutcome*>& outcomes) {
  std::vector<int> least, model, random, highest;
  for (const SetOutcome* o : outcomes) {
    least.push_back(o->least_cost);
    model.push_back(o->model_cost);
    random.push_back(o->random_cost);
    highest.push_back(o->highest_cost);
  }
  return {{"model", costMeanSquaredError(model, least)},
          {"random", costMeanSquaredError(random, least)},
          {"highest", costMeanSquaredError(highest, least)}};
}

nlohmann::json kindSummary(const std::string& kind, const std::vector<HeldOutSet>& sets, const TrainingTable& table,
                           const ModelEvaluation& m) {
  std::vector<double> p;
  std::vector<int> labels;
  std::vector<const SetOutcome*> outcomes;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (!inKind(sets[k], kind)) continue;
    outcomes.push_back(&m.sets[k]);
    for (int r : sets[k].rows)
      if (r >= 0) {
        p.push_back(m.p[r]);
        labels.push_back(table.rows[r].label);
      }
  }
  const ClassifierMetrics c = classifierMetrics(p, labels);
  const int negatives = c.rows - c.positives;
  return {{"kind", kind},
          {"sets", outcomes.size()},
          {"pairs", c.rows},
          {"positives", c.positives},
          {"success_rate", successRate(p, labels)},
          {"balanced_error_rate", balancedErrorRate(p, labels)},
          {"roc", {{"false_positive_rate", negatives > 0 ? double(c.false_positives) / negatives : 0.0},
                   {"true_positive_rate", c.recall}}},
          {"average_entropy", averageEntropy(p)},
          {"mse_cost", costErrors(outcomes)}};
}

double criterionOf(const SetOutcome& o, Criterion c) {
  switch (c) {
    case Criterion::kEntropy: return o.entropy;
    case Criterion::kBalancedErrorRate: return o.balanced_error_rate;
    case Criterion::kSuccessRate: return o.success_rate;
  }
  return 0.0;
}

// Equal bins over [0, 1] (every criterion lies there); 1 falls into the last.
nlohmann::json binsOf(const std::vector<HeldOutSet>& sets, const ModelEvaluation& m, int bins) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& kind : kindsOf(sets))
    for (Criterion c : {Criterion::kEntropy, Criterion::kBalancedErrorRate, Criterion::kSuccessRate}) {
      std::vector<std::vector<const SetOutcome*>> binned(bins);
      for (std::size_t k = 0; k < sets.size(); ++k)
        if (inKind(sets[k], kind)) {
          const int b = std::clamp(static_cast<int>(std::floor(criterionOf(m.sets[k], c) * bins)), 0, bins - 1);
          binned[b].push_back(&m.sets[k]);
        }
      for (int b = 0; b < bins; ++b)
        if (!binned[b].empty())
          out.push_back({{"kind", kind},
                         {"criterion", criterionName(c)},
                         {"low", static_cast<double>(b) / bins},
                         {"high", static_cast<double>(b + 1) / bins},
                         {"sets", binned[b].size()},
                         {"mse_cost", costErrors(binned[b])}});
    }
  return out;
}

std::string mseColumns(const nlohmann::json& mse) {
  return shortestDecimal(mse["model"].get<double>()) + "," + shortestDecimal(mse["random"].get<double>()) + "," +
         shortestDecimal(mse["highest"].get<double>());
}

}  // namespace

nlohmann::json evaluationJson(const EvaluationInputs& inputs, const std::vector<HeldOutSet>& sets,
                              const TrainingTable& table, const std::vector<ModelEvaluation>& models,
                              const std::vector<LearningCurvePoint>& curve) {
  nlohmann::json report = {{"data", inputs.data},  {"seed", inputs.seed},      {"bins", inputs.bins},
                           {"sets", sets.size()},  {"pairs", table.rows.size()}, {"kinds", kindsOf(sets)},
                           {"models", nlohmann::json::array()}};
  for (const ModelEvaluation& m : models) {
    nlohmann::json by_kind = nlohmann::json::array();
    for (const std::string& kind : kindsOf(sets)) by_kind.push_back(kindSummary(kind, sets, table, m));
    report["models"].push_back({{"name", m.name},
                                {"learner", learnerName(m.learner)},
                                {"by_kind", by_kind},
                                {"bins", binsOf(sets, m, inputs.bins)}});
  }
  report["learning_curve"] = nullptr;
  if (!inputs.curve_data.empty()) {
    nlohmann::json points = nlohmann::json::array();
    for (const LearningCurvePoint& c : curve)
      points.push_back({{"fraction", c.fraction},
                        {"piles", c.piles},
                        {"rows", c.rows},
                        {"success_rate", c.held_out.accuracy},
                        {"balanced_error_rate", c.held_out.balanced_error_rate}});
    report["learning_curve"] = {
        {"data", inputs.curve_data}, {"learner", learnerName(inputs.curve_learner)}, {"points", points}};
  }
  return report;
}

std::string summaryCsv(const nlohmann::json& report) {
  std::string csv =
      "model,learner,kind,sets,pairs,success_rate,balanced_error_rate,false_positive_rate,true_positive_rate,"
      "average_entropy,mse_cost_model,mse_cost_random,mse_cost_highest\n";
  for (const nlohmann::json& m : report["models"])
    for (const nlohmann::json& k : m["by_kind"])
      csv += csvField(m["name"].get<std::string>()) + "," + csvField(m["learner"].get<std::string>()) + "," +
             csvField(k["kind"].get<std::string>()) + "," + std::to_string(k["sets"].get<int>()) + "," +
             std::to_string(k["pairs"].get<int>()) + "," +
             shortestDecimal(k["success_rate"].get<double>()) + "," +
             shortestDecimal(k["balanced_error_rate"].get<double>()) + "," +
             shortestDecimal(k["roc"]["false_positive_rate"].get<double>()) + "," +
             shortestDecimal(k["roc"]["true_positive_rate"].get<double>()) + "," +
             shortestDecimal(k["average_entropy"].get<double>()) + "," + mseColumns(k["mse_cost"]) + "\n";
  return csv;
}

std::string binsCsv(const nlohmann::json& report) {
  std::string csv = "model,kind,criterion,low,high,sets,mse_cost_model,mse_cost_random,mse_cost_highest\n";
  for (const nlohmann::json& m : report["models"])
    for (const nlohmann::json& b : m["bins"])
      csv += csvField(m["name"].get<std::string>()) + "," + csvField(b["kind"].get<std::string>()) + "," +
             csvField(b["criterion"].get<std::string>()) + "," + shortestDecimal(b["low"].get<double>()) + "," +
             shortestDecimal(b["high"].get<double>()) + "," + std::to_string(b["sets"].get<int>()) + "," +
             mseColumns(b["mse_cost"]) + "\n";
  return csv;
}

std::string setsCsv(const std::vector<HeldOutSet>& sets, const std::vector<ModelEvaluation>& models) {
  std::string csv =
      "model,pile,kind,set,objects,entropy,balanced_error_rate,success_rate,least_cost,model_cost,random_cost,"
      "highest_cost\n";
  for (const ModelEvaluation& m : models)
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const SetOutcome& o = m.sets[k];
      csv += csvField(m.name) + "," + csvField(sets[k].pile) + "," + csvField(sets[k].kind) + "," +
             std::to_string(sets[k].set) + "," + std::to_string(sets[k].ids.size()) + "," +
             shortestDecimal(o.entropy) + "," + shortestDecimal(o.balanced_error_rate) + "," +
             shortestDecimal(o.success_rate) + "," +
             std::to_string(o.least_cost) + "," + std::to_string(o.model_cost) + "," + std::to_string(o.random_cost) +
             "," + std::to_string(o.highest_cost) + "\n";
    }
  return csv;
}

std::string learningCurveCsv(const std::vector<LearningCurvePoint>& curve) {
  std::string csv = "fraction,piles,rows,success_rate,balanced_error_rate\n";
  for (const LearningCurvePoint& c : curve)
    csv += shortestDecimal(c.fraction) + "," + std::to_string(c.piles) + "," + std::to_string(c.rows) + "," +
           shortestDecimal(c.held_out.accuracy) + "," + shortestDecimal(c.held_out.balanced_error_rate) + "\n";
  return csv;
}

}  // namespace unpile
