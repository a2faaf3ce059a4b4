// The learners plugin (unpile_learners-VERSION.so, see io/backend_plugin.hpp): the
// random forest and MLP (OpenCV ml) and the SVM (libsvm), for classifier.cpp.
#include "learning/classifier.hpp"

extern "C" __attribute__((visibility("default"))) const unpile::PluginLearners* unpileLearners() {
  using namespace unpile;
  static const PluginLearners learners{&trainForest, &trainPerceptron, &trainSvm,
                                       &loadForest,  &loadPerceptron,  &loadSvm};
  return &learners;
}
