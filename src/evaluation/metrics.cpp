// Criteria and baseline decision makers of thesis §5.5.4.
#include <unpile/evaluation/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace unpile {

double averageEntropy(const std::vector<double>& p) {
  if (p.empty()) return 0.0;
  double sum = 0.0;
  for (double q : p)
    for (double r : {q, 1.0 - q})
      if (r > 0.0) sum -= r * std::log2(r);  // 0 log 0 = 0
  return sum / static_cast<double>(p.size());
}

double balancedErrorRate(const std::vector<double>& p, const std::vector<int>& labels) {
  int wrong[2] = {0, 0}, count[2] = {0, 0};
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const int label = labels[k] == 1 ? 1 : 0;
    ++count[label];
    wrong[label] += (p[k] >= 0.5 ? 1 : 0) != label;
  }
  double sum = 0.0;
  int classes = 0;
  for (int label : {0, 1})
    if (count[label] > 0) {
      sum += static_cast<double>(wrong[label]) / count[label];
      ++classes;
    }
  return classes > 0 ? sum / classes : 0.0;
}

double successRate(const std::vector<double>& p, const std::vector<int>& labels) {
  if (labels.empty()) return 0.0;
  int right = 0;
  for (std::size_t k = 0; k < labels.size(); ++k) right += (p[k] >= 0.5 ? 1 : 0) == (labels[k] == 1 ? 1 : 0);
  return static_cast<double>(right) / static_cast<double>(labels.size());
}

double costMeanSquaredError(const std::vector<int>& chosen_cost, const std::vector<int>& least_cost) {
  if (chosen_cost.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t j = 0; j < chosen_cost.size(); ++j) {
    const double e = chosen_cost[j] - least_cost[j];
    sum += e * e;
  }
  return sum / static_cast<double>(chosen_cost.size());
}

int randomChoice(int objects, Random& random) { return random.index(objects); }

int highestChoice(const std::vector<double>& heights) {
  return static_cast<int>(std::max_element(heights.begin(), heights.end()) - heights.begin());
}

}  // namespace unpile
