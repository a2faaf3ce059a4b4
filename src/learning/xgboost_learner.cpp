// Gradient-boosted trees by XGBoost's C API (binary:logistic, so the output is
// P(label = 1)). One thread and a fixed seed make a training reproducible.
#include "learning/classifier.hpp"

#include <xgboost/c_api.h>

#include <dlfcn.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace unpile {
namespace {

void check(int status) {
  if (status != 0) throw std::runtime_error(std::string("XGBoost: ") + XGBGetLastError());
}

// XGBoost (1.7, Debian 12) loads the trees in a parallel loop of OpenMP's default thread
// count, whatever "nthread" says: once started, the idle workers spun on the CPU
// through the rest of `decide` (15 ms of its 115). So the loop gets one thread.
// The OpenMP runtime is XGBoost's own, found where its library brought it in
// (unpile uses none itself; none at all in an XGBoost built without OpenMP).
// omp_set_num_threads sets the nthreads-var of the calling thread's task only
// (OpenMP 5.0 §2.4: its scope is the data environment), so a model loading on
// another thread, or any other OpenMP user, keeps its own thread count.
class OneOpenMpThread {
 public:
  OneOpenMpThread()
      : get_(reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"))),
        set_(reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"))) {
    if (!get_ || !set_) return;
    threads_ = get_();
    set_(1);
  }
  ~OneOpenMpThread() {
    if (get_ && set_) set_(threads_);
  }
  OneOpenMpThread(const OneOpenMpThread&) = delete;
  OneOpenMpThread& operator=(const OneOpenMpThread&) = delete;

 private:
  int (*get_)();
  void (*set_)(int);
  int threads_ = 1;
};

class Matrix {
 public:
  explicit Matrix(const std::vector<PairFeatures>& rows) {
    std::vector<float> data;
    data.reserve(rows.size() * kPairFeatureCount);
    for (const PairFeatures& f : rows)
      for (double v : f) data.push_back(static_cast<float>(v));
    // One thread, as the booster: OpenMP's idle workers would spin on the CPU for longer than the copy takes.
    check(XGDMatrixCreateFromMat_omp(data.data(), rows.size(), kPairFeatureCount,
                                     std::numeric_limits<float>::quiet_NaN(), &handle_, 1));
  }
  ~Matrix() { XGDMatrixFree(handle_); }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
  DMatrixHandle handle() const { return handle_; }

 private:
  DMatrixHandle handle_ = nullptr;
};

class Booster {
 public:
  Booster(const DMatrixHandle* cache, bst_ulong count) { check(XGBoosterCreate(cache, count, &handle_)); }
  ~Booster() { XGBoosterFree(handle_); }
  Booster(const Booster&) = delete;
  Booster& operator=(const Booster&) = delete;
  BoosterHandle handle() const { return handle_; }
  void set(const char* name, const std::string& value) { check(XGBoosterSetParam(handle_, name, value.c_str())); }

 private:
  BoosterHandle handle_ = nullptr;
};

class Boosted final : public Classifier {
 public:
  explicit Boosted(std::unique_ptr<Booster> booster) : booster_(std::move(booster)) {}
  std::vector<double> probabilities(const std::vector<PairFeatures>& rows) const override {
    if (rows.empty()) return {};
    const Matrix x(rows);
    bst_ulong length = 0;
    const float* out = nullptr;
    check(XGBoosterPredict(booster_->handle(), x.handle(), 0, 0, 0, &length, &out));
    return std::vector<double>(out, out + length);
  }
  std::string serialise() const override {
    bst_ulong length = 0;
    const char* bytes = nullptr;
    check(XGBoosterSaveModelToBuffer(booster_->handle(), R"({"format": "ubj"})", &length, &bytes));
    return std::string(bytes, length);
  }

 private:
  std::unique_ptr<Booster> booster_;
};

}  // namespace

std::unique_ptr<Classifier> trainBoosted(const nlohmann::json& params, const std::vector<PairFeatures>& rows,
                                         const std::vector<int>& labels, std::uint64_t seed) {
  const Matrix x(rows);
  std::vector<float> y(labels.begin(), labels.end());
  check(XGDMatrixSetFloatInfo(x.handle(), "label", y.data(), y.size()));
  const DMatrixHandle cache[] = {x.handle()};
  auto booster = std::make_unique<Booster>(cache, 1);
  booster->set("objective", "binary:logistic");
  booster->set("tree_method", "hist");
  booster->set("nthread", "1");
  booster->set("seed", std::to_string(seed & 0x7fffffff));
  booster->set("subsample", "0.8");
  booster->set("max_depth", std::to_string(params.at("max_depth").get<int>()));
  booster->set("eta", std::to_string(params.at("eta").get<double>()));
  booster->set("verbosity", "0");
  const int rounds = params.at("rounds").get<int>();
  for (int i = 0; i < rounds; ++i) check(XGBoosterUpdateOneIter(booster->handle(), i, x.handle()));
  return std::make_unique<Boosted>(std::move(booster));
}

std::unique_ptr<Classifier> loadBoosted(const std::string& payload) {
  // unpile writes UBJSON, an object: '{' first. Anything else would go to XGBoost's
  // legacy binary reader, which takes a length from the bytes and allocates it
  // (8.7e18 bytes for a payload of 'x': a clean error in Release, where XGBoost
  // catches the bad_alloc, but an abort under AddressSanitizer).
  if (payload.empty() || payload.front() != '{') throw std::runtime_error("not an XGBoost model");
  auto booster = std::make_unique<Booster>(nullptr, 0);
  try {
    const OneOpenMpThread one;
    check(XGBoosterLoadModelFromBuffer(booster->handle(), payload.data(), payload.size()));
    booster->set("nthread", "1");
  } catch (const std::runtime_error&) {
    throw std::runtime_error("not an XGBoost model");
  }
  return std::make_unique<Boosted>(std::move(booster));
}

}  // namespace unpile
