// Held-out sets, each model's DM against the baselines, the learning curve (thesis §5.5.4).
#include <unpile/core/error.hpp>
#include <unpile/evaluation/evaluation.hpp>
#include <unpile/worlds/expected_cost.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace unpile {
namespace {

int indexOf(std::vector<std::string>& ids, const std::string& id) {
  const auto it = std::find(ids.begin(), ids.end(), id);
  if (it != ids.end()) return static_cast<int>(it - ids.begin());
  ids.push_back(id);
  return static_cast<int>(ids.size()) - 1;
}

// Probabilities of exactly 0 or 1 that contradict transitivity leave no
// consistent world of non-zero weight; 1e-9 inside [0, 1] every world keeps one
// and no expected cost moves by more than about 1e-9 per pair.
constexpr double kCertaintyMargin = 1e-9;

}  // namespace

std::vector<HeldOutSet> heldOutSets(const TrainingTable& table, const std::string& name) {
  std::map<std::pair<std::string, int>, std::size_t> where;
  std::vector<HeldOutSet> sets;
  std::vector<std::vector<std::pair<int, int>>> pairs;  // per set: (x, y) of its rows
  std::vector<std::vector<int>> row_of;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const TrainingRow& row = table.rows[r];
    const auto [it, added] = where.try_emplace({row.pile, row.set}, sets.size());
    if (added) {
      sets.push_back(HeldOutSet{row.pile, row.kind, row.set, {}, {}, {}, {}});
      pairs.emplace_back();
      row_of.emplace_back();
    }
    HeldOutSet& s = sets[it->second];
    const int x = indexOf(s.ids, row.x), y = indexOf(s.ids, row.y);
    if (s.heights.size() < s.ids.size()) s.heights.resize(s.ids.size(), 0.0);
    s.heights[x] = row.features[0];  // h_x
    s.heights[y] = row.features[1];  // h_y
    pairs[it->second].push_back({x, y});
    row_of[it->second].push_back(static_cast<int>(r));
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    HeldOutSet& s = sets[k];
    const int n = static_cast<int>(s.ids.size());
    const std::string set_name = s.pile + " set " + std::to_string(s.set);
    s.rows.assign(static_cast<std::size_t>(n) * n, -1);
    s.true_cost.assign(n, 0);
    for (std::size_t e = 0; e < pairs[k].size(); ++e) {
      const auto [x, y] = pairs[k][e];
      int& slot = s.rows[static_cast<std::size_t>(x) * n + y];
      if (x == y || slot != -1)
        throw InputError(name, set_name, "x", "the pair (" + s.ids[x] + ", " + s.ids[y] + ") is repeated or reflexive");
      slot = row_of[k][e];
      s.true_cost[x] += table.rows[slot].label;
    }
    if (static_cast<int>(pairs[k].size()) != n * (n - 1))
      throw InputError(name, set_name, "x", "has " + std::to_string(pairs[k].size()) + " pairs of " +
                                                std::to_string(n) + " objects, not every ordered pair");
  }
  return sets;
}

ModelEvaluation evaluateModel(const std::string& name, const SupportModel& model, const TrainingTable& table,
                              const std::vector<HeldOutSet>& sets, std::uint64_t seed) {
  ModelEvaluation e{name, model.learner(), {}, {}};
  std::vector<PairFeatures> features;
  for (const TrainingRow& r : table.rows) features.push_back(r.features);
  e.p = model.probabilities(features);
  for (std::size_t r = 0; r < e.p.size(); ++r)
    if (!(e.p[r] >= 0.0 && e.p[r] <= 1.0))
      throw InputError(name, "", "model", "gave no probability (" + std::to_string(e.p[r]) + ") for row " +
                                              std::to_string(r + 1) + " of the held-out data");
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const HeldOutSet& s = sets[k];
    const int n = static_cast<int>(s.ids.size());
    SupportMatrix matrix(n, 0.0);
    std::vector<double> p;
    std::vector<int> labels;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int r = s.rows[static_cast<std::size_t>(i) * n + j];
        if (r < 0) continue;
        matrix(i, j) = std::clamp(e.p[r], kCertaintyMargin, 1.0 - kCertaintyMargin);
        p.push_back(e.p[r]);
        labels.push_back(table.rows[r].label);
      }
    SetOutcome o;
    o.entropy = averageEntropy(p);
    o.balanced_error_rate = balancedErrorRate(p, labels);
    o.success_rate = successRate(p, labels);
    o.least_cost = *std::min_element(s.true_cost.begin(), s.true_cost.end());
    o.model_cost = s.true_cost[decideRemoval(matrix, s.heights).choice];
    Random random = Random::stream(seed, k);
    o.random_cost = s.true_cost[randomChoice(n, random)];
    o.highest_cost = s.true_cost[highestChoice(s.heights)];
    e.sets.push_back(o);
  }
  return e;
}

const char* criterionName(Criterion criterion) {
  switch (criterion) {
    case Criterion::kEntropy: return "entropy";
    case Criterion::kBalancedErrorRate: return "balanced_error_rate";
    case Criterion::kSuccessRate: return "success_rate";
  }
  return "";
}

std::vector<LearningCurvePoint> learningCurve(const TrainingTable& training, const TrainingTable& held_out,
                                              const LearnOptions& options, const std::vector<double>& fractions,
                                              const std::string& name) {
  const std::vector<std::string> piles = shuffledPiles(training.rows, options.seed);
  std::vector<LearningCurvePoint> curve;
  for (double f : fractions) {
    const int count = static_cast<int>(std::ceil(f * static_cast<double>(piles.size())));
    const std::vector<std::string> chosen(piles.begin(), piles.begin() + count);
    TrainingTable part{{}, training.options};
    for (const TrainingRow& r : training.rows)
      if (std::find(chosen.begin(), chosen.end(), r.pile) != chosen.end()) part.rows.push_back(r);
    std::ostringstream part_name;
    part_name << name << " (fraction " << f << ": " << count << " of " << piles.size() << " piles)";
    const LearnResult result = learnSupportModel(part, options, part_name.str());
    curve.push_back({f, count, result.train_rows, evaluate(result.model, held_out)});
  }
  return curve;
}

}  // namespace unpile
