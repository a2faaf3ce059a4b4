// analyze, plan, run and agree as the README runs them, on the bundled examples: an
// object is called safe only when the analysis could show it, a pile that cannot
// stand as given says so (exit 0: a physical outcome), and a detected pile is
// settled by refine as run settles it.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <set>
#include <string>

namespace {

using nlohmann::json;
using unpile::test::Cli;
using unpile::test::examplePath;
using unpile::test::quote;
using unpile::test::Result;

// The consistency every analysis report must have, whatever the pile.
void expectNoSafeWithoutGrounds(const json& analysis) {
  const std::set<std::string> undetermined(analysis["undetermined"].begin(), analysis["undetermined"].end());
  for (const json& o : analysis["objects"]) {
    const std::string id = o["id"];
    EXPECT_EQ(o["determined"].get<bool>(), !undetermined.count(id)) << id;
    if (o["safe"].get<bool>()) {
      EXPECT_TRUE(o["determined"].get<bool>()) << id;
      EXPECT_TRUE(o["supports"].empty()) << id;
    }
    if (!o["determined"].get<bool>()) EXPECT_TRUE(o.contains("undetermined_because")) << id;
  }
  for (const json& id : analysis["safest"]) EXPECT_FALSE(undetermined.count(id.get<std::string>())) << id;
  for (const json& id : analysis["unstable"]) EXPECT_TRUE(undetermined.count(id.get<std::string>())) << id;
  EXPECT_EQ(analysis["equilibrium"].get<bool>(), analysis["unstable"].empty());
}

// The noisy pile (rotations of 5 degrees kept by the refinement) cannot stand
// as given: no object is called safe, the plan stops at once and says why,
// and every command still exits 0.
TEST_F(Cli, PileThatCannotStandHasNoSafeObjectAndNoPlan) {
  ASSERT_EQ(run("refine " + quote(examplePath("boxes20_noisy.json")) + " --out refined.json").status, 0);
  const Result a = run("analyze refined.json");
  ASSERT_EQ(a.status, 0) << a.err;
  const json analysis = a.outJson();
  expectNoSafeWithoutGrounds(analysis);
  EXPECT_FALSE(analysis["equilibrium"].get<bool>());
  EXPECT_TRUE(analysis["safest"].empty());
  for (const json& o : analysis["objects"]) EXPECT_FALSE(o["safe"].get<bool>()) << o["id"];

  const Result p = run("plan refined.json");
  ASSERT_EQ(p.status, 0) << p.err;
  const json plan = p.outJson();
  EXPECT_FALSE(plan["complete"].get<bool>());
  EXPECT_EQ(plan["outcome"], "cannot_stand");
  EXPECT_NE(plan["note"].get<std::string>().find("cannot stand"), std::string::npos);

  const Result r = run("run " + quote(examplePath("boxes20_noisy.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("none can be shown safe"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot stand"), std::string::npos) << r.out;
}

// The README's path: refine (which settles by default, as run does), then
// analyze, on the detected pile: it stands, and its safest objects are safe.
TEST_F(Cli, RefinedDetectedPileStandsAndItsSafestAreSafe) {
  ASSERT_EQ(run("refine " + quote(examplePath("boxes20_detected.json")) + " --out refined.json").status, 0);
  const Result a = run("analyze refined.json");
  ASSERT_EQ(a.status, 0) << a.err;
  const json analysis = a.outJson();
  expectNoSafeWithoutGrounds(analysis);
  EXPECT_TRUE(analysis["equilibrium"].get<bool>());
  ASSERT_FALSE(analysis["safest"].empty());
  const Result p = run("plan refined.json");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(p.outJson()["outcome"], "complete");
}

// Without settling, the detections float: the report says which, and why.
TEST_F(Cli, UnsettledDetectedPileNamesTheFloatingObjects) {
  ASSERT_EQ(run("refine " + quote(examplePath("boxes20_detected.json")) + " --no-settle --out refined.json").status, 0);
  const Result a = run("analyze refined.json");
  ASSERT_EQ(a.status, 0) << a.err;
  const json analysis = a.outJson();
  expectNoSafeWithoutGrounds(analysis);
  ASSERT_FALSE(analysis["equilibrium"].get<bool>());
  int floating = 0;
  for (const json& o : analysis["objects"])
    if (o.value("undetermined_because", "").find("floating") != std::string::npos) ++floating;
  EXPECT_GT(floating, 0);
}

// The truth pile: the model that answered is named, and --friction-model
// thesis keeps the thesis' model whatever happens.
TEST_F(Cli, ReportNamesTheFrictionModel) {
  const Result a = run("analyze " + quote(examplePath("boxes20_truth.json")));
  ASSERT_EQ(a.status, 0) << a.err;
  const json analysis = a.outJson();
  expectNoSafeWithoutGrounds(analysis);
  EXPECT_TRUE(analysis["equilibrium"].get<bool>());
  EXPECT_TRUE(analysis["friction_model"] == "thesis" || analysis["friction_model"] == "side_friction");
  EXPECT_EQ(analysis["friction_model_automatic"].get<bool>(), analysis["friction_model"] == "side_friction");
  const Result strict = run("analyze " + quote(examplePath("boxes20_truth.json")) + " --friction-model thesis");
  ASSERT_EQ(strict.status, 0) << strict.err;
  EXPECT_EQ(strict.outJson()["friction_model"], "thesis");
  EXPECT_FALSE(strict.outJson()["friction_model_automatic"].get<bool>());
  EXPECT_EQ(run("analyze " + quote(examplePath("boxes20_truth.json")) + " --friction-model maybe").status, 2);
}

// agree --oracle-dir: the first run simulates and stores the oracle report,
// the second reads it and judges the same; a report made with other
// thresholds is refused (exit 2, one line naming it, nothing written).
TEST_F(Cli, AgreeStoresAndReusesOracleReports) {
  const std::string stack = quote(std::string(UNPILE_TEST_DATA) + "/analysis/stack3.json");
  const Result first = run("agree " + stack + " --oracle-dir oracles --out first.json");
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_TRUE(std::filesystem::exists(path("oracles/stack3.oracle.json")));
  const Result second = run("agree " + stack + " --oracle-dir oracles --out second.json");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(unpile::test::slurp(path("first.json")), unpile::test::slurp(path("second.json")));
  const Result other = run("agree " + stack + " --oracle-dir oracles --translation-threshold 0.05 --out third.json");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("stack3.oracle.json"), std::string::npos) << other.err;
  EXPECT_FALSE(std::filesystem::exists(path("third.json")));
}

}  // namespace
