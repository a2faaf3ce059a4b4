// SVM with an RBF kernel and Platt's sigmoid (eq. 5.6), by libsvm. libsvm saves
// and loads models only through files, so the payload passes through a
// temporary file; a freshly trained model is reloaded that way too, which
// makes it own its support vectors (libsvm's trained model points into the
// training rows) and be exactly what a saved file gives.
#include "learning/classifier.hpp"

#include <libsvm/svm.h>

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>

namespace unpile {
namespace {

void quiet(const char*) {}

struct ModelDeleter {
  void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};
using ModelPtr = std::unique_ptr<svm_model, ModelDeleter>;

// A file name of its own in the temporary folder, removed when it goes out of scope.
class TemporaryFile {
 public:
  TemporaryFile() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("unpile-svm-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".model");
  }
  ~TemporaryFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  std::string name() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

std::string saveToString(const svm_model* model) {
  TemporaryFile file;
  if (svm_save_model(file.name().c_str(), model) != 0) throw std::runtime_error("libsvm could not save the model");
  std::ifstream in(file.name(), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ModelPtr loadFromString(const std::string& payload) {
  TemporaryFile file;
  {
    std::ofstream out(file.name(), std::ios::binary);
    out << payload;
  }
  ModelPtr model(svm_load_model(file.name().c_str()));
  if (!model || svm_get_svm_type(model.get()) != C_SVC || svm_get_nr_class(model.get()) != 2 ||
      svm_check_probability_model(model.get()) == 0)
    throw std::runtime_error("not a libsvm two-class model with probabilities");
  return model;
}

std::vector<svm_node> nodesOf(const PairFeatures& f) {
  std::vector<svm_node> nodes(kPairFeatureCount + 1);
  for (int j = 0; j < kPairFeatureCount; ++j) nodes[j] = {j + 1, f[j]};
  nodes[kPairFeatureCount] = {-1, 0.0};
  return nodes;
}

class Svm final : public Classifier {
 public:
  Svm(ModelPtr model, std::string payload) : model_(std::move(model)), payload_(std::move(payload)) {
    int labels[2];
    svm_get_labels(model_.get(), labels);
    positive_ = labels[0] == 1 ? 0 : 1;
  }
  std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const override {
    std::vector<double> p;
    p.reserve(rows.size());
    for (const PairFeatures& f : rows) {
      const std::vector<svm_node> x = nodesOf(f);
      double estimates[2];
      svm_predict_probability(model_.get(), x.data(), estimates);
      p.push_back(estimates[positive_]);
    }
    return p;
  }
  std::string serialise() const override { return payload_; }

 private:
  ModelPtr model_;
  std::string payload_;
  int positive_ = 0;
};

}  // namespace

std::unique_ptr<Classifier> trainSvm(const nlohmann::json& params, const std::vector<PairFeatures>& rows,
                                     const std::vector<int>& labels, std::uint64_t seed) {
  std::vector<std::vector<svm_node>> nodes;
  std::vector<svm_node*> x;
  std::vector<double> y;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    nodes.push_back(nodesOf(rows[i]));
    y.push_back(labels[i] == 1 ? 1.0 : -1.0);
  }
  for (auto& n : nodes) x.push_back(n.data());
  svm_problem problem{static_cast<int>(rows.size()), y.data(), x.data()};
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = params.at("gamma").get<double>();
  param.C = params.at("C").get<double>();
  param.cache_size = 100;
  param.eps = 1e-3;
  param.shrinking = 1;
  param.probability = 1;  // Platt scaling, its sigmoid fitted by libsvm's internal 5-fold CV
  if (const char* error = svm_check_parameter(&problem, &param)) throw std::invalid_argument(error);
  // libsvm draws the Platt folds with rand(): one seeded training at a time.
  static std::mutex rand_mutex;
  std::lock_guard lock(rand_mutex);
  svm_set_print_string_function(quiet);
  std::srand(static_cast<unsigned>(seed ^ (seed >> 32)));
  ModelPtr trained(svm_train(&problem, &param));
  std::string payload = saveToString(trained.get());
  return std::make_unique<Svm>(loadFromString(payload), payload);
}

std::unique_ptr<Classifier> loadSvm(const std::string& payload) {
  return std::make_unique<Svm>(loadFromString(payload), payload);
}

}  // namespace unpile
