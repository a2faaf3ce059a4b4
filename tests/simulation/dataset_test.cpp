// Datasets: K piles per kind from a base seed, an index, files identical to
// single `generate` runs, and seed ranges that split a run without changing it.
#include <unpile/simulation/dataset.hpp>

#include <unpile/core/error.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>
#include <string>

namespace unpile {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("unpile_dataset_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

DatasetOptions tiny(const fs::path& dir) {
  DatasetOptions d;
  d.kinds = {PileKind::kBox, PileKind::kCylinder};
  d.sizes = parsePileSizes("3,4");
  d.first_seed = 10;
  d.end_seed = 12;
  d.out_dir = dir.string();
  d.threads = 2;
  d.pile.settle_time = 5.0;
  return d;
}

TEST(PileSizes, ParseAndPick) {
  const PileSizes one = parsePileSizes("20");
  EXPECT_EQ(one.objectsFor(0), 20);
  EXPECT_EQ(one.objectsFor(7), 20);
  const PileSizes list = parsePileSizes("10,20,30");
  EXPECT_EQ(list.objectsFor(3), 10);
  EXPECT_EQ(list.objectsFor(5), 30);
  const PileSizes range = parsePileSizes("10:50");
  for (std::uint64_t s = 0; s < 200; ++s) {
    EXPECT_GE(range.objectsFor(s), 10);
    EXPECT_LE(range.objectsFor(s), 50);
  }
  EXPECT_EQ(range.objectsFor(17), parsePileSizes("10:50").objectsFor(17));
  EXPECT_THROW(parsePileSizes("ten"), std::invalid_argument);
  EXPECT_THROW(parsePileSizes("50:10"), std::invalid_argument);
  EXPECT_THROW(parsePileSizes("0"), std::invalid_argument);
  EXPECT_EQ(datasetFileName(PileKind::kBarrel, 42), "barrel-000042.json");
}

TEST(Dataset, IndexAndFilesMatchSingleRuns) {
  const fs::path dir = freshDir("single");
  const DatasetOptions d = tiny(dir);
  const nlohmann::json index = writeDataset(d);
  ASSERT_EQ(index["piles"].size(), 4u);
  EXPECT_EQ(index["piles"][0]["kind"], "box");
  EXPECT_EQ(index["piles"][0]["seed"], 10);
  EXPECT_EQ(index["piles"][0]["objects"], 3);  // "3,4" cycled by seed: 10 % 2 = 0
  EXPECT_EQ(index["piles"][3]["kind"], "cylinder");
  EXPECT_EQ(index["piles"][3]["objects"], 4);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "index.json")), index);
  // A dataset pile is byte for byte the single run with the same kind, size and seed.
  GenerateOptions g = d.pile;
  g.kind = PileKind::kCylinder;
  g.seed = 11;
  g.objects = 4;
  EXPECT_EQ(slurp(dir / "cylinder-000011.json"), generatePile(g).json.dump(2) + "\n");
  fs::remove_all(dir);
}

TEST(Dataset, SeedRangesSplitWithoutChangingIt) {
  const fs::path whole = freshDir("whole"), split = freshDir("split");
  DatasetOptions a = tiny(whole);
  a.kinds = {PileKind::kBox};
  a.end_seed = 13;
  writeDataset(a);
  DatasetOptions first = a, second = a;
  first.out_dir = second.out_dir = split.string();
  first.end_seed = 11;
  second.first_seed = 11;
  writeDataset(second);  // the later part first: the index is merged and sorted by seed
  writeDataset(first);
  EXPECT_EQ(slurp(whole / "index.json"), slurp(split / "index.json"));
  for (int s = 10; s < 13; ++s) {
    const std::string f = datasetFileName(PileKind::kBox, s);
    EXPECT_EQ(slurp(whole / f), slurp(split / f)) << f;
  }
  // Another parameter set in the same folder is refused rather than mixed in.
  DatasetOptions other = a;
  other.out_dir = split.string();
  other.pile.mass = {1.0, 2.0};
  EXPECT_THROW(writeDataset(other), std::runtime_error);
  fs::remove_all(whole);
  fs::remove_all(split);
}

TEST(Dataset, ResumeKeepsWhatIsThere) {
  const fs::path dir = freshDir("resume");
  DatasetOptions d = tiny(dir);
  d.kinds = {PileKind::kBox};
  writeDataset(d);
  const fs::file_time_type before = fs::last_write_time(dir / "box-000010.json");
  d.resume = true;
  d.end_seed = 13;
  const nlohmann::json index = writeDataset(d);
  EXPECT_EQ(index["piles"].size(), 3u);
  EXPECT_EQ(fs::last_write_time(dir / "box-000010.json"), before);
  fs::remove_all(dir);
}

// Stopped after some piles (or within one), a run leaves an index of the piles
// written, all whole; resumed, the folder is byte for byte the uninterrupted run's.
TEST(Dataset, StoppedRunKeepsWhatIsDoneAndResumesToTheSameBytes) {
  const fs::path whole = freshDir("unstopped");
  DatasetOptions d = tiny(whole);
  d.threads = 1;  // one pile after another: the stop lands at the same place every time
  writeDataset(d);
  // Stopped once the first pile is written (so the second is not started), or at
  // the 40th question (within a pile's simulation: the pile in progress is dropped).
  for (const bool within_a_pile : {false, true}) {
    const fs::path dir = freshDir(within_a_pile ? "stopped_within" : "stopped_between");
    DatasetOptions stopped = tiny(dir);
    stopped.threads = 1;
    int asked = 0, written = 0, asked_when_written = 0;
    stopped.progress = [&](int done, int, const std::string&) {
      written = done;
      asked_when_written = asked;
    };
    stopped.stop_requested = [&] { return within_a_pile ? ++asked >= 40 : written >= 1; };
    EXPECT_THROW(writeDataset(stopped), Interrupted);
    const nlohmann::json index = nlohmann::json::parse(slurp(dir / "index.json"));
    EXPECT_EQ(static_cast<int>(index["piles"].size()), written);
    EXPECT_LT(written, 4);
    // The pile in progress had been asked before (its first question comes before it starts).
    if (within_a_pile) EXPECT_LT(asked_when_written, 39);
    size_t piles = 0;
    for (const auto& entry : fs::directory_iterator(dir)) piles += entry.path().filename() != "index.json";
    EXPECT_EQ(piles, index["piles"].size());  // the pile in progress is dropped, not half written
    for (const nlohmann::json& e : index["piles"])
      EXPECT_EQ(slurp(dir / e["file"].get<std::string>()), slurp(whole / e["file"].get<std::string>()));
    DatasetOptions resumed = tiny(dir);
    resumed.resume = true;
    writeDataset(resumed);
    for (const auto& entry : fs::directory_iterator(whole))
      EXPECT_EQ(slurp(dir / entry.path().filename()), slurp(entry.path())) << entry.path().filename();
    fs::remove_all(dir);
  }
  fs::remove_all(whole);
}

}  // namespace
}  // namespace unpile
