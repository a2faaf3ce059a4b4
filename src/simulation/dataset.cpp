#include <unpile/simulation/dataset.hpp>

#include <unpile/core/error.hpp>
#include <unpile/core/random.hpp>
#include <unpile/io/scene_io.hpp>

#include "core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace unpile {

int PileSizes::objectsFor(std::uint64_t seed) const {
  if (!list.empty()) return list[seed % list.size()];
  const std::uint64_t span = static_cast<std::uint64_t>(range_max - range_min) + 1;
  return range_min + static_cast<int>(splitmix64(seed) % span);
}

PileSizes parsePileSizes(const std::string& text) {
  auto number = [&](const std::string& s) {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || v < 1)
      throw std::invalid_argument("--objects: expected N, N1,N2,... or MIN:MAX with positive integers, got '" + text + "'");
    if (v > kMaxPileObjects)
      throw std::invalid_argument("--objects: at most " + std::to_string(kMaxPileObjects) + " per pile, got '" + text + "'");
    return v;
  };
  PileSizes sizes;
  const size_t colon = text.find(':');
  if (colon != std::string::npos) {
    sizes.range_min = number(text.substr(0, colon));
    sizes.range_max = number(text.substr(colon + 1));
    if (sizes.range_min > sizes.range_max) throw std::invalid_argument("--objects: MIN exceeds MAX in '" + text + "'");
    return sizes;
  }
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    sizes.list.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return sizes;
}

std::string datasetFileName(PileKind kind, std::uint64_t seed) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s-%06llu.json", toString(kind).c_str(), static_cast<unsigned long long>(seed));
  return buf;
}

namespace {

// The index is rewritten while a run goes on, at most once a second and taking
// at most a tenth of the time (a big index takes long to write).
constexpr std::chrono::seconds kIndexInterval{1};
constexpr int kIndexTimeShare = 10;

nlohmann::json indexParameters(const DatasetOptions& o) {
  nlohmann::json p = generationParameters(o.pile);
  p.erase("kind");
  p.erase("objects");
  p.erase("seed");
  if (!o.sizes.list.empty()) p["objects"] = {{"cycle_by_seed", o.sizes.list}};
  else p["objects"] = {{"uniform_by_seed", {o.sizes.range_min, o.sizes.range_max}}};
  return p;
}

int kindOrder(const std::string& kind) {
  const char* order[] = {"box", "cylinder", "barrel", "mix"};
  for (int i = 0; i < 4; ++i)
    if (kind == order[i]) return i;
  return 4;
}

// The index of the piles in `entries`: kinds in their order, then by seed.
nlohmann::json indexOf(const nlohmann::json& parameters,
                       const std::map<std::pair<std::string, std::uint64_t>, nlohmann::json>& entries) {
  std::vector<nlohmann::json> sorted;
  for (const auto& [key, e] : entries) sorted.push_back(e);
  std::stable_sort(sorted.begin(), sorted.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    const int ka = kindOrder(a["kind"].get<std::string>()), kb = kindOrder(b["kind"].get<std::string>());
    if (ka != kb) return ka < kb;
    return a["seed"].get<std::uint64_t>() < b["seed"].get<std::uint64_t>();
  });
  return {{"parameters", parameters}, {"piles", sorted}};
}

}  // namespace

nlohmann::json writeDataset(const DatasetOptions& o) {
  if (o.kinds.empty()) throw std::invalid_argument("dataset: no kinds");
  if (o.end_seed <= o.first_seed) throw std::invalid_argument("dataset: empty seed range");
  if (o.out_dir.empty()) throw std::invalid_argument("dataset: no output folder");
  validate(o.pile);
  namespace fs = std::filesystem;
  fs::create_directories(o.out_dir);
  removeStaleTemporariesIn(o.out_dir);  // of a run killed while writing
  const fs::path index_path = fs::path(o.out_dir) / "index.json";
  const nlohmann::json parameters = indexParameters(o);

  std::map<std::pair<std::string, std::uint64_t>, nlohmann::json> entries;
  if (fs::exists(index_path)) {
    const nlohmann::json old = readJsonFile(index_path.string());
    if (!old.is_object()) throw std::runtime_error(index_path.string() + ": unreadable index: not a JSON object");
    nlohmann::json old_parameters = old.value("parameters", nlohmann::json::object());
    nlohmann::json ours = parameters;
    old_parameters.erase("objects");  // sizes may differ between parts; each entry states its own
    ours.erase("objects");
    if (old_parameters != ours)
      throw std::runtime_error(index_path.string() +
                               " was written with other generation parameters; use another folder");
    for (const nlohmann::json& e : old.value("piles", nlohmann::json::array()))
      entries[{e.at("kind").get<std::string>(), e.at("seed").get<std::uint64_t>()}] = e;
  }

  struct Job {
    PileKind kind;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (PileKind kind : o.kinds)
    for (std::uint64_t seed = o.first_seed; seed < o.end_seed; ++seed) {
      const auto it = entries.find({toString(kind), seed});
      if (o.resume && it != entries.end() && it->second.contains("file") && it->second["file"].is_string() &&
          fs::exists(fs::path(o.out_dir) / it->second["file"].get<std::string>()))
        continue;
      jobs.push_back({kind, seed});
    }

  auto stopRequested = [&] { return o.stop_requested && o.stop_requested(); };
  std::mutex mutex;  // guards entries, done, the index file and the progress
  int done = 0;
  auto next_index = std::chrono::steady_clock::now() + kIndexInterval;
  parallelFor(static_cast<int>(jobs.size()), o.threads, [&](int k) {
    if (stopRequested()) return;
    GenerateOptions g = o.pile;
    g.kind = jobs[k].kind;
    g.seed = jobs[k].seed;
    g.objects = o.sizes.objectsFor(jobs[k].seed);
    g.progress = [&](int, int, double) {
      if (stopRequested()) throw Interrupted();
    };
    const std::string file = datasetFileName(g.kind, g.seed);
    nlohmann::json entry = {{"kind", toString(g.kind)}, {"seed", g.seed}, {"objects", g.objects}};
    std::optional<GeneratedPile> pile;
    try {
      pile = generatePile(g);
    } catch (const Interrupted&) {
      return;  // the pile in progress is dropped: a resumed run makes it again
    } catch (const std::runtime_error& e) {  // a physical outcome (the pile does not fit): a value
      entry["file"] = nullptr;
      entry["error"] = e.what();
    }
    if (pile) {
      writeJson(pile->json, (fs::path(o.out_dir) / file).string());
      entry["file"] = file;
      entry["settled"] = pile->stats.settled;
      entry["simulated_time"] = pile->stats.simulated_time;
      entry["max_penetration"] = pile->stats.max_penetration;
      entry["lost"] = pile->stats.lost.size();
    }
    std::lock_guard<std::mutex> lock(mutex);
    entries[{toString(g.kind), g.seed}] = entry;
    ++done;
    // The index lists only piles already written, so a run killed at any moment
    // leaves a valid one.
    if (const auto start = std::chrono::steady_clock::now(); start >= next_index) {
      writeJson(indexOf(parameters, entries), index_path.string());
      const auto end = std::chrono::steady_clock::now();
      next_index = end + std::max<std::chrono::steady_clock::duration>(kIndexInterval, kIndexTimeShare * (end - start));
    }
    if (o.progress) o.progress(done, static_cast<int>(jobs.size()), file);
  });

  const nlohmann::json index = indexOf(parameters, entries);
  writeJson(index, index_path.string());
  if (done < static_cast<int>(jobs.size())) throw Interrupted();
  return index;
}

}  // namespace unpile
