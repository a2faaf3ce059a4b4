// Dispatch from Learner to the library wrappers; the grids searched by `unpile learn`.
#include "learning/classifier.hpp"

#include "io/backend_plugin.hpp"

#include <stdexcept>

namespace unpile {
namespace {

const PluginLearners& pluginLearners() {
  using Entry = const PluginLearners*();
  static const PluginLearners& learners = *reinterpret_cast<Entry*>(backendEntry("learners", "unpileLearners"))();
  return learners;
}

}  // namespace

std::vector<nlohmann::json> hyperGrid(Learner learner) {
  switch (learner) {
    case Learner::rf:  // 200 trees as in the thesis (eq. 5.9)
      return {{{"trees", 200}, {"max_depth", 8}, {"min_samples", 5}},
              {{"trees", 200}, {"max_depth", 16}, {"min_samples", 2}}};
    case Learner::svm:
      return {{{"C", 1.0}, {"gamma", 0.05}}, {{"C", 10.0}, {"gamma", 0.05}},
              {{"C", 1.0}, {"gamma", 0.2}}, {{"C", 10.0}, {"gamma", 0.2}}};
    case Learner::mlp:  // 3 hidden layers of 15 (thesis §5.3.1)
      return {{{"iterations", 100}, {"learning_rate", 0.01}}, {{"iterations", 300}, {"learning_rate", 0.01}}};
    case Learner::gbdt:
      return {{{"rounds", 100}, {"max_depth", 3}, {"eta", 0.1}}, {{"rounds", 100}, {"max_depth", 5}, {"eta", 0.1}},
              {{"rounds", 200}, {"max_depth", 4}, {"eta", 0.05}}};
  }
  return {};
}

std::unique_ptr<Classifier> trainClassifier(Learner learner, const nlohmann::json& params,
                                            const std::vector<PairFeatures>& rows, const std::vector<int>& labels,
                                            std::uint64_t seed) {
  switch (learner) {
    case Learner::rf: return pluginLearners().trainForest(params, rows, labels, seed);
    case Learner::svm: return pluginLearners().trainSvm(params, rows, labels, seed);
    case Learner::mlp: return pluginLearners().trainPerceptron(params, rows, labels, seed);
    case Learner::gbdt: return trainBoosted(params, rows, labels, seed);
  }
  throw std::logic_error("unknown learner");
}

std::unique_ptr<Classifier> deserialiseClassifier(Learner learner, const std::string& payload) {
  switch (learner) {
    case Learner::rf: return pluginLearners().loadForest(payload);
    case Learner::svm: return pluginLearners().loadSvm(payload);
    case Learner::mlp: return pluginLearners().loadPerceptron(payload);
    case Learner::gbdt: return loadBoosted(payload);
  }
  throw std::logic_error("unknown learner");
}

}  // namespace unpile
