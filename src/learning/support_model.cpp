// SupportModel: the model file (docs/format.md, "Model file") and prediction.
#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/learning/support_model.hpp>

#include "io/backend_plugin.hpp"
#include "learning/classifier.hpp"
#include "learning/default_model.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace unpile {
namespace {

constexpr const char* kFormat = "unpile support model";
constexpr int kVersion = 1;

}  // namespace

const char* learnerName(Learner learner) {
  switch (learner) {
    case Learner::rf: return "rf";
    case Learner::svm: return "svm";
    case Learner::mlp: return "mlp";
    case Learner::gbdt: return "gbdt";
  }
  return "?";
}

Learner learnerFromName(const std::string& name) {
  for (Learner l : {Learner::rf, Learner::svm, Learner::mlp, Learner::gbdt})
    if (name == learnerName(l)) return l;
  throw std::invalid_argument("unknown learner '" + name + "' (rf, svm, mlp or gbdt)");
}

FeatureScaling FeatureScaling::fit(const std::vector<PairFeatures>& rows) {
  FeatureScaling s;
  s.scale.fill(1.0);
  if (rows.empty()) return s;
  const double n = static_cast<double>(rows.size());
  for (int j = 0; j < kPairFeatureCount; ++j) {
    double sum = 0, sum2 = 0;
    for (const PairFeatures& f : rows) sum += f[j];
    s.mean[j] = sum / n;
    for (const PairFeatures& f : rows) sum2 += (f[j] - s.mean[j]) * (f[j] - s.mean[j]);
    const double sd = std::sqrt(sum2 / n);
    s.scale[j] = sd > 0 ? sd : 1.0;
  }
  return s;
}

PairFeatures FeatureScaling::apply(const PairFeatures& f) const {
  PairFeatures out;
  for (int j = 0; j < kPairFeatureCount; ++j) out[j] = (f[j] - mean[j]) / scale[j];
  return out;
}

SupportModel::SupportModel(Learner learner, FeatureOptions features, FeatureScaling scaling, nlohmann::json params,
                           std::shared_ptr<const Classifier> classifier)
    : learner_(learner),
      features_(features),
      scaling_(scaling),
      params_(std::move(params)),
      classifier_(std::move(classifier)) {}

std::vector<double> SupportModel::probabilities(const std::vector<PairFeatures>& rows) const {
  std::vector<PairFeatures> scaled;
  scaled.reserve(rows.size());
  for (const PairFeatures& f : rows) scaled.push_back(scaling_.apply(f));
  return classifier_->probabilities(scaled);
}

SupportProbabilities SupportModel::predict(const Scene& detected, const Vec3List& cloud_W,
                                           const FeatureOptions& options) const {
  return predict(detected, DbafCloud(cloud_W, options.sigma), options);
}

SupportProbabilities SupportModel::predict(const Scene& detected, const DbafCloud& cloud) const {
  return predict(detected, cloud, features_);
}

SupportProbabilities SupportModel::predict(const Scene& detected, const DbafCloud& cloud,
                                           const FeatureOptions& options) const {
  SupportProbabilities out;
  out.ids = detected.idsOf(detected.movableObjects());
  const std::vector<ObjectFeatures> objects = detectedFeatures(detected, cloud, options);
  const std::size_t n = objects.size();
  std::vector<PairFeatures> rows;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) rows.push_back(pairFeatures(objects[i], objects[j]));
  const std::vector<double> p = probabilities(rows);
  out.p.assign(n * n, 0.0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) out.p[i * n + j] = p[k++];
  return out;
}

std::string SupportModel::toBytes() const {
  const std::string payload = classifier_->serialise();
  const auto& names = pairFeatureNames();
  nlohmann::json header = {
      {"format", kFormat},
      {"version", kVersion},
      {"learner", learnerName(learner_)},
      {"params", params_},
      {"features", {{"sigma", features_.sigma}, {"d", features_.d}, {"columns", names}}},
      {"standardise", {{"mean", scaling_.mean}, {"scale", scaling_.scale}}},
      {"payload_bytes", payload.size()},
  };
  return header.dump() + "\n" + payload;
}

void SupportModel::save(const std::string& path) const { writeText(toBytes(), path); }

SupportModel SupportModel::fromBytes(const std::string& bytes, const std::string& name) {
  const std::size_t end = bytes.find('\n');
  if (bytes.empty() || bytes[0] != '{' || end == std::string::npos)
    throw InputError(name, "", "", "not an unpile model file (no JSON header line)");
  const nlohmann::json header = nlohmann::json::parse(bytes.substr(0, end), nullptr, false);
  auto fail = [&](const std::string& field, const std::string& problem) -> InputError {
    return InputError(name, "", field, problem);
  };
  if (header.is_discarded() || !header.is_object()) throw fail("", "not an unpile model file (unreadable header)");
  if (header.value("format", "") != kFormat) throw fail("format", "not an unpile model file");
  if (!header.contains("version") || header["version"] != kVersion)
    throw fail("version", "model format version " + header.value("version", nlohmann::json()).dump() +
                              ", this unpile reads version " + std::to_string(kVersion));
  Learner learner;
  try {
    learner = learnerFromName(header.value("learner", ""));
  } catch (const std::invalid_argument& e) {
    throw fail("learner", e.what());
  }
  FeatureOptions features;
  FeatureScaling scaling;
  try {
    const nlohmann::json& f = header.at("features");
    features.sigma = f.at("sigma").get<double>();
    features.d = f.at("d").get<double>();
    if (!(features.sigma > 0 && std::isfinite(features.sigma)) || !(features.d > 0 && std::isfinite(features.d)))
      throw fail("features", "sigma and d must be positive distances");
    if (f.at("columns").get<std::vector<std::string>>() !=
        std::vector<std::string>(pairFeatureNames().begin(), pairFeatureNames().end()))
      throw fail("features", "feature columns differ from this unpile's");
    scaling.mean = header.at("standardise").at("mean").get<PairFeatures>();
    scaling.scale = header.at("standardise").at("scale").get<PairFeatures>();
  } catch (const nlohmann::json::exception& e) {
    throw fail("features", "missing or malformed (" + std::string(e.what()) + ")");
  }
  const std::string payload = bytes.substr(end + 1);
  if (header.value("payload_bytes", static_cast<std::size_t>(0)) != payload.size())
    throw fail("payload_bytes", "the model is truncated or corrupt (" + std::to_string(payload.size()) +
                                    " bytes after the header)");
  try {
    return SupportModel(learner, features, scaling, header.value("params", nlohmann::json::object()),
                        deserialiseClassifier(learner, payload));
  } catch (const MissingBackend&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw fail("learner", std::string("corrupt model: ") + e.what());
  }
}

SupportModel SupportModel::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw InputError(path.string(), "", "", "cannot open the model file");
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  return fromBytes(bytes, path.string());
}

SupportModel SupportModel::shippedDefault() {
  const std::string_view bytes = defaultModelBytes();
  if (bytes.empty()) throw std::runtime_error("this unpile was built without its default model");
  return fromBytes(std::string(bytes), "<shipped default model>");
}

}  // namespace unpile
