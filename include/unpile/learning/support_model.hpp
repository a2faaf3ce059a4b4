#pragma once
// A learned estimate of P(SUPP(X, Y)) for detected objects (thesis §5.3.1): a
// classifier trained on pair features (features.hpp) and saved as a model file
// (docs/format.md, "Model file"): one JSON header line naming the learner and
// the feature options, then the learner's own serialised model.
#include <unpile/learning/features.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace unpile {

// p[i * n + j] = P(SUPP(ids[i], ids[j])), "ids[i] supports ids[j]"; the diagonal is 0.
struct SupportProbabilities {
  std::vector<std::string> ids;  // the movable objects of the detected scene, in scene order
  std::vector<double> p;         // n * n, row-major
  double at(std::size_t i, std::size_t j) const { return p[i * ids.size() + j]; }
};

enum class Learner { rf, svm, mlp, gbdt };
const char* learnerName(Learner learner);
// "rf", "svm", "mlp", "gbdt"; throws std::invalid_argument otherwise.
Learner learnerFromName(const std::string& name);

// Standardisation of the features learned from the training rows: x' = (x - mean) / scale.
struct FeatureScaling {
  PairFeatures mean{}, scale{};
  static FeatureScaling fit(const std::vector<PairFeatures>& rows);  // scale 1 where a column is constant
  PairFeatures apply(const PairFeatures& f) const;
};

// One trained classifier (opaque: OpenCV, libsvm or XGBoost inside).
class Classifier;

class SupportModel {
 public:
  // Throws InputError naming the file when it is missing, of another format
  // version or learner, or corrupt.
  static SupportModel load(const std::filesystem::path& path);
  // The model shipped with unpile (data/models/default.model, see
  // scripts/train-default-model.sh), embedded in the library.
  static SupportModel shippedDefault();
  // Parses the bytes of a model file; `name` is used in errors.
  static SupportModel fromBytes(const std::string& bytes, const std::string& name);

  SupportModel(Learner learner, FeatureOptions features, FeatureScaling scaling, nlohmann::json params,
               std::shared_ptr<const Classifier> classifier);

  Learner learner() const { return learner_; }
  // The feature options the model was trained with; predict should use the same.
  const FeatureOptions& featureOptions() const { return features_; }
  // The hyper-parameters it was trained with.
  const nlohmann::json& params() const { return params_; }

  // P(SUPP(X, Y)) of each feature vector (unscaled, as pairFeatures gives them).
  std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const;
  // Every ordered pair of the movable objects of `detected`; cloud_W is the
  // scan in the internal z-up frame (cloudInWorld, sensing/scene_cloud.hpp).
  SupportProbabilities predict(const Scene& detected, const Vec3List& cloud_W,
                               const FeatureOptions& options) const;
  SupportProbabilities predict(const Scene& detected, const Vec3List& cloud_W) const {
    return predict(detected, cloud_W, features_);
  }
  // The same from the cloud binned once (with featureOptions().sigma): `decide`
  // bins a file's points straight into it, with no list of them in W between.
  SupportProbabilities predict(const Scene& detected, const DbafCloud& cloud) const;

  // The whole model file.
  std::string toBytes() const;
  void save(const std::string& path) const;  // writeText: whole or not at all

 private:
  SupportProbabilities predict(const Scene& detected, const DbafCloud& cloud, const FeatureOptions& options) const;

  Learner learner_;
  FeatureOptions features_;
  FeatureScaling scaling_;
  nlohmann::json params_;
  std::shared_ptr<const Classifier> classifier_;
};

}  // namespace unpile
