// What the commands tell the user beside the contract's JSON: refine's
// unresolved overlaps, unsupported objects and memory, plan's table, compare's
// units, undefined rates in agree reports, and progress lines that stay plain
// in a log file.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "../common/sanitized.hpp"
#include "cli_fixture.hpp"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using unpile::test::Cli;
using unpile::test::lines;
using unpile::test::quotedData;
using unpile::test::quotedExample;
using unpile::test::Result;

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

// ---------------------------------------------------------------- refine

// One node cannot separate the overlapping pair: the refined scene is still
// written, says "success": false, and stderr says so in one line.
TEST_F(Cli, RefineThatLeavesOverlapsSaysSoAndExits0) {
  const Result r =
      run("refine " + quotedData("cli/overlap.json") + " --method astar --max-nodes 1 --no-settle --out refined.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("overlap.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("overlaps remain"), std::string::npos) << r.err;
  std::ifstream in(path("refined.json"));
  const json refined = json::parse(in);
  const json& info = refined["refinement"];
  EXPECT_EQ(info["success"], false);
  EXPECT_EQ(info["nodes"], 1);
  // What validate finds in the written scene is what the report says is left.
  const Result check = run("validate refined.json");
  ASSERT_EQ(check.status, 0) << check.err;
  ASSERT_GT(info["remaining_overlaps"].get<int>(), 0);
  EXPECT_EQ(check.outJson()["overlaps"].size(), info["remaining_overlaps"].get<size_t>());

  // A refinement that succeeds says nothing.
  const Result ok = run("refine " + quotedData("cli/overlap.json") + " --method astar --out ok.json");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
}

// Detections with no floor below them (y up, two side walls and a plate above):
// settling leaves every box where it was and names them in "unsupported" and on stderr.
TEST_F(Cli, RefineSettleWithoutAFloorLeavesTheBoxesAndNamesThem) {
  const Result r = run("refine " + quotedData("refine/floorless_yup.json") + " --out refined.json");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("7 objects left where they were"), std::string::npos) << r.err;
  std::ifstream in(path("refined.json")), original(std::string(UNPILE_TEST_DATA) + "/refine/floorless_yup.json");
  const json refined = json::parse(in), input = json::parse(original);
  const json& info = refined["refinement"];
  EXPECT_EQ(info["unsupported"], json({"box1", "box2", "box3", "box4", "box5", "box6", "box7"}));
  EXPECT_EQ(info["settle_complete"], true);
  EXPECT_EQ(info["settle_reach"], 0.5);
  for (size_t i = 0; i < input["objects"].size(); ++i)
    EXPECT_EQ(refined["objects"][i]["pose"]["position"], input["objects"][i]["pose"]["position"]) << i;
}

// A* on 150 boxes thrown into a 2 x 2 x 1.4 m space (about a thousand overlapping
// pairs, twice as many children per expansion) keeps only the states it expands: its
// memory grows with --max-nodes, not with every child generated (which passed
// 4 GB at --max-nodes 500). Measured as the child's peak resident size.
TEST_F(Cli, AStarMemoryIsBoundedByItsNodeBudget) {
  if (unpile::test::kAddressSanitized) GTEST_SKIP() << "peak memory is measured on an uninstrumented build";
  std::mt19937 random(3);
  std::uniform_real_distribution<double> across(-1.0, 1.0), up(0.2, 1.2);
  json scene = {{"objects", json::array()}};
  scene["objects"].push_back(json::parse(
      R"({"id": "floor", "static": true, "shape": {"type": "box", "size": [10, 10, 0.1]}, "pose": {"position": [0, 0, -0.05]}})"));
  for (int i = 0; i < 150; ++i) {
    const double x = across(random), y = across(random), z = up(random);
    scene["objects"].push_back({{"id", "B" + std::to_string(i)},
                                {"shape", {{"type", "box"}, {"size", {0.4, 0.4, 0.4}}}},
                                {"pose", {{"position", {x, y, z}}}}});
  }
  write("heap.json", scene.dump());
  const Result r = run("refine heap.json --method astar --max-nodes 100 --no-settle --out refined.json");
  ASSERT_EQ(r.status, 0) << r.err;
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, 100 * 1024) << "peak resident kB";  // about 35 MB
}

// ---------------------------------------------------------------- plan

// The table lists the JSON plan's steps in order, then its outcome.
void expectTableMatchesJson(const std::string& table, const json& plan) {
  const std::vector<std::string> rows = lines(table);
  const json& steps = plan["steps"];
  ASSERT_EQ(rows.size(), steps.size() + 2) << table;
  EXPECT_EQ(words(rows[0]), (std::vector<std::string>{"step", "remove", "cost", "hold", "moves"}));
  for (size_t k = 0; k < steps.size(); ++k) {
    SCOPED_TRACE(rows[k + 1]);
    const std::vector<std::string> w = words(rows[k + 1]);
    ASSERT_GE(w.size(), 5u);
    EXPECT_EQ(w[0], std::to_string(k + 1));
    EXPECT_EQ(w[1], steps[k]["remove"].get<std::string>());
    EXPECT_EQ(w[2], std::to_string(steps[k]["cost"].get<int>()));
    EXPECT_EQ(w[3], steps[k].contains("hold") ? steps[k]["hold"].get<std::string>() : "-");
    const std::vector<std::string> moved(w.begin() + 4, w.end());
    EXPECT_EQ(moved, steps[k].contains("moved") ? steps[k]["moved"].get<std::vector<std::string>>()
                                                : std::vector<std::string>{"-"});
  }
  const std::string outcome = rows.back();
  EXPECT_EQ(outcome.rfind("outcome: " + plan["outcome"].get<std::string>(), 0), 0u) << outcome;
  if (plan.contains("note")) {
    EXPECT_NE(outcome.find(plan["note"].get<std::string>()), std::string::npos) << outcome;
  }
}

// With --summary the scene goes to --out first, so a failing --out prints no summary.
TEST_F(Cli, RefineSummaryAfterTheSceneIsWritten) {
  const Result failed = run("refine " + quotedData("analysis/stack3.json") + " --summary --out nodir/x.json");
  EXPECT_EQ(failed.status, 1);
  EXPECT_EQ(failed.out, "");
  EXPECT_TRUE(files().empty());
  const Result done = run("refine " + quotedData("analysis/stack3.json") + " --summary --out x.json");
  ASSERT_EQ(done.status, 0) << done.err;
  EXPECT_NE(done.out.find("refine ("), std::string::npos) << done.out;
  EXPECT_EQ(files(), std::vector<std::string>{"x.json"});
}

TEST_F(Cli, PlanTableListsTheStepsAndTheOutcome) {
  // A plain stack, a lever that needs a second arm, and a pile that cannot stand.
  ASSERT_EQ(run("refine " + quotedExample("boxes20_noisy.json") + " --out noisy_refined.json").status, 0);
  for (const std::string& scene : {quotedData("analysis/stack3.json"), quotedData("analysis/lever.json"),
                                  std::string("noisy_refined.json")}) {
    SCOPED_TRACE(scene);
    const Result j = run("plan " + scene);
    ASSERT_EQ(j.status, 0) << j.err;
    const Result t = run("plan " + scene + " --format table");
    ASSERT_EQ(t.status, 0) << t.err;
    expectTableMatchesJson(t.out, j.outJson());
  }
  const Result lever = run("plan " + quotedData("analysis/lever.json"));
  ASSERT_TRUE(lever.outJson()["steps"][0].contains("hold")) << "the lever should need a second arm";
  EXPECT_EQ(run("plan " + quotedData("analysis/stack3.json") + " --format yaml").status, 2);
}

// ---------------------------------------------------------------- compare

TEST_F(Cli, CompareNamesItsUnits) {
  const Result r = run("compare " + quotedData("cli/compare_refined.json") + " " +
                       quotedData("cli/compare_truth.json") + " --initial " + quotedData("cli/compare_noisy_yup.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json e = r.outJson();
  EXPECT_EQ(e["units"], json({{"ipe", "m"}, {"rpe", "m"}, {"per", "%"}}));
  for (const char* field : {"ipe", "rpe", "per"}) EXPECT_TRUE(e[field].is_number()) << field;
  const Result help = run("compare --help");
  ASSERT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("(m"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("(%)"), std::string::npos) << help.out;
  EXPECT_NE(run("--help").out.find("RPE (m) and PER (%)"), std::string::npos);
}

// ---------------------------------------------------------------- agree

// Two boxes apart on a floor: the analysis calls both safe, nothing moves in
// simulation; nothing is predicted unsafe and nothing is found, so precision
// and recall are 0/0.
const char* kTwoApart = R"({"objects": [
  {"id": "floor", "static": true, "shape": {"type": "box", "size": [4, 4, 0.1]}, "pose": {"position": [0, 0, -0.05]}},
  {"id": "A", "shape": {"type": "box", "size": [0.4, 0.4, 0.4]}, "pose": {"position": [-0.6, 0, 0.2]}},
  {"id": "B", "shape": {"type": "box", "size": [0.4, 0.4, 0.4]}, "pose": {"position": [0.6, 0, 0.2]}}]})";

void expectRates(const json& c) {
  const long tp = c["tp"], fp = c["fp"], fn = c["fn"], tn = c["tn"];
  auto expectRate = [&](const char* name, long num, long den) {
    SCOPED_TRACE(name);
    if (den == 0) EXPECT_TRUE(c[name].is_null()) << c.dump();
    else EXPECT_DOUBLE_EQ(c[name].get<double>(), static_cast<double>(num) / den) << c.dump();
  };
  expectRate("precision", tp, tp + fp);
  expectRate("recall", tp, tp + fn);
  expectRate("accuracy", tp + tn, tp + fp + fn + tn);
}

// A dataset index whose pile list is not one, or whose entries name no file, or
// that nests without end, is bad input: exit 2, one line naming the file and
// the field, no report (it used to judge no piles and report accuracy 1).
TEST_F(Cli, AgreeRefusesAMalformedIndex) {
  fs::create_directories(path("set"));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"piles": 5})", "field 'piles'"},
      {R"({"piles": [5]})", "field 'piles[0].file'"},
      {R"({"piles": [{"file": "a.json"}, {"file": 7}]})", "field 'piles[1].file'"},
      {R"({"piles": [{"file": ""}]})", "field 'piles[0].file'"},
      {R"({"piles": )" + deep + "}", "nested deeper than"}};
  for (const auto& [index, named] : cases) {
    SCOPED_TRACE(index.substr(0, 60));
    write("set/index.json", index);
    const Result r = run("agree set/index.json --out agree.json");
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("index.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("agree.json")));
  }
}

// An oracle report (agree --oracle-dir) or an agree report (--merge) that nests
// without end is refused the same way, not read into a stack overflow.
TEST_F(Cli, AgreeRefusesDeeplyNestedReports) {
  const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  write("deep.json", deep);
  const Result merged = run("agree --merge deep.json");
  EXPECT_EQ(merged.status, 2) << merged.err;
  EXPECT_NE(merged.err.find("deep.json"), std::string::npos) << merged.err;
  write("apart.json", kTwoApart);
  fs::create_directories(path("oracles"));
  write("oracles/apart.oracle.json", deep);
  const Result cached = run("agree apart.json --oracle-dir oracles");
  EXPECT_EQ(cached.status, 2) << cached.err;
  EXPECT_NE(cached.err.find("apart.oracle.json"), std::string::npos) << cached.err;
  EXPECT_NE(cached.err.find("nested deeper than"), std::string::npos) << cached.err;
}

TEST_F(Cli, UndefinedPrecisionAndRecallAreNull) {
  write("apart.json", kTwoApart);
  const Result r = run("agree apart.json --out apart_agree.json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("apart_agree.json"));
  const json report = json::parse(in);
  const json& removal = report["total"]["cascade"]["removal"];
  EXPECT_EQ(removal["tn"], 2) << removal.dump();
  EXPECT_TRUE(removal["precision"].is_null()) << removal.dump();
  EXPECT_TRUE(removal["recall"].is_null()) << removal.dump();
  EXPECT_DOUBLE_EQ(removal["accuracy"].get<double>(), 1.0);
  for (const char* analysis : {"local", "cascade"})
    for (const char* kind : {"removal", "pair"}) {
      expectRates(report["total"][analysis][kind]);
      expectRates(report["piles"][0][analysis][kind]);
    }

  // The table prints "-" where the rate is undefined.
  const Result table = run("agree --merge apart_agree.json --format table");
  ASSERT_EQ(table.status, 0) << table.err;
  bool precision_row = false;
  for (const std::string& line : lines(table.out))
    if (line.rfind("precision", 0) == 0) {
      precision_row = true;
      EXPECT_EQ(words(line), (std::vector<std::string>{"precision", "-", "-"})) << line;
    }
  EXPECT_TRUE(precision_row) << table.out;

  // Merged with a pile where the analysis predicts unsafe removals, the rates
  // are those of the summed counts.
  ASSERT_EQ(run("agree " + quotedData("analysis/stack3.json") + " --out stack_agree.json").status, 0);
  const Result merged = run("agree --merge apart_agree.json stack_agree.json");
  ASSERT_EQ(merged.status, 0) << merged.err;
  const json total = merged.outJson()["total"];
  EXPECT_EQ(total["piles"], 2);
  for (const char* analysis : {"local", "cascade"})
    for (const char* kind : {"removal", "pair"}) expectRates(total[analysis][kind]);
  EXPECT_TRUE(total["cascade"]["removal"]["precision"].is_number()) << total.dump();
}

// ---------------------------------------------------------------- progress

// stderr goes to a file in these tests: the progress must be plain lines, at
// most about one a second, the last one the whole count.
void expectPlainProgress(const std::string& err, const std::string& label, double seconds) {
  EXPECT_EQ(err.find('\r'), std::string::npos) << err;
  EXPECT_EQ(err.find('\033'), std::string::npos) << err;
  const std::vector<std::string> progress = lines(err);
  ASSERT_FALSE(progress.empty());
  for (const std::string& line : progress) EXPECT_EQ(line.rfind(label + " [", 0), 0u) << line;
  EXPECT_LE(progress.size(), static_cast<size_t>(seconds) + 2) << err;
}

double secondsOf(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST_F(Cli, ProgressIntoAFileIsPlainLinesWithCountsAndTimeLeft) {
  const std::string stack = quotedData("analysis/stack3.json");
  // oracle, 3 runs: a control and 3 removals in each, counted over all runs.
  auto start = std::chrono::steady_clock::now();
  const Result oracle = run("oracle " + stack + " --runs 3 --progress");
  ASSERT_EQ(oracle.status, 0) << oracle.err;
  expectPlainProgress(oracle.err, "oracle", secondsOf(start));
  const size_t removals = oracle.outJson()["removals"].size();
  const std::string all = std::to_string(3 * (removals + 1));
  EXPECT_NE(lines(oracle.err).back().find(all + "/" + all + " simulations"), std::string::npos) << oracle.err;
  EXPECT_NE(lines(oracle.err).front().find(" left"), std::string::npos) << oracle.err;  // the first is never the last

  // agree counts piles and removals.
  write("apart.json", kTwoApart);
  start = std::chrono::steady_clock::now();
  const Result agree = run("agree " + stack + " apart.json --progress");
  ASSERT_EQ(agree.status, 0) << agree.err;
  expectPlainProgress(agree.err, "agree", secondsOf(start));
  const long judged = agree.outJson()["total"]["removals"];
  EXPECT_NE(lines(agree.err).back().find("2/2 piles, " + std::to_string(judged) + " removals"), std::string::npos)
      << agree.err;

  start = std::chrono::steady_clock::now();
  const Result analyze = run("analyze " + quotedExample("boxes20_truth.json") + " --progress");
  ASSERT_EQ(analyze.status, 0) << analyze.err;
  expectPlainProgress(analyze.err, "analyze", secondsOf(start));
  EXPECT_NE(lines(analyze.err).back().find(" removals"), std::string::npos) << analyze.err;

  // Without --progress, a file gets no progress at all.
  const Result quiet = run("oracle " + stack);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

}  // namespace
