// ACT relations (Proposition 5.1) and the static-equilibrium LP (eqs. 5.2-5.5):
// friction pyramids, side contacts, and masses coupled across bodies.
// Every expected answer is derived by hand in the comment above its test.
#include <unpile/io/scene_io.hpp>
#include <unpile/statics/equilibrium.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace unpile {
namespace {

using std::numbers::pi;

using nlohmann::json;

using test::boxJson;
using test::entry;
using test::floorJson;
using test::quatJson;

int idx(const SceneDocument& doc, const std::string& id) {
  const auto i = doc.scene.find(id);
  if (!i) throw std::runtime_error("no object " + id);
  return *i;
}

std::set<std::pair<std::string, std::string>> actIds(const SceneDocument& doc, const std::vector<Act>& acts) {
  std::set<std::pair<std::string, std::string>> s;
  for (const Act& a : acts) s.insert({doc.scene.objects[a.actor].id, doc.scene.objects[a.reactor].id});
  return s;
}

// Can the named bodies stand together, every other body held, nothing removed?
bool canStand(const SceneDocument& doc, const std::vector<std::string>& ids, const StaticsOptions& options = {},
              const std::vector<std::string>& removed_ids = {}) {
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const EquilibriumSolver solver(doc.scene, contacts, options);
  std::vector<int> free;
  for (const std::string& id : ids) free.push_back(idx(doc, id));
  std::sort(free.begin(), free.end());
  std::vector<char> removed(doc.scene.objects.size(), 0);
  for (const std::string& id : removed_ids) removed[idx(doc, id)] = 1;
  return solver.canStand(free, removed);
}

// ------------------------------------------------------------------ ACT

// Stack of three: each box acts on the one below, A on the floor.
TEST(Act, StackActsDownwards) {
  const SceneDocument doc = readScene(test::analysisDataPath("stack3.json"));
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const std::set<std::pair<std::string, std::string>> want = {{"A", "floor"}, {"B", "A"}, {"C", "B"}};
  EXPECT_EQ(actIds(doc, actRelations(contacts)), want);
}

// The leaning slab B touches the tall box A across A's vertical face: no ACT
// between them (Proposition 5.1 needs a non-vertical plane); both act on the floor.
TEST(Act, VerticalPlaneGivesNoAct) {
  const SceneDocument doc = readScene(test::analysisDataPath("lean_on_taller.json"));
  const std::vector<Contact> contacts = findContacts(doc.scene);
  int side = 0;
  for (const Contact& c : contacts)
    if (doc.scene.objects[c.b].id != "floor") {
      ++side;
      EXPECT_NEAR(c.normal.z(), 0.0, 1e-9);
      EXPECT_NEAR(std::abs(c.normal.x()), 1.0, 1e-9);
      EXPECT_EQ(c.type, ContactType::kEdgeFace);
      ASSERT_EQ(c.points.size(), 2u);
      EXPECT_NEAR((c.points[0] - c.points[1]).norm(), 0.4, 1e-9) << "B's whole top edge";
    }
  EXPECT_EQ(side, 1);
  const std::set<std::pair<std::string, std::string>> want = {{"A", "floor"}, {"B", "floor"}};
  EXPECT_EQ(actIds(doc, actRelations(contacts)), want);
}

// In the bridge the plank acts on all three pillars (it lies on their tops).
TEST(Act, PlankActsOnEveryPillar) {
  const SceneDocument doc = readScene(test::analysisDataPath("bridge_three_pillars.json"));
  const auto acts = actIds(doc, actRelations(findContacts(doc.scene)));
  for (const char* pillar : {"left", "middle", "right"}) {
    EXPECT_TRUE(acts.count({"plank", pillar})) << pillar;
    EXPECT_TRUE(acts.count({pillar, "floor"})) << pillar;
    EXPECT_FALSE(acts.count({pillar, "plank"})) << pillar;
  }
}

// A plane tilted 0.5 deg counts as vertical under the default 1 deg tolerance,
// one tilted 2 deg does not (its upper side is the box resting on the wedge).
TEST(Act, NearVerticalToleranceIsHonoured) {
  Contact c;
  c.a = 1;
  c.b = 0;
  const double tilt = 0.5 * pi / 180;
  c.normal = Vec3(std::cos(tilt), 0, std::sin(tilt));
  EXPECT_TRUE(actRelations({c}).empty());
  const double steeper = 2 * pi / 180;
  c.normal = Vec3(std::cos(steeper), 0, std::sin(steeper));
  ASSERT_EQ(actRelations({c}).size(), 1u);
  EXPECT_EQ(actRelations({c})[0].actor, 1) << "the normal from b to a points up: a is on top";
  c.normal = Vec3(std::cos(steeper), 0, -std::sin(steeper));
  ASSERT_EQ(actRelations({c}).size(), 1u);
  EXPECT_EQ(actRelations({c})[0].actor, 0);
}

// ------------------------------------------------------------ single bodies

// A box on the floor stands; with the floor gone it has nothing.
TEST(Equilibrium, BoxOnFloorStands) {
  const SceneDocument doc = parseScene(json{{"objects", {floorJson(), boxJson("box", {0.4, 0.4, 0.2}, {0, 0, 0.1})}}}, "t");
  EXPECT_TRUE(canStand(doc, {"box"}));
  EXPECT_FALSE(canStand(doc, {"box"}, {}, {"floor"}));
}

// Frictionless flat contact still stands: the weight needs only normal forces.
TEST(Equilibrium, FrictionlessFlatContactStands) {
  json s = {{"defaults", {{"friction", 0.0}}}, {"objects", {floorJson(), boxJson("box", {0.4, 0.4, 0.2}, {0, 0, 0.1})}}};
  EXPECT_TRUE(canStand(parseScene(s, "t"), {"box"}));
}

// Static ramp (2 x 1 x 0.2) pitched by theta and yawed by psi, a 0.2 cube on it.
// Along the slope the block needs a friction ratio of tan(theta). The inscribed
// 8-edge pyramid offers at least mu cos(pi/8) = 0.924 mu in every direction and
// at most mu, so: stands whenever mu cos(pi/8) > tan(theta), slides whenever
// mu < tan(theta), whatever the yaw. A cube cannot tip here (tan theta < 1).
SceneDocument incline(double theta, double psi, double mu_block, double mu_ramp, const Vec3& block = {0.2, 0.2, 0.2}) {
  const Quat q(Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()));
  json ramp = boxJson("ramp", {2, 1, 0.2}, {0, 0, 0}, q);
  ramp["static"] = true;
  ramp["friction"] = mu_ramp;
  json b = boxJson("block", block, q * Vec3(0, 0, 0.1 + 0.5 * block.z()), q);
  b["friction"] = mu_block;
  return parseScene(json{{"objects", {ramp, b}}}, "incline");
}

TEST(Equilibrium, BlockOnInclineStaysWhenFrictionSuffices) {
  const double theta = 20 * pi / 180;  // tan = 0.364 < 0.5 cos(pi/8) = 0.462
  for (double psi_deg : {0.0, 10.0, 22.5, 30.0, 45.0, 67.5, 90.0, 200.0}) {
    SCOPED_TRACE(psi_deg);
    EXPECT_TRUE(canStand(incline(theta, psi_deg * pi / 180, 0.5, 0.5), {"block"}));
  }
}

TEST(Equilibrium, BlockOnInclineSlidesWhenFrictionIsTooSmall) {
  const double theta = 30 * pi / 180;  // tan = 0.577 > 0.5
  for (double psi_deg : {0.0, 10.0, 22.5, 30.0, 45.0, 67.5, 90.0, 200.0}) {
    SCOPED_TRACE(psi_deg);
    EXPECT_FALSE(canStand(incline(theta, psi_deg * pi / 180, 0.5, 0.5), {"block"}));
  }
}

// The contact uses the smaller of the two objects' mu: at 30 deg, 0.8 cos(pi/8) =
// 0.739 > 0.577 holds the block, but 0.5 < 0.577 on either side does not.
TEST(Equilibrium, ContactUsesTheSmallerFriction) {
  const double theta = 30 * pi / 180, psi = 0.3;
  EXPECT_TRUE(canStand(incline(theta, psi, 0.8, 0.8), {"block"}));
  EXPECT_FALSE(canStand(incline(theta, psi, 0.8, 0.5), {"block"}));
  EXPECT_FALSE(canStand(incline(theta, psi, 0.5, 0.8), {"block"}));
}

// Without friction even a 5 deg slope is too steep; a level one is not.
TEST(Equilibrium, FrictionlessSlopeSlides) {
  EXPECT_FALSE(canStand(incline(5 * pi / 180, 0.0, 0.0, 0.0), {"block"}));
  EXPECT_TRUE(canStand(incline(0.0, 0.0, 0.0, 0.0), {"block"}));
}

// A tall 0.1 x 0.1 x 0.4 block on a 20 deg slope with mu = 1 does not slide
// (1 cos(pi/8) > tan 20 = 0.364) but tips: its COM lies outside its base once
// tan(theta) > width / height = 0.25. On a 10 deg slope (tan = 0.176) it stands.
TEST(Equilibrium, TallBlockTipsOnIncline) {
  EXPECT_FALSE(canStand(incline(20 * pi / 180, 0.4, 1.0, 1.0, {0.1, 0.1, 0.4}), {"block"}));
  EXPECT_TRUE(canStand(incline(10 * pi / 180, 0.4, 1.0, 1.0, {0.1, 0.1, 0.4}), {"block"}));
}

// A box wedged between two static walls (touching both vertical faces, no floor
// under it). Across vertical planes only normal forces are modelled by default
// (thesis §5.2.3, case 3), so nothing holds it up; with side friction on, the
// unbounded squeeze lets friction carry any weight.
TEST(Equilibrium, SideFrictionIsOffByDefault) {
  json left = boxJson("left", {0.1, 1, 1}, {-0.25, 0, 0.5}), right = boxJson("right", {0.1, 1, 1}, {0.25, 0, 0.5});
  left["static"] = right["static"] = true;
  const SceneDocument doc = parseScene(json{{"objects", {left, right, boxJson("box", {0.4, 0.4, 0.2}, {0, 0, 0.5})}}}, "t");
  ASSERT_EQ(findContacts(doc.scene).size(), 2u);
  EXPECT_FALSE(canStand(doc, {"box"}));
  StaticsOptions side;
  side.side_friction = true;
  EXPECT_TRUE(canStand(doc, {"box"}, side));
}

// The slab leaning on the tall box (ladder against a wall): with A's face giving
// a horizontal normal force N at the top edge (height h = 0.773 above the foot)
// and the foot edge 0.079 behind the COM, moments about the foot give
// N = m g 0.079 / 0.773 = 0.103 m g, which floor friction (0.462) carries.
// Without A the slab rests on one edge with its COM 0.079 off it: it falls.
TEST(Equilibrium, LeaningSlabNeedsTheWall) {
  const SceneDocument doc = readScene(test::analysisDataPath("lean_on_taller.json"));
  EXPECT_TRUE(canStand(doc, {"B"}));
  EXPECT_TRUE(canStand(doc, {"A", "B"}));
  EXPECT_FALSE(canStand(doc, {"B"}, {}, {"A"}));
  EXPECT_TRUE(canStand(doc, {"A"}, {}, {"B"}));
  // Friction 0.1 at the foot is below the 0.103 needed (0.1 < 0.103, even with
  // the full mu in the pyramid's best direction).
  json s = test::readAnalysisJson("lean_on_taller.json");
  s["defaults"]["friction"] = 0.1;
  EXPECT_FALSE(canStand(parseScene(s, "t"), {"B"}));
}

// ------------------------------------------------------ joint equilibrium

// staircase.json: A on the floor (x in [-0.2, 0.2]), B (10 kg, COM x = 0.15) on
// A, C (10 kg, COM x = 0.34) on B (B's top x in [-0.05, 0.35]). With its
// neighbours held, each body stands: B's own COM is over A (C may push or not),
// C's is over B. Jointly B + C weigh 20 kg at x = (0.15 + 0.34) / 2 = 0.245,
// beyond A's edge 0.2: they must tip. Algorithm 5.2's one-body test cannot see this.
TEST(Equilibrium, EachBodyAloneStandsButTheStaircaseDoesNot) {
  const SceneDocument doc = readScene(test::analysisDataPath("staircase.json"));
  for (const char* x : {"A", "B", "C"}) EXPECT_TRUE(canStand(doc, {x})) << x;
  EXPECT_FALSE(canStand(doc, {"A", "B", "C"}));
  EXPECT_FALSE(canStand(doc, {"B", "C"})) << "A held: B + C still tip over its edge";
  EXPECT_TRUE(canStand(doc, {"A", "B"}, {}, {"C"})) << "without C, B's COM is over A";
  EXPECT_TRUE(canStand(doc, {"A", "C"})) << "B held";
}

// Masses are unknowns within bounds, shared by all equations of a body: the
// staircase stands iff (0.15 m_B + 0.34 m_C) / (m_B + m_C) <= 0.2, i.e.
// m_B >= 2.8 m_C. B in [30, 50], C in [1, 10]: possible (30 >= 2.8). B, C in
// [10, 12]: impossible (12 < 28).
TEST(Equilibrium, MassBoundsDecideTheStaircase) {
  json s = test::readAnalysisJson("staircase.json");
  entry(s, "B")["mass"] = {30, 50};
  entry(s, "C")["mass"] = {1, 10};
  EXPECT_TRUE(canStand(parseScene(s, "t"), {"A", "B", "C"}));
  entry(s, "B")["mass"] = {10, 12};
  entry(s, "C")["mass"] = {10, 12};
  EXPECT_FALSE(canStand(parseScene(s, "t"), {"A", "B", "C"}));
}

// lever.json: the plank's COM is 0.3 beyond the table edge, the weight's 0.1 on
// the table side, so it balances iff 0.1 m_weight >= 0.3 m_plank. Plank [1, 1.2]:
// weight [4, 10] can (4 >= 3), weight [1, 2] cannot (2 < 3); a fixed 3.1 kg can,
// a fixed 2.9 kg cannot (with the plank at its 1 kg minimum: 0.29 < 0.3).
// Neither body alone (the other held) shows it: the held one may press as needed.
TEST(Equilibrium, MassBoundsDecideTheLever) {
  json s = test::readAnalysisJson("lever.json");
  EXPECT_TRUE(canStand(parseScene(s, "t"), {"plank", "weight"}));
  for (const auto& [mass, stands] : std::vector<std::pair<json, bool>>{
           {json::array({1, 2}), false}, {json(3.1), true}, {json(2.9), false}, {json::array({4, 10}), true}}) {
    SCOPED_TRACE(mass.dump());
    entry(s, "weight")["mass"] = mass;
    const SceneDocument doc = parseScene(s, "t");
    EXPECT_EQ(canStand(doc, {"plank", "weight"}), stands);
    EXPECT_TRUE(canStand(doc, {"plank"}));
    EXPECT_TRUE(canStand(doc, {"weight"}));
  }
  entry(s, "weight")["mass"] = {4, 10};
  EXPECT_FALSE(canStand(parseScene(s, "t"), {"plank"}, {}, {"weight"}));
}

// The least-residual failure set of the staircase must include B. About A's
// edge x = 0.2 the missing moment is 98.1 N (0.34 - 0.2) - 98.1 N (0.2 - 0.15) =
// 8.83 N m; a torque residual on B supplies it directly. C alone cannot: its
// load would have to act at x <= 0.25, but its footprint on B starts at 0.27, so
// it would need a lifting residual of some 28 N. Any cheapest solution therefore
// puts residual on B, and A, on the floor, needs none.
TEST(Equilibrium, LeastResidualFailuresOfTheStaircaseIncludeB) {
  const SceneDocument doc = readScene(test::analysisDataPath("staircase.json"));
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const EquilibriumSolver solver(doc.scene, contacts);
  const std::vector<int> all = {idx(doc, "A"), idx(doc, "B"), idx(doc, "C")};
  const std::vector<int> failing = solver.leastResidualFailures(all, std::vector<char>(doc.scene.objects.size(), 0));
  EXPECT_TRUE(std::find(failing.begin(), failing.end(), idx(doc, "B")) != failing.end());
  EXPECT_TRUE(std::find(failing.begin(), failing.end(), idx(doc, "A")) == failing.end()) << "A stands on the floor";
  // A standing scene needs no residual.
  const SceneDocument stack = readScene(test::analysisDataPath("stack3.json"));
  const std::vector<Contact> stack_contacts = findContacts(stack.scene);
  const EquilibriumSolver stack_solver(stack.scene, stack_contacts);
  EXPECT_TRUE(stack_solver.leastResidualFailures({1, 2, 3}, std::vector<char>(4, 0)).empty());
}

// StaticsOptions::barrier_rows = 0 sends every LP to the barrier, as its
// least-residual LP: the hand-derived verdicts above hold there too.
TEST(Equilibrium, TheBarrierGivesTheSameVerdicts) {
  StaticsOptions barrier;
  barrier.barrier_rows = 0;
  const SceneDocument box = parseScene(json{{"objects", {floorJson(), boxJson("box", {0.4, 0.4, 0.2}, {0, 0, 0.1})}}}, "t");
  EXPECT_TRUE(canStand(box, {"box"}, barrier));
  EXPECT_FALSE(canStand(box, {"box"}, barrier, {"floor"}));
  const SceneDocument stairs = readScene(test::analysisDataPath("staircase.json"));
  for (const char* x : {"A", "B", "C"}) EXPECT_TRUE(canStand(stairs, {x}, barrier)) << x;
  EXPECT_FALSE(canStand(stairs, {"A", "B", "C"}, barrier));
  EXPECT_TRUE(canStand(stairs, {"A", "B"}, barrier, {"C"}));
  json lever = test::readAnalysisJson("lever.json");
  for (const auto& [mass, stands] : std::vector<std::pair<json, bool>>{{json(3.1), true}, {json(2.9), false}}) {
    entry(lever, "weight")["mass"] = mass;
    EXPECT_EQ(canStand(parseScene(lever, "t"), {"plank", "weight"}, barrier), stands) << mass.dump();
  }
}

// Two 0.4 m cubes, A centred on B, nothing under B. Every least-residual
// solution lifts (m_A + m_B) g in all, as residual on B alone (A resting on it)
// or split between A and B: the optimum is not unique. The barrier's interior
// optimum blames both, the bodies that need a residual in some such solution.
TEST(Equilibrium, TheBarrierBlamesEveryBodyThatMayNeedAResidual) {
  const SceneDocument doc = parseScene(
      json{{"objects", {boxJson("B", {0.4, 0.4, 0.4}, {0, 0, 0.2}), boxJson("A", {0.4, 0.4, 0.4}, {0, 0, 0.6})}}}, "t");
  const std::vector<Contact> contacts = findContacts(doc.scene);
  StaticsOptions barrier;
  barrier.barrier_rows = 0;
  const EquilibriumSolver solver(doc.scene, contacts, barrier);
  EXPECT_EQ(solver.leastResidualFailures({0, 1}, std::vector<char>(2, 0)), (std::vector<int>{0, 1}));
}

// Contacts of each object are indexed both ways.
TEST(Equilibrium, ContactsOfListsBothEnds) {
  const SceneDocument doc = readScene(test::analysisDataPath("stack3.json"));
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const EquilibriumSolver solver(doc.scene, contacts);
  EXPECT_EQ(solver.contacts().size(), 3u);
  EXPECT_EQ(solver.contactsOf()[idx(doc, "floor")].size(), 1u);
  EXPECT_EQ(solver.contactsOf()[idx(doc, "A")].size(), 2u);
  EXPECT_EQ(solver.contactsOf()[idx(doc, "B")].size(), 2u);
  EXPECT_EQ(solver.contactsOf()[idx(doc, "C")].size(), 1u);
}

// ACT names actor and reactor by id, on every analysis scene.
TEST(Act, NamesItsObjectsById) {
  size_t checked = 0;
  for (const SceneDocument& doc : test::analysisScenes())
    for (const Act& a : actRelations(findContacts(doc.scene))) {
      test::expectId(doc.scene, a.actor, a.actor_id);
      test::expectId(doc.scene, a.reactor, a.reactor_id);
      ++checked;
    }
  EXPECT_GT(checked, 20u);
}

}  // namespace
}  // namespace unpile
