// Incomplete sets, their labelled rows and the dataset CSV (thesis §5.5.1).
#include <unpile/core/error.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/learning/training_set.hpp>

#include "../common/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace unpile {
namespace {

using test::box;

TEST(DetectedSets, DistinctVisibleObjectsInSceneOrderFromTheSeed) {
  const std::vector<int> visible = {1, 3, 4, 7, 8, 9, 12};
  Random a(5), b(5);
  const auto sets = drawDetectedSets(visible, 3, 50, a);
  EXPECT_EQ(sets, drawDetectedSets(visible, 3, 50, b));
  ASSERT_LE(sets.size(), 35u);
  std::set<std::vector<int>> different;
  for (const auto& s : sets) {
    ASSERT_EQ(s.size(), 3u);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), 3u);
    for (int i : s) EXPECT_TRUE(std::count(visible.begin(), visible.end(), i));
    different.insert(s);
  }
  EXPECT_EQ(different.size(), sets.size());  // no set twice
  EXPECT_GT(sets.size(), 25u);              // and 100 draws find most of the 35 subsets
  Random c(1);
  EXPECT_EQ(drawDetectedSets({2, 5}, 5, 2, c), (std::vector<std::vector<int>>{{2, 5}}));  // the one subset, once
  EXPECT_TRUE(drawDetectedSets({2}, 5, 2, c).empty());
}

// floor, A on the floor, B on A, C on B: with B undetected, the label of (A, C)
// is still SUPP(A, C) of the whole pile.
TEST(SetRows, SupportThroughAnUndetectedObjectIsLabelled) {
  Scene full{{box("floor", Vec3(4, 4, 0.2), Vec3(0, 0, -0.1), true), box("A", Vec3(1, 1, 0.5), Vec3(0, 0, 0.25)),
              box("B", Vec3(1, 1, 0.5), Vec3(0, 0, 0.75)), box("C", Vec3(1, 1, 0.5), Vec3(0, 0, 1.25))}};
  const SceneAnalysis analysis = analyzeScene(full);
  const Vec3List cloud = {Vec3(-0.5, 0, 0.25), Vec3(-0.5, 0, 0.75), Vec3(-0.5, 0, 1.25)};
  const std::vector<TrainingRow> rows =
      setRows("pile", "box", 3, full, {1, 3}, analysis.support.supports, cloud, FeatureOptions{});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].x, "A");
  EXPECT_EQ(rows[0].y, "C");
  EXPECT_EQ(rows[0].label, 1);
  EXPECT_EQ(rows[1].x, "C");
  EXPECT_EQ(rows[1].label, 0);
  EXPECT_EQ(rows[0].set, 3);
  // The detected scene holds the floor and the set only.
  EXPECT_EQ(detectedScene(full, {1, 3}).idsOf({0, 1, 2}), (std::vector<std::string>{"floor", "A", "C"}));
  // Heights from the detected scene's floor (top at z = 0).
  EXPECT_NEAR(rows[0].features[0], 0.25, 1e-12);
  EXPECT_NEAR(rows[0].features[1], 1.25, 1e-12);
}

class Csv : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("unpile_csv_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".csv");
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void write(const std::string& text) { std::ofstream(path_) << text; }
  std::string expectError(const std::string& text) {
    write(text);
    try {
      readTrainingCsv(path_.string());
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  std::filesystem::path path_;
};

TEST_F(Csv, RowsReadBackBitForBit) {
  TrainingRow row{"box-000001", "box", 2, "B1", "B7", {}, 1};
  for (int j = 0; j < kPairFeatureCount; ++j) row.features[j] = 0.1 * j - 1.0 / 3.0 + 1e-17 * j;
  const FeatureOptions options{0.07, 0.3};
  write(csvHeader() + csvLine(row, options));
  const TrainingTable table = readTrainingCsv(path_.string());
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0].features, row.features);
  EXPECT_EQ(table.rows[0].pile, "box-000001");
  EXPECT_EQ(table.rows[0].y, "B7");
  EXPECT_EQ(table.rows[0].label, 1);
  EXPECT_EQ(table.options.sigma, 0.07);
  EXPECT_EQ(table.options.d, 0.3);
}

// Object ids and pile names are free text: a comma, a quote or a line end in
// one is quoted (RFC 4180) and reads back as written, and the line numbers of
// the rows after it still count the file's lines.
TEST_F(Csv, IdsWithCommasQuotesAndLineEndsReadBack) {
  TrainingRow odd{"pile, \"the first\"", "box", 1, "B,1", "two\nlines", {}, 0};
  TrainingRow plain{"p", "box", 2, "A", "B", {}, 1};
  plain.features[3] = 7.5;  // bb_ymin
  const std::string text = csvHeader() + csvLine(odd, FeatureOptions{}) + csvLine(plain, FeatureOptions{});
  EXPECT_NE(text.find("\"pile, \"\"the first\"\"\",box,1,\"B,1\",\"two\nlines\","), std::string::npos) << text;
  write(text);
  const TrainingTable table = readTrainingCsv(path_.string());
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].pile, odd.pile);
  EXPECT_EQ(table.rows[0].x, odd.x);
  EXPECT_EQ(table.rows[0].y, odd.y);
  EXPECT_EQ(table.rows[1].x, "A");
  std::string bad = csvLine(plain, FeatureOptions{});
  bad.replace(bad.find("7.5"), 3, "zz");
  const std::string message = expectError(csvHeader() + csvLine(odd, FeatureOptions{}) + bad);
  EXPECT_NE(message.find("field 'bb_ymin': line 4: 'zz'"), std::string::npos) << message;
}

TEST_F(Csv, BadInputNamesTheFileLineAndColumn) {
  TrainingRow row{"p", "box", 0, "A", "B", {}, 0};
  row.features[3] = 7.5;  // bb_ymin
  std::string line = csvLine(row, FeatureOptions{});
  const std::string file = path_.string();
  EXPECT_NE(expectError("pile,x\n").find(file + ": line 1: not an unpile dataset header"), std::string::npos);
  std::string bad = line;
  bad.replace(bad.find("7.5"), 3, "zz");
  const std::string message = expectError(csvHeader() + line + bad);
  EXPECT_NE(message.find(file + ": field 'bb_ymin': line 3: 'zz' is not a finite number"), std::string::npos)
      << message;
  std::string label = line;
  label.replace(label.size() - 2, 1, "2");
  EXPECT_NE(expectError(csvHeader() + label).find("field 'label'"), std::string::npos);
  EXPECT_NE(expectError(csvHeader() + "a,b\n").find("line 2: 2 columns, expected 28"), std::string::npos);
  EXPECT_NE(expectError(csvHeader()).find("no rows"), std::string::npos);
}

}  // namespace
}  // namespace unpile
