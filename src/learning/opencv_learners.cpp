// Random forest (eq. 5.9: P = fraction of the trees' votes) and MLP (eq. 5.7-5.8)
// with OpenCV's ml module. Training runs on one thread with OpenCV's global RNG
// seeded, so that a seed gives one model.
#include "learning/classifier.hpp"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <stdexcept>

namespace unpile {
namespace {

cv::Mat featureMatrix(const std::vector<PairFeatures>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), kPairFeatureCount, CV_32F);
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < kPairFeatureCount; ++j) m.at<float>(i, j) = static_cast<float>(rows[i][j]);
  return m;
}

// OpenCV's thread count and RNG state for one training, restored afterwards.
class SeededOpenCv {
 public:
  explicit SeededOpenCv(std::uint64_t seed) : threads_(cv::getNumThreads()), state_(cv::theRNG().state) {
    cv::setNumThreads(1);
    cv::theRNG().state = seed == 0 ? 0x9e3779b97f4a7c15ULL : seed;  // state 0 is OpenCV's "use the default"
  }
  ~SeededOpenCv() {
    cv::setNumThreads(threads_);
    cv::theRNG().state = state_;
  }

 private:
  int threads_;
  std::uint64_t state_;
};

std::string serialiseModel(const cv::Ptr<cv::ml::StatModel>& model) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "model" << "{";
  fs << "format" << 3;
  model->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

template <class Model>
cv::Ptr<Model> readModel(const std::string& payload, const char* what) {
  cv::Ptr<Model> model;
  try {
    model = cv::Algorithm::loadFromString<Model>(cv::String(payload), "model");
  } catch (const cv::Exception&) {
    model.reset();
  }
  if (!model || !model->isTrained()) throw std::runtime_error(std::string("not an OpenCV ") + what + " model");
  return model;
}

class Forest final : public Classifier {
 public:
  explicit Forest(cv::Ptr<cv::ml::RTrees> trees) : trees_(std::move(trees)) {}
  std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const override {
    std::vector<double> p;
    p.reserve(rows.size());
    const cv::Mat x = featureMatrix(rows);
    cv::Mat votes;
    for (int i = 0; i < x.rows; ++i) {
      // Row 0 of getVotes holds the class labels, row 1 each class's votes.
      trees_->getVotes(x.row(i), votes, 0);
      double positive = 0, total = 0;
      for (int c = 0; c < votes.cols; ++c) {
        total += votes.at<int>(1, c);
        if (votes.at<int>(0, c) == 1) positive += votes.at<int>(1, c);
      }
      p.push_back(total > 0 ? positive / total : 0.0);
    }
    return p;
  }
  std::string serialise() const override { return serialiseModel(trees_); }

 private:
  cv::Ptr<cv::ml::RTrees> trees_;
};

// The net is trained towards targets +1 / -1 (OpenCV scales its outputs back to
// the targets' range): (y + 1) / 2, clamped to (0, 1], plays the part of the
// thesis' logsig outputs y+, y-.
double unitOutput(float y) { return std::clamp((static_cast<double>(y) + 1.0) / 2.0, 1e-9, 1.0); }

class Perceptron final : public Classifier {
 public:
  explicit Perceptron(cv::Ptr<cv::ml::ANN_MLP> net) : net_(std::move(net)) {}
  std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const override {
    cv::Mat out;
    net_->predict(featureMatrix(rows), out);
    std::vector<double> p;
    p.reserve(rows.size());
    for (int i = 0; i < out.rows; ++i) {
      const double y_plus = unitOutput(out.at<float>(i, 0)), y_minus = unitOutput(out.at<float>(i, 1));
      const double beta = 1.0 / (y_plus + y_minus);  // eq. 5.7
      p.push_back(1.0 - beta * y_minus);             // eq. 5.8
    }
    return p;
  }
  std::string serialise() const override { return serialiseModel(net_); }

 private:
  cv::Ptr<cv::ml::ANN_MLP> net_;
};

}  // namespace

std::unique_ptr<Classifier> trainForest(const nlohmann::json& params, const std::vector<PairFeatures>& rows,
                                        const std::vector<int>& labels, std::uint64_t seed) {
  SeededOpenCv seeded(seed);
  cv::Ptr<cv::ml::RTrees> trees = cv::ml::RTrees::create();
  trees->setMaxDepth(params.at("max_depth").get<int>());
  trees->setMinSampleCount(params.at("min_samples").get<int>());
  trees->setMaxCategories(2);
  trees->setCalculateVarImportance(false);
  trees->setActiveVarCount(0);  // sqrt of the feature count
  trees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.at("trees").get<int>(), 0.0));
  cv::Mat y(static_cast<int>(labels.size()), 1, CV_32S);
  for (int i = 0; i < y.rows; ++i) y.at<int>(i) = labels[i];
  trees->train(cv::ml::TrainData::create(featureMatrix(rows), cv::ml::ROW_SAMPLE, y));
  return std::make_unique<Forest>(trees);
}

std::unique_ptr<Classifier> trainPerceptron(const nlohmann::json& params, const std::vector<PairFeatures>& rows,
                                            const std::vector<int>& labels, std::uint64_t seed) {
  SeededOpenCv seeded(seed);
  cv::Ptr<cv::ml::ANN_MLP> net = cv::ml::ANN_MLP::create();
  net->setLayerSizes(std::vector<int>{kPairFeatureCount, 15, 15, 15, 2});
  net->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM);  // tanh-shaped (thesis: tansig hidden layers)
  net->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, params.at("learning_rate").get<double>(), 0.1);
  net->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                                        params.at("iterations").get<int>(), 1e-7));
  // Targets: output 0 is y+ (label 1), output 1 is y- (label 0).
  cv::Mat y(static_cast<int>(labels.size()), 2, CV_32F);
  for (int i = 0; i < y.rows; ++i) {
    y.at<float>(i, 0) = labels[i] == 1 ? 1.0f : -1.0f;
    y.at<float>(i, 1) = labels[i] == 1 ? -1.0f : 1.0f;
  }
  net->train(cv::ml::TrainData::create(featureMatrix(rows), cv::ml::ROW_SAMPLE, y));
  return std::make_unique<Perceptron>(net);
}

std::unique_ptr<Classifier> loadForest(const std::string& payload) {
  return std::make_unique<Forest>(readModel<cv::ml::RTrees>(payload, "random forest"));
}

std::unique_ptr<Classifier> loadPerceptron(const std::string& payload) {
  return std::make_unique<Perceptron>(readModel<cv::ml::ANN_MLP>(payload, "MLP"));
}

}  // namespace unpile
