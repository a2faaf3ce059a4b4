#pragma once
// The learners behind SupportModel (thesis §5.3.1), each wrapping a Debian
// library: random forest and MLP (OpenCV ml), SVM with Platt scaling (libsvm),
// gradient-boosted trees (XGBoost). Inputs are standardised features.
#include <unpile/learning/support_model.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace unpile {

class Classifier {
 public:
  virtual ~Classifier() = default;
  // P(label = 1) of each row.
  virtual std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const = 0;
  // The library's own serialised model (the model file's payload).
  virtual std::string serialise() const = 0;
};

// The hyper-parameter grid searched by cross-validation, one JSON object per point.
std::vector<nlohmann::json> hyperGrid(Learner learner);

// Trains on rows with labels 0/1 (both present); deterministic from the seed.
std::unique_ptr<Classifier> trainClassifier(Learner learner, const nlohmann::json& params,
                                            const std::vector<PairFeatures>& rows, const std::vector<int>& labels,
                                            std::uint64_t seed);

// Throws std::runtime_error when the payload is not a model of that learner.
std::unique_ptr<Classifier> deserialiseClassifier(Learner learner, const std::string& payload);

// Per learner (one file each). OpenCV's and libsvm's are in the learners plugin
// (unpile_learners-VERSION.so, see io/backend_plugin.hpp): the shipped model is XGBoost's,
// so `decide` does not load them.
using TrainFunction = std::unique_ptr<Classifier>(const nlohmann::json& params, const std::vector<PairFeatures>& rows,
                                                  const std::vector<int>& labels, std::uint64_t seed);
using LoadFunction = std::unique_ptr<Classifier>(const std::string& payload);
TrainFunction trainForest, trainPerceptron, trainSvm, trainBoosted;
LoadFunction loadForest, loadPerceptron, loadSvm, loadBoosted;

// What the learners plugin hands out (learners_plugin.cpp).
struct PluginLearners {
  TrainFunction *trainForest, *trainPerceptron, *trainSvm;
  LoadFunction *loadForest, *loadPerceptron, *loadSvm;
};

}  // namespace unpile
