// Removal ground truth by simulation on piles with known answers: the chain of
// a stack, the two pillars of a bridge; and world reuse and threads that do not
// change a single bit of the answer.
#include <unpile/simulation/oracle.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

#include <string>
#include <vector>

namespace unpile {
namespace {

SceneObject oracleBox(const std::string& id, const Vec3& size, const Vec3& centre, bool is_static = false) {
  SceneObject o = test::box(id, size, centre, is_static);
  o.mass_min = 5.0;
  o.mass_max = 15.0;  // the oracle uses the mean, 10 kg
  o.friction = 0.6;
  return o;
}

std::vector<std::string> movedBy(const Scene& scene, const OracleResult& r, const std::string& removed) {
  for (const RemovalOutcome& o : r.removals)
    if (scene.objects[o.removed].id == removed) {
      std::vector<std::string> ids;
      for (int i : o.moved) ids.push_back(scene.objects[i].id);
      return ids;
    }
  ADD_FAILURE() << "no removal of " << removed;
  return {};
}

using Ids = std::vector<std::string>;

Scene stack() {
  Scene s;
  s.objects = {oracleBox("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), oracleBox("A", {0.5, 0.5, 0.4}, {0, 0, 0.2}),
               oracleBox("B", {0.45, 0.45, 0.4}, {0.02, 0, 0.6}), oracleBox("C", {0.4, 0.4, 0.4}, {0.04, 0, 1.0})};
  return s;
}

Scene bridge() {
  Scene s;
  s.objects = {oracleBox("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), oracleBox("P1", {0.3, 0.3, 0.6}, {-0.5, 0, 0.3}),
               oracleBox("P2", {0.3, 0.3, 0.6}, {0.5, 0, 0.3}), oracleBox("plank", {1.5, 0.4, 0.1}, {0, 0, 0.65})};
  return s;
}

TEST(Oracle, StackIsAChain) {
  const Scene s = stack();
  const OracleResult r = runOracle(s);
  ASSERT_EQ(r.removals.size(), 3u);
  EXPECT_EQ(movedBy(s, r, "A"), (Ids{"B", "C"}));
  EXPECT_EQ(movedBy(s, r, "B"), (Ids{"C"}));
  EXPECT_EQ(movedBy(s, r, "C"), Ids{});
  EXPECT_TRUE(r.control_moved.empty());
  EXPECT_LT(r.control_max_translation, 0.002);
}

TEST(Oracle, BridgeNeedsBothPillars) {
  const Scene s = bridge();
  const OracleResult r = runOracle(s);
  EXPECT_EQ(movedBy(s, r, "P1"), Ids{"plank"});
  EXPECT_EQ(movedBy(s, r, "P2"), Ids{"plank"});
  EXPECT_EQ(movedBy(s, r, "plank"), Ids{});
}

TEST(Oracle, EarlyExitOnlyShortensQuietRuns) {
  const Scene s = stack();
  const OracleResult r = runOracle(s);
  for (const RemovalOutcome& o : r.removals) {
    if (s.objects[o.removed].id == "C") {
      EXPECT_LT(o.simulated_time, 1.0);  // nothing moves: stops early
    } else {
      EXPECT_GT(o.simulated_time, 0.5);  // falls take their time
    }
  }
  OracleOptions full;
  full.early_exit = false;
  const OracleResult f = runOracle(s, full);
  for (const RemovalOutcome& o : f.removals) EXPECT_NEAR(o.simulated_time, 2.0, 1e-9);
  for (size_t k = 0; k < r.removals.size(); ++k) EXPECT_EQ(r.removals[k].moved, f.removals[k].moved);
}

TEST(Oracle, ReusedWorldsAndThreadsGiveTheSameBits) {
  Scene s = bridge();
  s.objects.push_back(oracleBox("top", {0.3, 0.3, 0.3}, {0.3, 0.05, 0.85}));
  s.objects.push_back(oracleBox("side", {0.3, 0.3, 0.5}, {1.2, 0.2, 0.25}));
  OracleOptions reuse;
  reuse.threads = 1;
  OracleOptions rebuild = reuse;
  rebuild.reuse_world = false;
  OracleOptions parallel = reuse;
  parallel.threads = 2;
  const OracleResult a = runOracle(s, reuse), b = runOracle(s, rebuild), c = runOracle(s, parallel);
  ASSERT_EQ(a.removals.size(), b.removals.size());
  ASSERT_EQ(a.removals.size(), c.removals.size());
  for (size_t k = 0; k < a.removals.size(); ++k) {
    EXPECT_EQ(a.removals[k].moved, b.removals[k].moved);
    EXPECT_EQ(a.removals[k].moved, c.removals[k].moved);
    for (size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_TRUE(a.removals[k].final_poses[i].matrix() == b.removals[k].final_poses[i].matrix());
      EXPECT_TRUE(a.removals[k].final_poses[i].matrix() == c.removals[k].final_poses[i].matrix());
    }
  }
}

TEST(Oracle, ThresholdsAndJson) {
  const Scene s = stack();
  OracleOptions loose;
  loose.translation_threshold = 5.0;
  loose.rotation_threshold_deg = 179.0;
  const OracleResult r = runOracle(s, loose);
  for (const RemovalOutcome& o : r.removals) EXPECT_TRUE(o.moved.empty());
  const nlohmann::json j = oracleJson(s, runOracle(s), OracleOptions{});
  ASSERT_EQ(j["removals"].size(), 3u);
  EXPECT_EQ(j["removals"][0]["removed"], "A");
  EXPECT_EQ(j["removals"][0]["moved"], nlohmann::json({"B", "C"}));
  EXPECT_EQ(j["oracle"]["translation_threshold"], 0.02);
  OracleOptions zero;
  zero.duration = 0.0;
  EXPECT_THROW(runOracle(s, zero), std::invalid_argument);
}

// A majority of three runs, two from poses perturbed by 0.1 mm and rad: clear
// outcomes stay as they are, the same on every call; nonsense is refused.
TEST(Oracle, MajorityOfPerturbedRunsKeepsClearOutcomes) {
  const Scene s = stack();
  OracleOptions three;
  three.runs = 3;
  three.threads = 1;
  const OracleResult a = runOracle(s, three), b = runOracle(s, three);
  EXPECT_EQ(movedBy(s, a, "A"), (Ids{"B", "C"}));
  EXPECT_EQ(movedBy(s, a, "B"), (Ids{"C"}));
  EXPECT_EQ(movedBy(s, a, "C"), Ids{});
  for (size_t k = 0; k < a.removals.size(); ++k) EXPECT_EQ(a.removals[k].translation, b.removals[k].translation);
  OracleOptions none;
  none.runs = 0;
  EXPECT_THROW(runOracle(s, none), std::invalid_argument);
  EXPECT_THROW(oracleFromJson(s, oracleJson(s, a, three), OracleOptions{}), std::invalid_argument);
}

// A report read back gives what the simulation gave: moved sets, deviations of
// the displaced objects, the control run; other thresholds are refused.
TEST(Oracle, ReportReadsBack) {
  const Scene s = stack();
  const OracleResult r = runOracle(s);
  const OracleResult back = oracleFromJson(s, oracleJson(s, r, OracleOptions{}), OracleOptions{});
  ASSERT_EQ(back.removals.size(), r.removals.size());
  for (size_t k = 0; k < r.removals.size(); ++k) {
    EXPECT_EQ(back.removals[k].removed, r.removals[k].removed);
    EXPECT_EQ(back.removals[k].moved, r.removals[k].moved);
    EXPECT_EQ(back.removals[k].max_translation, r.removals[k].max_translation);
    for (int x : r.removals[k].moved) EXPECT_EQ(back.removals[k].translation[x], r.removals[k].translation[x]);
  }
  EXPECT_EQ(back.control_moved, r.control_moved);
  OracleOptions other;
  other.translation_threshold = 0.05;
  EXPECT_THROW(oracleFromJson(s, oracleJson(s, r, OracleOptions{}), other), std::invalid_argument);
  EXPECT_THROW(oracleFromJson(s, nlohmann::json::object(), OracleOptions{}), std::invalid_argument);
}

// Removals and the control run name their objects by id: one run, the majority
// of three, and a report read back.
TEST(Oracle, NamesItsObjectsById) {
  Scene s = stack();
  s.objects.push_back(oracleBox("F", {0.3, 0.3, 0.3}, {1.5, 0, 1.0}));  // in the air: it moves in the control run
  OracleOptions three;
  three.runs = 3;
  const OracleResult one = runOracle(s);
  for (const OracleResult& r : {one, runOracle(s, three), oracleFromJson(s, oracleJson(s, one, {}), {})}) {
    ASSERT_EQ(r.removals.size(), 4u);
    size_t moved = 0;
    for (const RemovalOutcome& o : r.removals) {
      test::expectId(s, o.removed, o.removed_id);
      test::expectIds(s, o.moved, o.moved_ids);
      moved += o.moved.size();
    }
    EXPECT_EQ(moved, 3u);  // A: B and C; B: C
    test::expectIds(s, r.control_moved, r.control_moved_ids);
    EXPECT_EQ(r.control_moved_ids, Ids{"F"});
  }
}

}  // namespace
}  // namespace unpile
