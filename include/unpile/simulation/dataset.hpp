#pragma once
// Many generated piles in one run: for each kind, one pile per seed of a range,
// written to DIR/<kind>-<seed>.json, listed in DIR/index.json.
//
// Every pile file is byte for byte what `unpile generate --kind K --objects N
// --seed S` (with the same other options) writes, so any pile can be remade
// alone. The number of objects depends on the seed only (a list cycles by seed,
// a range is drawn from the seed), so a dataset split across machines by seed
// range (`--seed-range A:B`) is the same as one made in one run. An existing
// index.json in the folder is merged: entries of other seeds and kinds are
// kept, so the parts of a split run can share one folder (one after another).
//
// Killed at any moment, a run leaves only whole files (each is written to a
// temporary that is then renamed) and a valid index of whole piles (rewritten
// while the run goes on); with `resume` a second run makes only the piles the
// index lacks, and the folder ends byte for byte as after one uninterrupted run.
// A run's first act is to remove the temporaries that a killed run left.
#include <unpile/simulation/generate.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace unpile {

// How many objects a pile of a given seed has.
struct PileSizes {
  std::vector<int> list;     // cycled by seed: list[seed % size]
  int range_min = 0, range_max = 0;  // when list is empty: uniform in [min, max], drawn from the seed
  int objectsFor(std::uint64_t seed) const;
};
// "20", "10,20,30,40,50" or "10:50"; throws std::invalid_argument.
PileSizes parsePileSizes(const std::string& text);

struct DatasetOptions {
  GenerateOptions pile;          // everything but kind, objects and seed
  std::vector<PileKind> kinds;
  PileSizes sizes;
  std::uint64_t first_seed = 0;  // seeds [first_seed, end_seed)
  std::uint64_t end_seed = 0;
  std::string out_dir;
  bool resume = false;           // keep piles whose file and index entry exist
  int threads = 1;               // piles generated in parallel (0: all hardware threads)
  // After each pile, serialised: piles done, total, the file just written.
  std::function<void(int done, int total, const std::string& file)> progress;
  // Asked before each pile and during its simulation, from any thread: once it
  // answers true, the piles in progress are dropped, no new one is started, the
  // index of the piles written so far is written and Interrupted is thrown.
  std::function<bool()> stop_requested;
};

// The file name of a pile in a dataset folder.
std::string datasetFileName(PileKind kind, std::uint64_t seed);

// Writes the piles and index.json; returns the index.
nlohmann::json writeDataset(const DatasetOptions& options);

}  // namespace unpile
