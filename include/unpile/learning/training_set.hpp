#pragma once
// Training rows of thesis §5.5.1: from a settled pile and its scan, sets of m
// objects drawn at random from the visible layer (the incomplete detections);
// one row per ordered pair (X, Y) of a set with F(X, Y) (eq. 5.16) and the label
// SUPP(X, Y) of the whole pile. The CSV is docs/format.md's "Dataset CSV".
#include <unpile/core/random.hpp>
#include <unpile/learning/features.hpp>

#include <string>
#include <vector>

namespace unpile {

struct TrainingRow {
  std::string pile, kind;
  int set = 0;
  std::string x, y;  // object ids
  PairFeatures features{};
  int label = 0;     // 1: X supports Y
};

// Up to `count` different sets of min(m, visible.size()) distinct objects of
// `visible` each (fewer when 2 * count draws find no more), every set in scene
// order; none when fewer than two objects are visible.
std::vector<std::vector<int>> drawDetectedSets(const std::vector<int>& visible, int m, int count, Random& random);

// The static objects of `full` and the objects of `set`, in scene order: what a
// detector that found only `set` would report.
Scene detectedScene(const Scene& full, const std::vector<int>& set);

// The rows of one set. supports[i]: the objects of `full` that object i supports
// (the labels: SUPP from analyze, or what moved when i was removed).
std::vector<TrainingRow> setRows(const std::string& pile, const std::string& kind, int set_index, const Scene& full,
                                 const std::vector<int>& set, const std::vector<std::vector<int>>& supports,
                                 const Vec3List& cloud_W, const FeatureOptions& options);

// CSV text: the header line, and one line per row (numbers as the shortest
// decimal that reads back to the same double).
std::string csvHeader();
std::string csvLine(const TrainingRow& row, const FeatureOptions& options);

struct TrainingTable {
  std::vector<TrainingRow> rows;
  FeatureOptions options;  // the sigma and d of every row
};
// Reads what csvHeader/csvLine write; throws InputError naming the file, the
// line and the column on anything else.
TrainingTable readTrainingCsv(const std::string& path);

}  // namespace unpile
