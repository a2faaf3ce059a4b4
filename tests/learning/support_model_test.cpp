// Training, saving and loading support models; classifier metrics by hand.
#include <unpile/core/error.hpp>
#include <unpile/learning/training.hpp>

#include "../common/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace unpile {
namespace {

TEST(Metrics, HandComputedCase) {
  const ClassifierMetrics m = classifierMetrics({0.9, 0.2, 0.6, 0.4}, {1, 0, 0, 1});
  EXPECT_EQ(m.true_positives, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_EQ(m.true_negatives, 1);
  EXPECT_EQ(m.false_negatives, 1);
  EXPECT_DOUBLE_EQ(m.accuracy, 0.5);
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
  EXPECT_DOUBLE_EQ(m.recall, 0.5);
  EXPECT_DOUBLE_EQ(m.balanced_error_rate, 0.5);
  // Of the four (positive, negative) pairs, 0.4 < 0.6 is the one ranked wrongly.
  EXPECT_DOUBLE_EQ(m.auc, 0.75);
  EXPECT_NEAR(m.log_loss, -(std::log(0.9) + std::log(0.8) + std::log(0.4) + std::log(0.4)) / 4, 1e-12);
  EXPECT_DOUBLE_EQ(classifierMetrics({0.5, 0.5}, {1, 0}).auc, 0.5);  // a tie counts half
}

// 40 piles of 30 rows whose label is "X's centroid lies below Y's and their
// boxes overlap across": learnable, with some noise on the other features.
TrainingTable syntheticTable() {
  TrainingTable table;
  Random random(11);
  for (int pile = 0; pile < 40; ++pile)
    for (int k = 0; k < 30; ++k) {
      TrainingRow row{"pile" + std::to_string(pile), "box", 0, "X", "Y", {}, 0};
      for (double& f : row.features) f = random.uniform(-1, 1);
      row.label = row.features[0] < row.features[1] && std::abs(row.features[2]) < 0.6 ? 1 : 0;
      table.rows.push_back(row);
    }
  return table;
}

// One small grid point per learner keeps the test quick.
nlohmann::json hyperGridForTest(Learner learner) {
  switch (learner) {
    case Learner::rf: return {{"trees", 50}, {"max_depth", 8}, {"min_samples", 2}};
    case Learner::svm: return {{"C", 10.0}, {"gamma", 0.05}};
    case Learner::mlp: return {{"iterations", 100}, {"learning_rate", 0.05}};
    case Learner::gbdt: return {{"rounds", 50}, {"max_depth", 3}, {"eta", 0.3}};
  }
  return {};
}

class EveryLearner : public ::testing::TestWithParam<Learner> {};

TEST_P(EveryLearner, LearnsASimpleRuleDeterministicallyAndReloadsExactly) {
  const TrainingTable table = syntheticTable();
  LearnOptions options;
  options.learner = GetParam();
  options.folds = 2;
  options.grid = {hyperGridForTest(GetParam())};
  const LearnResult a = learnSupportModel(table, options, "synthetic");
  EXPECT_EQ(a.test_piles, 10);
  EXPECT_EQ(a.train_piles, 30);
  EXPECT_GT(a.test.accuracy, 0.8) << learnerName(GetParam());
  EXPECT_GT(a.test.auc, 0.85) << learnerName(GetParam());

  const std::string bytes = a.model.toBytes();
  EXPECT_EQ(learnSupportModel(table, options, "synthetic").model.toBytes(), bytes);  // same seed, same bytes
  const SupportModel loaded = SupportModel::fromBytes(bytes, "m");
  EXPECT_EQ(loaded.learner(), GetParam());
  EXPECT_EQ(loaded.toBytes(), bytes);
  std::vector<PairFeatures> rows;
  for (int k = 0; k < 50; ++k) rows.push_back(table.rows[k].features);
  const std::vector<double> p = a.model.probabilities(rows);
  EXPECT_EQ(loaded.probabilities(rows), p);
  for (double v : p) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Learners, EveryLearner,
                         ::testing::Values(Learner::rf, Learner::svm, Learner::mlp, Learner::gbdt),
                         [](const auto& info) { return std::string(learnerName(info.param)); });

class ModelFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LearnOptions options;
    options.folds = 2;
    options.grid = {hyperGridForTest(Learner::gbdt)};
    bytes_ = new std::string(learnSupportModel(syntheticTable(), options, "synthetic").model.toBytes());
  }
  static void TearDownTestSuite() { delete bytes_; }
  static std::string errorOf(const std::string& bytes) {
    try {
      SupportModel::fromBytes(bytes, "bad.model");
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  static std::string* bytes_;
};
std::string* ModelFile::bytes_ = nullptr;

TEST_F(ModelFile, WrongOrCorruptFilesAreInputErrorsNamingTheFile) {
  const std::string& b = *bytes_;
  const std::size_t header_end = b.find('\n');
  EXPECT_EQ(errorOf("PK\x03\x04 zip"), "bad.model: not an unpile model file (no JSON header line)");
  EXPECT_EQ(errorOf(b.substr(0, b.size() - 10)).rfind("bad.model: field 'payload_bytes': the model is truncated", 0), 0u);
  std::string version = b;
  version.replace(version.find("\"version\":1"), 11, "\"version\":9");
  EXPECT_EQ(errorOf(version), "bad.model: field 'version': model format version 9, this unpile reads version 1");
  std::string learner = b;
  learner.replace(learner.find("\"learner\":\"gbdt\""), 16, "\"learner\":\"knn\"");
  EXPECT_NE(errorOf(learner).find("field 'learner': unknown learner 'knn'"), std::string::npos);
  std::string other = b;  // a gbdt payload announced as a random forest
  other.replace(other.find("\"learner\":\"gbdt\""), 16, "\"learner\":\"rf\"");
  EXPECT_NE(errorOf(other).find("corrupt model: not an OpenCV random forest model"), std::string::npos);
  const std::size_t sigma_at = b.find("\"sigma\":");
  std::string flat = b;  // a Gaussian of width 0 has no density (eq. 5.10)
  flat.replace(sigma_at, b.find_first_of(",}", sigma_at) - sigma_at, "\"sigma\":0");
  EXPECT_EQ(errorOf(flat), "bad.model: field 'features': sigma and d must be positive distances");
  std::string garbage = b;
  for (std::size_t k = header_end + 1; k < garbage.size(); ++k) garbage[k] = 'x';
  EXPECT_NE(errorOf(garbage).find("corrupt model"), std::string::npos);
  const std::string missing = (std::filesystem::temp_directory_path() / "unpile_no_such.model").string();
  try {
    SupportModel::load(missing);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open the model file");
  }
}

TEST(ShippedModel, IsTheCommittedModelFile) {
  std::ifstream in(std::string(UNPILE_TEST_DATA) + "/../../data/models/default.model", std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), {});
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(SupportModel::shippedDefault().toBytes(), file);
  EXPECT_EQ(SupportModel::shippedDefault().learner(), Learner::gbdt);
}

TEST(ShippedModel, PredictsEveryOrderedPairOfTheDetectedObjects) {
  const SupportModel model = SupportModel::shippedDefault();
  using test::box;
  const Scene detected{{box("floor", Vec3(4, 4, 0.2), Vec3(0, 0, -0.1), true),
                        box("A", Vec3(0.4, 0.4, 0.4), Vec3(0, 0, 0.2)), box("B", Vec3(0.4, 0.4, 0.4), Vec3(0, 0, 0.6)),
                        box("C", Vec3(0.4, 0.4, 0.4), Vec3(1, 0, 0.2))}};
  Vec3List cloud;
  for (int k = 0; k < 100; ++k) cloud.push_back(Vec3(-0.2, -0.2 + 0.004 * k, 0.4 * (k % 2) + 0.2));
  const SupportProbabilities p = model.predict(detected, cloud);
  EXPECT_EQ(p.ids, (std::vector<std::string>{"A", "B", "C"}));
  ASSERT_EQ(p.p.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      if (i == j) EXPECT_EQ(p.at(i, j), 0.0);
      else EXPECT_TRUE(p.at(i, j) >= 0.0 && p.at(i, j) <= 1.0);
    }
  // The box under another is likelier its supporter than the other way round.
  EXPECT_GT(p.at(0, 1), p.at(1, 0));
  EXPECT_EQ(model.predict(detected, cloud).p, p.p);
}

}  // namespace
}  // namespace unpile
