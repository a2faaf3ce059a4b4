// unpile worlds and unpile decide as a user runs them: Table 5.2's counts, the
// complete (CSO) case from the analysis, probabilities from a file with a
// hand-computed answer, the sampled and drop-lowest methods, and bad input.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using unpile::test::Cli;
using unpile::test::lines;
using unpile::test::quotedStack3;
using unpile::test::Result;

const std::string kStack = quotedStack3();

// A certainly supports B, B supports C with 0.8, A supports C with 0.3 (the hand
// computation of tests/worlds/exact_worlds_test.cpp: EC 37/22, 12/22, 0).
const char* kStackProbabilities = R"({"pairs": [
  {"from": "A", "to": "B", "p": 1.0}, {"from": "A", "to": "C", "p": 0.3},
  {"from": "B", "to": "A", "p": 0.0}, {"from": "B", "to": "C", "p": 0.8},
  {"from": "C", "to": "A", "p": 0.0}, {"from": "C", "to": "B", "p": 0.0}]})";

double expectedCostOf(const json& report, const std::string& id) {
  for (const json& o : report["objects"])
    if (o["id"] == id) return o["expected_cost"].get<double>();
  ADD_FAILURE() << "no object " << id;
  return -1.0;
}

TEST_F(Cli, WorldsCountsTable52) {
  const std::pair<int, std::pair<unsigned long long, unsigned long long>> expected[] = {
      {3, {64, 29}}, {4, {4096, 355}}, {5, {1048576, 6942}}, {6, {1073741824, 209527}}};
  for (const auto& [n, counts] : expected) {
    const Result r = run("worlds --objects " + std::to_string(n));
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = r.outJson();
    EXPECT_EQ(j["objects"], n);
    EXPECT_EQ(j["pairs"], n * (n - 1));
    EXPECT_EQ(j["all"].get<unsigned long long>(), counts.first);
    EXPECT_EQ(j["consistent"].get<unsigned long long>(), counts.second);
  }
}

TEST_F(Cli, WorldsBeyondTheExactLimitIsRefused) {
  const Result r = run("worlds --objects 9 --out w.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--objects"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{});
}

// Every object known: the one world of analyze's SUPP.
TEST_F(Cli, DecideCompleteIsTheAnalysisWorld) {
  const Result r = run("decide " + kStack + " --complete");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = r.outJson();
  EXPECT_EQ(j["case"], "complete");
  EXPECT_EQ(j["method"], "exact");
  EXPECT_EQ(j["worlds"], 1);
  EXPECT_EQ(j["choice"], "C");
  EXPECT_EQ(expectedCostOf(j, "A"), 2.0);
  EXPECT_EQ(expectedCostOf(j, "B"), 1.0);
  EXPECT_EQ(expectedCostOf(j, "C"), 0.0);
  EXPECT_EQ(j["pairs"].size(), 3u);  // SUPP(A, B), SUPP(A, C), SUPP(B, C); the floor is not a candidate
  const json analysis = run("analyze " + kStack).outJson();
  for (const json& o : analysis["objects"]) EXPECT_EQ(expectedCostOf(j, o["id"]), o["cost"].get<double>());
}

TEST_F(Cli, DecideFromProbabilitiesMatchesTheHandComputation) {
  write("p.json", kStackProbabilities);
  const Result r = run("decide " + kStack + " --probabilities p.json --out d.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(unpile::test::slurp(path("d.json")));
  EXPECT_EQ(j["case"], "incomplete");
  EXPECT_EQ(j["method"], "exact");
  EXPECT_EQ(j["source"], "probabilities");
  EXPECT_EQ(j["worlds"], 29);
  EXPECT_EQ(j["choice"], "C");
  EXPECT_NEAR(expectedCostOf(j, "A"), 37.0 / 22.0, 1e-12);
  EXPECT_NEAR(expectedCostOf(j, "B"), 12.0 / 22.0, 1e-12);
  EXPECT_NEAR(expectedCostOf(j, "C"), 0.0, 1e-12);
  ASSERT_EQ(j["pairs"].size(), 6u);
  for (const json& pair : j["pairs"])
    if (pair["from"] == "A" && pair["to"] == "C") {
      EXPECT_EQ(pair["p"], 0.3);
      EXPECT_NEAR(pair["marginal"].get<double>(), 15.0 / 22.0, 1e-12);
    }
  // The report's pairs read back as probabilities give the same report.
  const Result again = run("decide " + kStack + " --probabilities d.json");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.outJson(), j);
}

TEST_F(Cli, DecideSampledStatesItsErrorAndRepeatsItsBytes) {
  write("p.json", kStackProbabilities);
  const std::string args = "decide " + kStack + " --probabilities p.json --method sampled --samples 4000 --seed 3";
  const Result r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = r.outJson();
  EXPECT_EQ(j["method"], "sampled");
  EXPECT_EQ(j["worlds"], 4000);
  EXPECT_EQ(j["sampling"]["seed"], 3);
  const double exact[] = {37.0 / 22.0, 12.0 / 22.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const json& o = j["objects"][k];
    EXPECT_NEAR(o["expected_cost"].get<double>(), exact[k], 4.0 * o["standard_error"].get<double>() + 1e-12);
  }
  EXPECT_EQ(run(args).out, r.out);
}

TEST_F(Cli, DecideDropLowestKeepsTheHighest) {
  write("p.json", kStackProbabilities);
  const Result r = run("decide " + kStack + " --probabilities p.json --method drop-lowest --keep 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = r.outJson();
  EXPECT_EQ(j["method"], "drop-lowest");
  EXPECT_EQ(j["worlds"], 4);  // two objects kept: B and C
  EXPECT_TRUE(j["objects"][0]["expected_cost"].is_null());  // A, the lowest
  EXPECT_NEAR(expectedCostOf(j, "B"), 0.8, 1e-12);  // over B and C alone, nothing to normalise
  EXPECT_EQ(j["choice"], "C");
}

// Bad input: one line naming the file and the field, exit 2, nothing written.
TEST_F(Cli, DecideBadInputExits2AndWritesNothing) {
  struct Case {
    std::string args, file_text, names;
  };
  const std::string missing_pair = R"({"pairs": [{"from": "A", "to": "B", "p": 0.5}]})";
  const std::string bad_p = R"({"pairs": [{"from": "A", "to": "B", "p": 1.5}]})";
  const std::string unknown_id = R"({"pairs": [{"from": "A", "to": "Z", "p": 0.5}]})";
  const Case cases[] = {
      {"decide " + kStack + " --out d.json", "", "cloud"},
      {"decide " + kStack + " --probabilities bad.json --out d.json", missing_pair, "SUPP(A, C)"},
      {"decide " + kStack + " --probabilities bad.json --out d.json", bad_p, "pairs[0].p"},
      {"decide " + kStack + " --probabilities bad.json --out d.json", unknown_id, "pairs[0].to"},
      {"decide " + kStack + " --probabilities bad.json --out d.json", "{not json", "bad.json"},
      {"decide " + kStack + " --probabilities bad.json --method exact --keep 0 --out d.json", missing_pair, "--keep"},
      {"decide " + kStack + " --complete --probabilities bad.json --out d.json", missing_pair, "--complete"},
  };
  for (const Case& c : cases) {
    if (!c.file_text.empty()) write("bad.json", c.file_text);
    const Result r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("d.json"))) << c.args;
    std::filesystem::remove(path("bad.json"));
  }
}

// A cloud that is not the scan of the scene, and a cloud file that is not there.
TEST_F(Cli, DecideRefusesACloudThatDoesNotMatch) {
  write("far.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                   "end_header\n10 10 10\n");
  json scene = json::parse(unpile::test::slurp(std::string(UNPILE_TEST_DATA) + "/analysis/stack3.json"));
  scene["cloud"] = "far.ply";
  write("scene.json", scene.dump());
  Result r = run("decide scene.json --probabilities /dev/null --out d.json");
  EXPECT_EQ(r.status, 2) << r.err;
  r = run("decide scene.json --out d.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("object 'A'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'cloud'"), std::string::npos) << r.err;
  scene["cloud"] = "missing.pcd";
  write("scene.json", scene.dump());
  r = run("decide scene.json --out d.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("missing.pcd"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("d.json")));
}

// The learned path end to end: generated piles, a dataset, a random forest, the
// scan of a pile cut down to five seen objects, decide with the model (and with
// the shipped one). The
// dataset's labels are replaced by a height rule (the lower supports the higher)
// so that the forest trains on any draw: what the labels mean is the dataset's
// business, here the plumbing of decide is under test.
TEST_F(Cli, DecideWithALearnedModel) {
  ASSERT_EQ(run("generate --count 6 --objects 25 --seed 1 --out-dir piles").status, 0);
  Result r = run("dataset --piles piles --detected 5 --sets-per-pile 4 --resolution-scale 0.2 --out data.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> rows = lines(unpile::test::slurp(path("data.csv")));
  std::vector<std::string> header;
  for (std::stringstream in(rows[0]); std::getline(in, header.emplace_back(), ',');) {}
  header.pop_back();
  const auto column = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  std::ofstream relabelled(path("heights.csv"));
  relabelled << rows[0] << "\n";
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> cells;
    for (std::stringstream in(rows[k]); std::getline(in, cells.emplace_back(), ',');) {}
    cells.pop_back();
    cells[column("label")] = std::stod(cells[column("h_x")]) + 0.1 < std::stod(cells[column("h_y")]) ? "1" : "0";
    for (std::size_t c = 0; c < cells.size(); ++c) relabelled << (c ? "," : "") << cells[c];
    relabelled << "\n";
  }
  relabelled.close();
  r = run("learn heights.csv --model rf --out rf.model --report learn.json");
  ASSERT_EQ(r.status, 0) << r.err;

  r = run("scan piles/box-000001.json --resolution-scale 0.2 --out cloud.pcd --scene-out scanned.json --report scan.json");
  ASSERT_EQ(r.status, 0) << r.err;
  // Five movable objects the scan saw, with the static ones: a detected set.
  const json scan = json::parse(unpile::test::slurp(path("scan.json")));
  std::vector<std::string> seen;
  for (const json& o : scan["objects"])
    if (!o["static"].get<bool>() && o["points"].get<int>() > 0 && seen.size() < 5) seen.push_back(o["id"]);
  ASSERT_EQ(seen.size(), 5u);
  json scene = json::parse(unpile::test::slurp(path("scanned.json")));
  json kept = json::array();
  for (const json& o : scene["objects"])
    if (o.value("static", false) || std::find(seen.begin(), seen.end(), o["id"]) != seen.end()) kept.push_back(o);
  scene["objects"] = kept;
  write("seen.json", scene.dump());

  r = run("decide seen.json --model rf.model --out d.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json d = json::parse(unpile::test::slurp(path("d.json")));
  EXPECT_EQ(d["source"], "model");
  EXPECT_EQ(d["method"], "exact");
  EXPECT_EQ(d["worlds"], 6942);
  EXPECT_EQ(d["pairs"].size(), 20u);
  EXPECT_EQ(d["objects"].size(), 5u);
  for (const json& pair : d["pairs"]) EXPECT_TRUE(pair["p"] >= 0.0 && pair["p"] <= 1.0) << pair;
  // The model's probabilities, given back as a file, make the same decision.
  r = run("decide seen.json --probabilities d.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json again = r.outJson();
  EXPECT_EQ(again["objects"], d["objects"]);
  EXPECT_EQ(again["choice"], d["choice"]);

  // Without --model: the model shipped with unpile.
  r = run("decide seen.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json shipped = r.outJson();
  EXPECT_EQ(shipped["source"], "model");
  EXPECT_EQ(shipped["pairs"].size(), 20u);
  EXPECT_EQ(shipped["worlds"], 6942);

  write("bad.model", "not a model\n");
  r = run("decide seen.json --model bad.model --out e.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("bad.model"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("e.json")));
}

}  // namespace
