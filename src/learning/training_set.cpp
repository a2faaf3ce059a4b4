// Incomplete detections, their pair rows, and the dataset CSV (thesis §5.5.1).
#include <unpile/core/csv.hpp>
#include <unpile/core/decimal.hpp>
#include <unpile/core/error.hpp>
#include <unpile/learning/training_set.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

namespace unpile {
namespace {

// Leading columns before the features, and the label after them.
const std::vector<std::string>& leadingColumns() {
  static const std::vector<std::string> columns = {"pile", "kind", "set", "x", "y", "sigma", "d"};
  return columns;
}

}  // namespace

std::vector<std::vector<int>> drawDetectedSets(const std::vector<int>& visible, int m, int count, Random& random) {
  std::vector<std::vector<int>> sets;
  const int size = std::min<int>(m, static_cast<int>(visible.size()));
  if (size < 2) return sets;
  // A small layer has fewer subsets than `count`: stop after as many draws
  // again as were asked for, rather than repeat rows.
  for (int draw = 0; draw < 2 * count && static_cast<int>(sets.size()) < count; ++draw) {
    std::vector<int> pool = visible;
    // Partial Fisher-Yates: the first `size` entries are a uniform random subset.
    for (int k = 0; k < size; ++k) std::swap(pool[k], pool[k + random.index(static_cast<int>(pool.size()) - k)]);
    std::vector<int> set(pool.begin(), pool.begin() + size);
    std::sort(set.begin(), set.end());
    if (std::find(sets.begin(), sets.end(), set) == sets.end()) sets.push_back(std::move(set));
  }
  return sets;
}

Scene detectedScene(const Scene& full, const std::vector<int>& set) {
  Scene detected;
  for (int i = 0; i < static_cast<int>(full.objects.size()); ++i)
    if (full.objects[i].is_static || std::binary_search(set.begin(), set.end(), i))
      detected.objects.push_back(full.objects[i]);
  return detected;
}

std::vector<TrainingRow> setRows(const std::string& pile, const std::string& kind, int set_index, const Scene& full,
                                 const std::vector<int>& set, const std::vector<std::vector<int>>& supports,
                                 const Vec3List& cloud_W, const FeatureOptions& options) {
  const Scene detected = detectedScene(full, set);
  const std::vector<ObjectFeatures> features = detectedFeatures(detected, cloud_W, options);
  std::vector<TrainingRow> rows;
  for (std::size_t a = 0; a < set.size(); ++a)
    for (std::size_t b = 0; b < set.size(); ++b) {
      if (a == b) continue;
      TrainingRow row;
      row.pile = pile;
      row.kind = kind;
      row.set = set_index;
      row.x = full.objects[set[a]].id;
      row.y = full.objects[set[b]].id;
      row.features = pairFeatures(features[a], features[b]);
      const std::vector<int>& s = supports[set[a]];
      row.label = std::find(s.begin(), s.end(), set[b]) != s.end() ? 1 : 0;
      rows.push_back(std::move(row));
    }
  return rows;
}

namespace {

// Every column in order: the leading ones, the features, the label.
std::vector<std::string> datasetColumns() {
  std::vector<std::string> columns = leadingColumns();
  for (const std::string& c : pairFeatureNames()) columns.push_back(c);
  columns.push_back("label");
  return columns;
}

}  // namespace

std::string csvHeader() {
  std::string line;
  for (const std::string& c : datasetColumns()) line += (line.empty() ? "" : ",") + c;
  return line + "\n";
}

std::string csvLine(const TrainingRow& row, const FeatureOptions& options) {
  std::string line = csvField(row.pile) + "," + csvField(row.kind) + "," + std::to_string(row.set) + "," +
                     csvField(row.x) + "," + csvField(row.y) + "," +
                     shortestDecimal(options.sigma) + "," + shortestDecimal(options.d) + ",";
  for (double v : row.features) line += shortestDecimal(v) + ",";
  return line + std::to_string(row.label) + "\n";
}

TrainingTable readTrainingCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", "cannot open the file");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != csvHeader())
    throw InputError(path, "", "", "line 1: not an unpile dataset header (expected " +
                                       csvHeader().substr(0, csvHeader().size() - 1) + ")");
  const std::vector<std::string> columns = datasetColumns();
  std::vector<std::string> cells;
  TrainingTable table;
  const std::size_t lead = leadingColumns().size();
  for (int line_number = 2, lines = 1; readCsvRecord(in, cells, lines); line_number = lines + 1) {
    if (cells.size() == 1 && cells[0].empty()) continue;
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (cells.size() != columns.size())
      throw InputError(path, "", "", where + std::to_string(cells.size()) + " columns, expected " +
                                         std::to_string(columns.size()));
    auto value = [&](std::size_t c) {
      double v = 0;
      const std::string& s = cells[c];
      const auto result = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || result.ec != std::errc() || result.ptr != s.data() + s.size() || !std::isfinite(v))
        throw InputError(path, "", columns[c], where + "'" + s + "' is not a finite number");
      return v;
    };
    TrainingRow row;
    row.pile = cells[0];
    row.kind = cells[1];
    row.set = static_cast<int>(value(2));
    row.x = cells[3];
    row.y = cells[4];
    const FeatureOptions options{value(5), value(6)};
    if (!(options.sigma > 0) || !(options.d > 0))
      throw InputError(path, "", "sigma", where + "sigma and d must be positive distances");
    if (table.rows.empty()) table.options = options;
    else if (options.sigma != table.options.sigma || options.d != table.options.d)
      throw InputError(path, "", "sigma", where + "sigma and d differ from the first row's");
    for (int j = 0; j < kPairFeatureCount; ++j) row.features[j] = value(lead + j);
    const double label = value(columns.size() - 1);
    if (label != 0 && label != 1) throw InputError(path, "", "label", where + "expected 0 or 1");
    row.label = static_cast<int>(label);
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) throw InputError(path, "", "", "no rows");
  return table;
}

}  // namespace unpile
