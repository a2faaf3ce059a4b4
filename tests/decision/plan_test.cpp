// Whole unloading plans: repeatedly remove the safest object, with a second arm
// holding one object when nothing else is free (thesis §5.2.3, the dead-lock of
// Figure 5.4 a-b "grasp and hold B with one end-effector and remove A").
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace unpile {
namespace {

using Ids = std::vector<std::string>;

Ids order(const Scene& scene, const Plan& plan) {
  Ids s;
  for (const PlanStep& step : plan.steps) s.push_back(scene.objects[step.object].id);
  return s;
}

std::string describe(const Scene& scene, const Plan& plan) {
  std::string s;
  for (const PlanStep& step : plan.steps) {
    s += scene.objects[step.object].id + "(cost " + std::to_string(step.cost);
    if (step.hold) s += ", hold " + scene.objects[*step.hold].id;
    if (!step.moved.empty()) s += ", moves " + std::to_string(step.moved.size());
    s += ") ";
  }
  return s + (plan.complete ? "complete" : "stopped: " + plan.note);
}

// Replays the plan and checks every step physically, independently of the
// planner's bookkeeping: in the scene as it is before the step, removing the
// step's object (with the step's held object kept in place, if any) must move
// nothing else. Returns one line per unsafe step.
std::vector<std::string> unsafeSteps(const Scene& scene, const Plan& plan) {
  std::vector<std::string> problems;
  std::vector<char> removed(scene.objects.size(), 0);
  for (const PlanStep& step : plan.steps) {
    Scene rest;
    std::vector<int> original, local(scene.objects.size(), -1);
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
      if (!removed[i]) {
        local[i] = static_cast<int>(rest.objects.size());
        original.push_back(i);
        rest.objects.push_back(scene.objects[i]);
      }
    const std::vector<Contact> contacts = findContacts(rest);
    const EquilibriumSolver solver(rest, contacts);
    std::vector<int> held;
    if (step.hold) held.push_back(local[*step.hold]);
    const std::vector<int> falling = fallingAfterRemoval(solver, rest, {local[step.object]}, held);
    if (!falling.empty()) {
      std::string line = "removing " + scene.objects[step.object].id + " moves";
      for (int f : falling) line += " " + rest.objects[f].id;
      problems.push_back(line);
    }
    removed[step.object] = 1;
  }
  return problems;
}

// Structural sanity of any plan: each object at most once, never a static one,
// complete means every movable object was removed, a stop says why.
void expectWellFormed(const Scene& scene, const Plan& plan) {
  std::set<int> seen;
  for (const PlanStep& step : plan.steps) {
    ASSERT_GE(step.object, 0);
    ASSERT_LT(step.object, static_cast<int>(scene.objects.size()));
    EXPECT_FALSE(scene.objects[step.object].is_static) << scene.objects[step.object].id;
    EXPECT_TRUE(seen.insert(step.object).second) << "removed twice: " << scene.objects[step.object].id;
    EXPECT_GE(step.cost, 0);
    if (step.hold) {
      EXPECT_NE(*step.hold, step.object);
      EXPECT_FALSE(scene.objects[*step.hold].is_static);
      EXPECT_FALSE(seen.count(*step.hold)) << "holds a removed object";
    }
  }
  EXPECT_LE(static_cast<int>(plan.steps.size()), scene.movableCount());
  EXPECT_EQ(plan.complete, plan.outcome == PlanOutcome::kComplete);
  if (plan.complete) {
    EXPECT_EQ(static_cast<int>(seen.size()), scene.movableCount());
    EXPECT_TRUE(plan.note.empty()) << plan.note;
  } else if (plan.outcome == PlanOutcome::kNoSafeRemoval) {
    EXPECT_FALSE(plan.note.empty());
    ASSERT_FALSE(plan.steps.empty());
    EXPECT_FALSE(plan.steps.back().moved.empty());
  } else {  // what is left cannot stand: the plan stops before a step it cannot vouch for
    EXPECT_NE(plan.note.find("cannot stand"), std::string::npos) << plan.note;
  }
}

void expectSame(const Plan& x, const Plan& y) {
  ASSERT_EQ(x.steps.size(), y.steps.size());
  for (size_t k = 0; k < x.steps.size(); ++k) {
    EXPECT_EQ(x.steps[k].object, y.steps[k].object);
    EXPECT_EQ(x.steps[k].cost, y.steps[k].cost);
    EXPECT_EQ(x.steps[k].hold, y.steps[k].hold);
    EXPECT_EQ(x.steps[k].moved, y.steps[k].moved);
  }
  EXPECT_EQ(x.complete, y.complete);
  EXPECT_EQ(x.note, y.note);
}

// Stack: top to bottom, every step free.
TEST(Plan, StackIsUnloadedTopToBottom) {
  const SceneDocument doc = readScene(test::analysisDataPath("stack3.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_TRUE(plan.complete);
  EXPECT_EQ(order(doc.scene, plan), (Ids{"C", "B", "A"}));
  for (const PlanStep& step : plan.steps) {
    EXPECT_EQ(step.cost, 0);
    EXPECT_FALSE(step.hold);
    EXPECT_TRUE(step.moved.empty());
  }
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty());
}

// Figure 2.5: the lower slab B first, though A is on top.
TEST(Plan, LeaningSlabGoesBeforeTheTallBox) {
  const SceneDocument doc = readScene(test::analysisDataPath("lean_on_taller.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_EQ(order(doc.scene, plan), (Ids{"B", "A"})) << describe(doc.scene, plan);
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty());
}

// The tent: both slabs cost 1, so the first step removes one while the second
// arm holds the other (naming it), and the held one goes next at cost 0.
TEST(Plan, TentNeedsAHoldStep) {
  const SceneDocument doc = readScene(test::analysisDataPath("tent.json"));
  const int P = *doc.scene.find("P"), Q = *doc.scene.find("Q");
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_TRUE(plan.complete) << describe(doc.scene, plan);
  ASSERT_EQ(plan.steps.size(), 2u) << describe(doc.scene, plan);
  const PlanStep& first = plan.steps[0];
  EXPECT_EQ(first.cost, 1);
  ASSERT_TRUE(first.hold.has_value());
  EXPECT_EQ(*first.hold, first.object == P ? Q : P);
  EXPECT_TRUE(first.moved.empty());
  EXPECT_EQ(plan.steps[1].object, *first.hold);
  EXPECT_EQ(plan.steps[1].cost, 0);
  EXPECT_FALSE(plan.steps[1].hold);
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty());
}

// The counterweight lever (weight and plank support each other): a hold step.
TEST(Plan, LeverNeedsAHoldStep) {
  const SceneDocument doc = readScene(test::analysisDataPath("lever.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_TRUE(plan.complete) << describe(doc.scene, plan);
  ASSERT_EQ(plan.steps.size(), 2u);
  ASSERT_TRUE(plan.steps[0].hold.has_value());
  EXPECT_EQ(*plan.steps[0].hold, plan.steps[1].object);
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty()) << describe(doc.scene, plan);
}

// Bridge: plank 0, left 1, middle 0, right 0: the plank first (highest of the
// cost-0 ones), then the other safe ones of that analysis, each still safe
// (checked by one cascade): middle and right, equally high, in scene order;
// then left.
TEST(Plan, BridgePlankFirst) {
  const SceneDocument doc = readScene(test::analysisDataPath("bridge_three_pillars.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_EQ(order(doc.scene, plan), (Ids{"plank", "middle", "right", "left"}));
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty());
}

// Groove: C3 (the only free one), then C1 and C2 (equal height, scene order).
TEST(Plan, GrooveTopCylinderFirst) {
  const SceneDocument doc = readScene(test::analysisDataPath("groove.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_EQ(order(doc.scene, plan), (Ids{"C3", "C1", "C2"}));
}

// staircase_prop.json: costs A 2, B 1, C 0, D 2 -> C. Then B stands on A and D
// and is free (cost 0), D is free (B's COM is over A), A is not (B would rest
// on D alone): B (higher than D). Then D, the other safe one of that analysis,
// still safe once B is gone; then A.
TEST(Plan, StaircaseWithPropAvoidsTheJointFailure) {
  const SceneDocument doc = readScene(test::analysisDataPath("staircase_prop.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_EQ(order(doc.scene, plan), (Ids{"C", "B", "D", "A"})) << describe(doc.scene, plan);
  EXPECT_TRUE(unsafeSteps(doc.scene, plan).empty()) << describe(doc.scene, plan);
}

// double_lever.json: plank (1 kg) with two 2 kg counterweights, all supporting
// each other (costs 2, 2, 2). A safe two-arm sequence exists (hold the plank,
// take w1, take w2, take the plank), so the plan must never drop anything: a
// step that takes the held object must not leave the remaining weight on a
// plank that then tips.
TEST(Plan, DoubleLeverPlanMovesNothing) {
  const SceneDocument doc = readScene(test::analysisDataPath("double_lever.json"));
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  const std::vector<std::string> problems = unsafeSteps(doc.scene, plan);
  EXPECT_TRUE(problems.empty()) << describe(doc.scene, plan) << "; " << (problems.empty() ? "" : problems.front());
  if (plan.complete) {
    for (const PlanStep& step : plan.steps) EXPECT_TRUE(step.cost == 0 || step.hold) << describe(doc.scene, plan);
  }
}

// Every scene of the suite: the plan ends, is well formed, and is the same on
// every run and with one thread.
TEST(Plan, TerminatesAndIsDeterministicOnEveryTestScene) {
  int scenes = 0;
  for (const auto& file : std::filesystem::directory_iterator(std::string(UNPILE_TEST_DATA) + "/analysis")) {
    if (file.path().extension() != ".json") continue;
    ++scenes;
    SCOPED_TRACE(file.path().filename().string());
    const SceneDocument doc = readScene(file.path().string());
    const Plan plan = planUnloading(doc.scene);
    expectWellFormed(doc.scene, plan);
    expectSame(plan, planUnloading(doc.scene));
    AnalysisOptions one_thread;
    one_thread.support.threads = 1;
    expectSame(plan, planUnloading(doc.scene, one_thread));
  }
  EXPECT_GE(scenes, 10);
}

// Physics-settled piles (tests/data/settled): the plan, whose steps move the
// solver's reference on by a region around each object taken, is the plan of the
// plain statics (every joint check one LP, no reference), step by step.
TEST(Plan, SettledPilesGiveThePlanOfThePlainStatics) {
  for (const char* name : {"box50.json", "mix50.json"}) {
    SCOPED_TRACE(name);
    const Scene scene = readScene(std::string(UNPILE_TEST_DATA) + "/settled/" + name).scene;
    AnalysisOptions plain;
    plain.support.statics.regional_certificates = false;
    const Plan plan = planUnloading(scene);
    expectWellFormed(scene, plan);
    EXPECT_GE(plan.steps.size(), 10u);
    expectSame(plan, planUnloading(scene, plain));
  }
}

// A scene that cannot stand as given: every object is touching the ones that
// cannot, so none is called safe, and the plan stops at once and says why.
TEST(Plan, StopsOnSceneNotAtRest) {
  const SceneDocument doc = readScene(test::analysisDataPath("staircase.json"));
  const SceneAnalysis analysis = analyzeScene(doc.scene);
  ASSERT_FALSE(analysis.support.equilibrium);
  EXPECT_TRUE(analysis.decision.safest.empty());
  for (const ObjectDecision& o : analysis.decision.objects) {
    EXPECT_FALSE(o.determined) << doc.scene.objects[o.object].id;
    EXPECT_FALSE(o.safe()) << doc.scene.objects[o.object].id;
  }
  const Plan plan = planUnloading(doc.scene);
  expectWellFormed(doc.scene, plan);
  EXPECT_EQ(plan.outcome, PlanOutcome::kCannotStand);
  EXPECT_FALSE(plan.complete);
  EXPECT_TRUE(plan.steps.empty());
}

// An empty pile: nothing to do, complete.
TEST(Plan, EmptySceneIsComplete) {
  const SceneDocument doc = parseScene(nlohmann::json::parse(R"({"objects": [
      {"id": "floor", "static": true, "shape": {"type": "box", "size": [4, 4, 0.1]}, "pose": {"position": [0, 0, -0.05]}}]})"),
                                       "empty");
  const Plan plan = planUnloading(doc.scene);
  EXPECT_TRUE(plan.complete);
  EXPECT_TRUE(plan.steps.empty());
}

// Steps name their objects by id: the one removed, the one held, those expected to move.
TEST(Plan, StepsNameTheirObjectsById) {
  size_t steps = 0, holds = 0;
  for (const SceneDocument& doc : test::analysisScenes())
    for (const PlanStep& step : planUnloading(doc.scene).steps) {
      test::expectId(doc.scene, step.object, step.id);
      ASSERT_EQ(step.hold.has_value(), step.hold_id.has_value());
      if (step.hold) {
        test::expectId(doc.scene, *step.hold, *step.hold_id);
        ++holds;
      }
      test::expectIds(doc.scene, step.moved, step.moved_ids);
      ++steps;
    }
  EXPECT_GT(steps, 20u);
  EXPECT_GT(holds, 0u);
}

}  // namespace
}  // namespace unpile
