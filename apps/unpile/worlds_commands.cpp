// worlds and decide: possible worlds of support and the expected-cost decision
// under incomplete detection (thesis §5.3.3, §5.4).
#include "analysis_options.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "pile_inputs.hpp"

#include <unpile/core/error.hpp>
#include <unpile/learning/support_model.hpp>
#include <unpile/report/decide_report.hpp>
#include <unpile/sensing/scene_cloud.hpp>

#include <map>
#include <memory>

namespace unpile::cli {
namespace {

// Detected objects that no cloud point lies within this distance of (m, around
// their bounding boxes) mean the cloud is not the scan of the scene.
constexpr double kCloudMatchMargin = 0.05;

struct DecideArgs {
  std::string scene, out, model, probabilities, method = "auto";
  bool complete = false;
  SamplingOptions sampling;
  int keep = kAutoExactObjects;
  AnalysisFlags analysis;
};

// The scan's points as its file holds them: `decide` bins them straight into
// the DBAF cloud, with no copy of them in the internal frame (docs/benchmarks.md).
std::vector<LabelledPoint> sceneScan(const SceneDocument& doc) {
  std::optional<std::vector<LabelledPoint>> scan = readSceneScan(doc);
  if (!scan)
    throw InputError(doc.name, "", "cloud",
                     "decide needs the scan of the detected objects (unpile scan --scene-out sets the field), "
                     "or --probabilities FILE, or --complete when every object of the pile is in the scene");
  const Mat3 R_IS = doc.q_IS.toRotationMatrix();
  for (int i : doc.scene.movableObjects()) {
    const Aabb box = doc.scene.objects[i].aabb();
    const bool seen = std::any_of(scan->begin(), scan->end(), [&](const LabelledPoint& point) {
      const Vec3 p = rotatedPoint(R_IS, point);
      return ((p.array() >= box.min.array() - kCloudMatchMargin) && (p.array() <= box.max.array() + kCloudMatchMargin))
          .all();
    });
    if (!seen)
      throw InputError(doc.name, doc.scene.objects[i].id, "cloud",
                       "no point of " + doc.json["cloud"].get<std::string>() +
                           " lies on or near this object: not the scan of this scene");
  }
  return *std::move(scan);
}

// A --probabilities file: {"pairs": [{"from": ID, "to": ID, "p": P}, ...]} (the
// "pairs" of a decide report), every ordered pair of the movable objects once.
SupportMatrix probabilitiesFile(const std::string& path, const std::vector<std::string>& ids) {
  const nlohmann::json j = readJsonFile(path);
  if (!j.is_object() || !j.contains("pairs") || !j["pairs"].is_array())
    throw InputError(path, "", "pairs", "must be a list of {\"from\", \"to\", \"p\"}");
  std::map<std::string, int> index;
  for (std::size_t k = 0; k < ids.size(); ++k) index[ids[k]] = static_cast<int>(k);
  const int n = static_cast<int>(ids.size());
  SupportMatrix m(n, 0.0);
  std::vector<bool> given(static_cast<std::size_t>(n) * n, false);
  for (std::size_t k = 0; k < j["pairs"].size(); ++k) {
    const nlohmann::json& pair = j["pairs"][k];
    const std::string at = "pairs[" + std::to_string(k) + "]";
    int ends[2] = {0, 0};
    for (int e = 0; e < 2; ++e) {
      const char* name = e == 0 ? "from" : "to";
      if (!pair.is_object() || !pair.contains(name) || !pair[name].is_string())
        throw InputError(path, "", at + "." + name, "must be the id of a movable object of the scene");
      const auto found = index.find(pair[name].get<std::string>());
      if (found == index.end())
        throw InputError(path, pair[name].get<std::string>(), at + "." + name, "not a movable object of the scene");
      ends[e] = found->second;
    }
    const std::string& from = ids[ends[0]];
    if (ends[0] == ends[1]) throw InputError(path, from, at + ".to", "an object does not support itself");
    if (!pair.contains("p") || !pair["p"].is_number() || !(pair["p"].get<double>() >= 0.0) ||
        !(pair["p"].get<double>() <= 1.0))
      throw InputError(path, from, at + ".p", "must be a probability from 0 to 1");
    const std::size_t slot = static_cast<std::size_t>(ends[0]) * n + ends[1];
    if (given[slot]) throw InputError(path, from, at, "SUPP(" + from + ", " + ids[ends[1]] + ") is given twice");
    given[slot] = true;
    m.p[slot] = pair["p"].get<double>();
  }
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b && !given[static_cast<std::size_t>(a) * n + b])
        throw InputError(path, ids[a], "pairs", "no probability for SUPP(" + ids[a] + ", " + ids[b] + ")");
  return m;
}

// --model, or the model shipped with unpile; a build without one is told to name a model.
SupportModel supportModel(const DecideArgs& a, const SceneDocument& doc) {
  if (!a.model.empty()) return SupportModel::load(a.model);
  try {
    return SupportModel::shippedDefault();
  } catch (const std::runtime_error& e) {
    throw InputError(doc.name, "", "model", std::string(e.what()) +
                                                ": give --model FILE (unpile learn), --probabilities FILE or --complete");
  }
}

DecisionMethod methodNamed(const std::string& name) {
  for (DecisionMethod m : {DecisionMethod::kAuto, DecisionMethod::kExact, DecisionMethod::kSampled,
                           DecisionMethod::kDropLowest})
    if (toString(m) == name) return m;
  throw std::logic_error("unknown method " + name);  // CLI11 checked the name
}

int decideIncomplete(const DecideArgs& a, const SceneDocument& doc) {
  const std::vector<int> movable = doc.scene.movableObjects();
  const std::vector<std::string> ids = doc.scene.idsOf(movable);
  RemovalOptions options;
  options.method = methodNamed(a.method);
  options.sampling = a.sampling;
  options.keep = a.keep;
  const int n = static_cast<int>(ids.size());
  if (options.method == DecisionMethod::kExact && n > kMaxExactObjects)
    throw InputError(doc.name, "", "objects", "exact sums over possible worlds take at most " +
                                                  std::to_string(kMaxExactObjects) + " detected objects, not " +
                                                  std::to_string(n) + ": use --method sampled or drop-lowest");
  if (options.method != DecisionMethod::kDropLowest && n > kMaxWorldObjects)
    throw InputError(doc.name, "", "objects", "possible worlds are sampled for at most " +
                                                  std::to_string(kMaxWorldObjects) + " detected objects, not " +
                                                  std::to_string(n) + ": use --method drop-lowest");
  if (!a.out.empty()) checkWritable(a.out);
  SupportMatrix probabilities;
  std::string source = "probabilities";
  if (!a.probabilities.empty()) {
    probabilities = probabilitiesFile(a.probabilities, ids);
  } else {
    const std::vector<LabelledPoint> scan = sceneScan(doc);
    const SupportModel model = supportModel(a, doc);
    const DbafCloud cloud(scan, doc.q_IS.toRotationMatrix(), model.featureOptions().sigma);
    const SupportProbabilities predicted = model.predict(doc.scene, cloud);
    if (predicted.ids != ids || predicted.p.size() != static_cast<std::size_t>(n) * n)
      throw std::logic_error("the support model did not answer for the scene's movable objects in scene order");
    probabilities = SupportMatrix(n, 0.0);
    probabilities.p = predicted.p;
    source = "model";
  }
  std::vector<double> heights;
  for (int i : movable) heights.push_back(doc.scene.objects[i].centreOfMass().z());
  const RemovalDecision decision = decideRemoval(probabilities, heights, options);
  const bool sampled = decision.method == DecisionMethod::kSampled;
  writeJson(decideJson(ids, probabilities, decision, source,
                       sampled ? std::optional<SamplingOptions>(a.sampling) : std::nullopt),
            a.out);
  return 0;
}

}  // namespace

Action addWorlds(CLI::App& app) {
  auto objects = std::make_shared<int>(0);
  auto out = std::make_shared<std::string>();
  app.add_option("--objects", *objects,
                 "N detected objects: all 2^(N(N-1)) worlds and the consistent ones (thesis Table 5.2), counted by "
                 "enumerating them (at most " + std::to_string(kMaxExactObjects) + ")")
      ->required()
      ->check(between(0, kMaxExactObjects));
  app.add_option("--out", *out, "write the report here instead of stdout");
  return [=] {
    writeJson(worldsJson(*objects), *out);
    return 0;
  };
}

Action addDecide(CLI::App& app) {
  auto a = std::make_shared<DecideArgs>();
  app.add_option("scene", a->scene, "scene of the detected objects with its \"cloud\" (unpile scan --scene-out), "
                                    "or - for stdin")
      ->required();
  app.add_option("--out", a->out, "write the report here instead of stdout");
  CLI::Option* model = app.add_option("--model", a->model, "support model file (unpile learn); default: the model "
                                                           "shipped with unpile");
  CLI::Option* probabilities =
      app.add_option("--probabilities", a->probabilities,
                     "JSON file of P(SUPP) for every ordered pair of the scene's movable objects, "
                     "{\"pairs\": [{\"from\", \"to\", \"p\"}]} (a decide report's pairs), instead of a model");
  probabilities->excludes(model);
  CLI::Option* complete =
      app.add_flag("--complete", a->complete,
                   "every object of the pile is in the scene (the CSO case): one world, analyze's SUPP");
  complete->excludes(model)->excludes(probabilities);
  app.add_option("--method", a->method,
                 "auto (exact up to " + std::to_string(kAutoExactObjects) + " objects, else sampled), exact (at "
                 "most " + std::to_string(kMaxExactObjects) + "), sampled (MCMC with standard errors) or "
                 "drop-lowest (exact over the --keep highest objects, thesis §5.4)")
      ->check(CLI::IsMember({"auto", "exact", "sampled", "drop-lowest"}));
  app.add_option("--samples", a->sampling.samples, "sampled: worlds recorded, one per sweep")
      ->check(between(a->sampling.batches, 1e9));
  app.add_option("--burn-in", a->sampling.burn_in, "sampled: sweeps discarded first")->check(between(0, 1e9));
  app.add_option("--seed", a->sampling.seed, "sampled: seed of the chain")->check(seedValue());
  app.add_option("--keep", a->keep, "drop-lowest: how many of the highest objects are kept")
      ->check(between(1, kMaxExactObjects));
  addAnalysisOptions(app, a->analysis);
  return [=] {
    const SceneDocument doc = loadScene(a->scene);
    if (!a->complete) return decideIncomplete(*a, doc);
    if (!a->out.empty()) checkWritable(a->out);
    const SceneAnalysis analysis = analyzeScene(doc.scene, resolved(a->analysis));
    writeJson(completeDecideJson(doc.scene, analysis), a->out);
    return 0;
  };
}

}  // namespace unpile::cli
