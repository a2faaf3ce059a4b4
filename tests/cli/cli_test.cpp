// The unpile command line as a user runs it (docs/format.md, "Command line"):
// exit statuses, one-line errors, nothing written on bad input, and the JSON
// that validate, refine, perturb and compare write.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using unpile::test::Cli;
using unpile::test::quote;
using unpile::test::Result;
using unpile::test::slurp;

std::string data(const std::string& name) { return std::string(UNPILE_TEST_DATA) + "/cli/" + name; }

std::vector<double> position(const json& object) { return object["pose"]["position"].get<std::vector<double>>(); }

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// ---------------------------------------------------------------- validate

TEST_F(Cli, ValidateListsOverlappingPairsWithTheirDepth) {
  const Result r = run("validate " + quote(data("overlap.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = r.outJson();
  EXPECT_EQ(report["valid"], true);
  EXPECT_EQ(report["objects"], 4);
  EXPECT_EQ(report["movable"], 3);
  // A and B overlap by 0.1 m; the boxes resting on the floor only touch it.
  ASSERT_EQ(report["overlaps"].size(), 1u) << report.dump();
  const json& pair = report["overlaps"][0];
  std::vector<std::string> ids = {pair["a"], pair["b"]};
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::string>{"A", "B"}));
  EXPECT_NEAR(pair["depth"].get<double>(), 0.1, 1e-9);
}

TEST_F(Cli, ValidateReadsStdinAndWritesOut) {
  const Result r = run("validate - --out report.json", data("overlap.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the report went to --out
  const json report = readJsonFile(path("report.json").string());
  ASSERT_EQ(report["overlaps"].size(), 1u);
  EXPECT_NEAR(report["overlaps"][0]["depth"].get<double>(), 0.1, 1e-9);
  EXPECT_EQ(files(), std::vector<std::string>{"report.json"});  // no temporary left behind
}

// ---------------------------------------------------------------- bad input

struct BadFile {
  const char* file;
  std::string object;  // "" when there is none to name
  std::string field;
};

const std::vector<BadFile> kBadFiles = {
    {"bad_json.json", "", ""},
    {"bad_size.json", "flat", "shape.size"},
    {"bad_duplicate.json", "twin", "id"},
    {"bad_infinite.json", "far", "pose.position[1]"},
    {"bad_coplanar.json", "sheet", "shape.vertices"},
    {"bad_quaternion.json", "spin", "pose.orientation"},
};

void expectOneLineNaming(const Result& r, const std::string& file, const BadFile& bad) {
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "") << "wrote to stdout on bad input";
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  if (!bad.object.empty()) {
    EXPECT_NE(r.err.find("object '" + bad.object + "'"), std::string::npos) << r.err;
  }
  if (!bad.field.empty()) {
    EXPECT_NE(r.err.find("field '" + bad.field + "'"), std::string::npos) << r.err;
  } else {
    EXPECT_NE(r.err.find("unreadable JSON"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, BadInputExitsWithStatus2OneLineAndWritesNothing) {
  // Every kind of bad file through the three commands that write scenes or reports.
  for (const BadFile& bad : kBadFiles) {
    for (const std::string command : {"validate", "refine", "perturb --seed 1"}) {
      SCOPED_TRACE(std::string(bad.file) + " / " + command);
      const Result r = run(command + " " + quote(data(bad.file)) + " --out X.json");
      expectOneLineNaming(r, bad.file, bad);
      EXPECT_TRUE(files().empty()) << "created " << files().front();
    }
  }
}

TEST_F(Cli, BadInputIsRejectedByEveryCommandAndFromStdin) {
  // Two kinds (a bad field, a number JSON cannot hold in a double) through the rest.
  for (const BadFile& bad : {kBadFiles[1], kBadFiles[3]}) {
    const std::string scene = data(bad.file);
    for (const std::string command : {"refine --method astar --summary", "analyze", "plan"}) {
      SCOPED_TRACE(std::string(bad.file) + " / " + command);
      const Result r = run(command + " " + quote(scene) + " --out X.json");
      expectOneLineNaming(r, bad.file, bad);
      EXPECT_TRUE(files().empty()) << "created " << files().front();
    }
    SCOPED_TRACE(bad.file);
    const Result from_stdin = run("refine - --out X.json", scene);
    expectOneLineNaming(from_stdin, "-", bad);
    EXPECT_EQ(from_stdin.err.rfind("-: ", 0), 0u) << from_stdin.err;  // stdin is named "-"
    EXPECT_TRUE(files().empty());
    // Any of compare's three scenes may be the bad one.
    const std::string good = quote(data("compare_truth.json"));
    const std::vector<std::string> compares = {quote(scene) + " " + good + " --initial " + good,
                                               good + " " + quote(scene) + " --initial " + good,
                                               good + " " + good + " --initial " + quote(scene)};
    for (const std::string& args : compares) {
      const Result r = run("compare " + args + " --out X.json");
      expectOneLineNaming(r, bad.file, bad);
      EXPECT_TRUE(files().empty());
    }
  }
}

TEST_F(Cli, BadInputLeavesAnExistingOutputFileAlone) {
  const std::string precious = "{\"precious\": true}\n";
  for (const BadFile& bad : {kBadFiles[0], kBadFiles[1], kBadFiles[3]}) {
    for (const std::string command : {"validate", "refine", "perturb"}) {
      SCOPED_TRACE(std::string(bad.file) + " / " + command);
      { std::ofstream(path("X.json"), std::ios::binary) << precious; }
      const Result r = run(command + " " + quote(data(bad.file)) + " --out X.json");
      EXPECT_EQ(r.status, 2);
      EXPECT_EQ(slurp(path("X.json")), precious) << "clobbered";
      EXPECT_EQ(files(), std::vector<std::string>{"X.json"});
    }
  }
}

TEST_F(Cli, MissingSceneFileExitsWithStatus2) {
  for (const std::string command : {"validate", "refine", "perturb"}) {
    SCOPED_TRACE(command);
    const Result r = run(command + " no_such_scene.json --out X.json");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("no_such_scene.json"), std::string::npos) << r.err;
    EXPECT_TRUE(files().empty());
  }
}

TEST_F(Cli, UsageErrorsExitWithStatus2) {
  const std::string scene = quote(data("overlap.json"));
  const std::vector<std::string> usages = {"",
                                           "frobnicate",
                                           "frobnicate " + scene,
                                           "validate",
                                           "validate " + scene + " --no-such-option",
                                           "refine " + scene + " --method bogus",
                                           "perturb " + scene + " --sigma-t -1",
                                           "perturb " + scene + " --seed notanumber",
                                           "compare " + scene + " " + scene,
                                           "--no-such-option"};
  for (const std::string& args : usages) {
    SCOPED_TRACE(args);
    const Result r = run(args + " --out X.json");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(files().empty());
  }
}

TEST_F(Cli, VersionAndHelpExitWith0) {
  const Result version = run("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("unpile ", 0), 0u) << version.out;
  EXPECT_NE(version.out.find_first_of("0123456789"), std::string::npos) << version.out;

  const Result help = run("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* command : {"validate", "refine", "perturb", "compare"})
    EXPECT_NE(help.out.find(command), std::string::npos) << "--help does not mention " << command;

  const Result refine_help = run("refine --help");
  EXPECT_EQ(refine_help.status, 0);
  EXPECT_NE(refine_help.out.find("--method"), std::string::npos);
  EXPECT_NE(refine_help.out.find("--out"), std::string::npos);
  EXPECT_EQ(run("perturb --help").status, 0);
  EXPECT_NE(run("perturb --help").out.find("--seed"), std::string::npos);
}

// ---------------------------------------------------------------- refine

TEST_F(Cli, RefineSeparatesTheBoxesAndKeepsTheRestOfTheFile) {
  const json input = readJsonFile(data("overlap.json"));
  const Result r = run("refine " + quote(data("overlap.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = r.outJson();

  const json& info = out["refinement"];
  EXPECT_EQ(info["success"], true);
  EXPECT_EQ(info["method"], "dls");  // the default (auto): one overlapping pair, resolved at once
  ASSERT_TRUE(info["nodes"].is_number_integer());
  EXPECT_GE(info["nodes"].get<int>(), 1);
  ASSERT_TRUE(info["seconds"].is_number());
  EXPECT_GE(info["seconds"].get<double>(), 0.0);
  ASSERT_TRUE(info["total_translation"].is_number());
  // Separating two boxes that overlap by 0.1 takes at least 0.1 of relative motion,
  // and the smallest solution needs no more.
  const double total = info["total_translation"].get<double>();
  EXPECT_GE(total, 0.1 - 1e-7);
  EXPECT_LE(total, 0.1 + 1e-4);

  // Same ids in the same order; the reported total is what the poses moved.
  ASSERT_EQ(out["objects"].size(), input["objects"].size());
  double moved = 0.0;
  for (size_t k = 0; k < input["objects"].size(); ++k) {
    EXPECT_EQ(out["objects"][k]["id"], input["objects"][k]["id"]);
    moved += distance(position(out["objects"][k]), position(input["objects"][k]));
  }
  EXPECT_NEAR(moved, total, 1e-6);
  // Unknown fields are kept, at the top, per object and inside poses.
  EXPECT_EQ(out["note"], input["note"]);
  EXPECT_EQ(out["objects"][0]["colour"], "grey");
  EXPECT_EQ(out["objects"][2]["label"], input["objects"][2]["label"]);
  EXPECT_EQ(out["objects"][2]["pose"]["frame_id"], "map");
  EXPECT_EQ(out["objects"][1]["mass"], input["objects"][1]["mass"]);
  // The static floor never moves, so its entry is untouched.
  EXPECT_EQ(out["objects"][0], input["objects"][0]);
  // Shapes are untouched.
  for (size_t k = 0; k < input["objects"].size(); ++k) EXPECT_EQ(out["objects"][k]["shape"], input["objects"][k]["shape"]);

  // The refined scene is valid and free of inter-penetrations.
  { std::ofstream(path("refined.json")) << r.out; }
  const Result check = run("validate refined.json");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_TRUE(check.outJson()["overlaps"].empty()) << check.out;
}

TEST_F(Cli, RefineMethodsAndOut) {
  for (const std::string method : {"astar", "dls", "slp"}) {
    SCOPED_TRACE(method);
    const Result r = run("refine " + quote(data("overlap.json")) + " --method " + method + " --out refined.json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    const json out = readJsonFile(path("refined.json").string());
    EXPECT_EQ(out["refinement"]["method"], method);
    EXPECT_EQ(out["refinement"]["success"], true);
    EXPECT_GE(out["refinement"]["total_translation"].get<double>(), 0.1 - 1e-7);
    const Result check = run("validate refined.json");
    ASSERT_EQ(check.status, 0) << check.err;
    EXPECT_TRUE(check.outJson()["overlaps"].empty()) << check.out;
  }
}

// ---------------------------------------------------------------- perturb

TEST_F(Cli, PerturbIsReproducibleBySeedAndLeavesStaticObjectsAlone) {
  const std::string scene = quote(data("overlap.json"));
  const Result a = run("perturb " + scene + " --seed 5 --sigma-t 0.01 --sigma-r 1");
  const Result b = run("perturb " + scene + " --seed 5 --sigma-t 0.01 --sigma-r 1");
  const Result c = run("perturb " + scene + " --seed 6 --sigma-t 0.01 --sigma-r 1");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(a.out, b.out);  // byte for byte
  EXPECT_NE(a.out, c.out);
  // --out writes the same bytes as stdout.
  ASSERT_EQ(run("perturb " + scene + " --seed 5 --sigma-t 0.01 --sigma-r 1 --out noisy.json").status, 0);
  EXPECT_EQ(slurp(path("noisy.json")), a.out);

  const json input = readJsonFile(data("overlap.json"));
  for (const Result* r : {&a, &c}) {
    const json out = r->outJson();
    ASSERT_EQ(out["objects"].size(), input["objects"].size());
    EXPECT_EQ(out["note"], input["note"]);
    EXPECT_EQ(out["objects"][0], input["objects"][0]);  // the static floor, as written
    for (size_t k = 1; k < input["objects"].size(); ++k) {
      SCOPED_TRACE(input["objects"][k]["id"].get<std::string>());
      EXPECT_EQ(out["objects"][k]["id"], input["objects"][k]["id"]);
      EXPECT_EQ(out["objects"][k]["shape"], input["objects"][k]["shape"]);
      const std::vector<double> p = position(out["objects"][k]), p0 = position(input["objects"][k]);
      EXPECT_GT(distance(p, p0), 0.0);
      for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(p[i] - p0[i]), 6 * 0.01);  // within 6 sigma
      const std::vector<double> q = out["objects"][k]["pose"]["orientation"];
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-9);
      // Small angles: the rotation stays within a few degrees of identity.
      EXPECT_GT(std::abs(q[3]), std::cos(0.5 * 6 * std::sqrt(3.0) * std::numbers::pi / 180.0));
    }
    EXPECT_EQ(out["objects"][2]["label"], input["objects"][2]["label"]);
    EXPECT_EQ(out["objects"][2]["pose"]["frame_id"], "map");
  }
}

// ---------------------------------------------------------------- compare

TEST_F(Cli, CompareMatchesTheHandComputation) {
  // Thesis eqs. 4.3-4.5 over the movable objects, matched by id:
  //   IPE = |(0.3, 0.4, 0)| + |(0, 0.6, 0.8)| = 0.5 + 1.0 = 1.5
  //   RPE = |(0.06, 0.08, 0)| + |(0, 0, 0.2)| = 0.1 + 0.2 = 0.3
  //   PER = (1.5 - 0.3) / 1.5 * 100 = 80
  // The noisy scene is y-up; the static floor, moved in both, does not count.
  const Result r = run("compare " + quote(data("compare_refined.json")) + " " + quote(data("compare_truth.json")) +
                    " --initial " + quote(data("compare_noisy_yup.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json e = r.outJson();
  EXPECT_NEAR(e["ipe"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(e["rpe"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(e["per"].get<double>(), 80.0, 1e-9);

  // Against itself: no error, and nothing to reduce.
  const std::string truth = quote(data("compare_truth.json"));
  const Result same = run("compare " + truth + " " + truth + " --initial " + truth);
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(same.outJson()["ipe"].get<double>(), 0.0);
  EXPECT_EQ(same.outJson()["rpe"].get<double>(), 0.0);
}

TEST_F(Cli, CompareRejectsAnObjectMissingFromTheRefinedScene) {
  const Result r = run("compare " + quote(data("compare_refined_missing.json")) + " " +
                    quote(data("compare_truth.json")) + " --initial " + quote(data("compare_truth.json")) +
                    " --out X.json");
  expectOneLineNaming(r, "compare_refined_missing.json", {"", "B", "id"});
  EXPECT_TRUE(files().empty());
}

}  // namespace
