// Support relations (thesis §5.2.3, Algorithm 5.2 and the cascade analysis),
// on the configurations where "remove the topmost" and ACT-only reasoning fail
// (Figures 2.5 and 5.4), bridges, round shapes, joint failures and frames.
// Every expected relation is derived by hand in the comment above its test.
#include <unpile/io/scene_io.hpp>
#include <unpile/statics/support.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"
#include "../common/test_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace unpile {
namespace {

using std::numbers::pi;

using nlohmann::json;
using Ids = std::vector<std::string>;

using test::boxJson;
using test::entry;
using test::floorJson;
using test::quatJson;

const char* name(SupportAnalysis mode) { return mode == SupportAnalysis::kLocal ? "local" : "cascade"; }

// A scene with its contacts and support report, queried by id.
struct Analysis {
  SceneDocument doc;
  std::vector<Contact> contacts;
  SupportReport report;

  int idx(const std::string& id) const {
    const auto i = doc.scene.find(id);
    if (!i) throw std::runtime_error("no object " + id);
    return *i;
  }
  Ids ids(const std::vector<int>& objects) const {
    Ids s;
    for (int i : objects) s.push_back(doc.scene.objects[i].id);
    std::sort(s.begin(), s.end());
    return s;
  }
  Ids supports(const std::string& id) const { return ids(report.supports[idx(id)]); }
  Ids unstable() const { return ids(report.unstable); }
  // (supporter, supported, direct) by id
  std::set<std::tuple<std::string, std::string, bool>> relations() const {
    std::set<std::tuple<std::string, std::string, bool>> s;
    for (const SupportRelation& r : report.support)
      s.insert({doc.scene.objects[r.supporter].id, doc.scene.objects[r.supported].id, r.direct});
    return s;
  }
  std::set<std::pair<std::string, std::string>> acts() const {
    std::set<std::pair<std::string, std::string>> s;
    for (const Act& a : report.act) s.insert({doc.scene.objects[a.actor].id, doc.scene.objects[a.reactor].id});
    return s;
  }
};

Analysis analyze(SceneDocument doc, SupportAnalysis mode, int threads = 0) {
  Analysis a{std::move(doc), {}, {}};
  a.contacts = findContacts(a.doc.scene);
  SupportOptions options;
  options.analysis = mode;
  options.threads = threads;
  a.report = analyzeSupport(a.doc.scene, a.contacts, options);
  return a;
}
Analysis analyze(const std::string& file, SupportAnalysis mode) { return analyze(readScene(test::analysisDataPath(file)), mode); }
Analysis analyzeJson(const json& scene, SupportAnalysis mode) { return analyze(parseScene(scene, "support_test"), mode); }

const SupportAnalysis kBoth[] = {SupportAnalysis::kLocal, SupportAnalysis::kCascade};

// ------------------------------------------------------------------ basics

// One box on the floor: it stands, supports nothing, and the floor (static, not
// a removal candidate in the decision, but a supporter) supports it directly.
TEST(Support, SingleBoxOnFloor) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects", {floorJson(), boxJson("box", {0.4, 0.4, 0.2}, {0, 0, 0.1})}}}, mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_TRUE(a.report.unstable.empty());
    EXPECT_EQ(a.supports("box"), Ids{});
    EXPECT_EQ(a.supports("floor"), Ids{"box"});
    const std::set<std::tuple<std::string, std::string, bool>> want = {{"floor", "box", true}};
    EXPECT_EQ(a.relations(), want);
    EXPECT_EQ(a.report.supports.size(), a.doc.scene.objects.size());
  }
}

// Stack A < B < C. Without A, B has only C pressing down: B falls, then C.
// Without B, C falls. Without C, nothing moves. Transitively A supports C; the
// local analysis gets that from the closure of the direct relations A->B->C.
TEST(Support, StackOfThreeIsTransitive) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("stack3.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("A"), (Ids{"B", "C"}));
    EXPECT_EQ(a.supports("B"), Ids{"C"});
    EXPECT_EQ(a.supports("C"), Ids{});
    EXPECT_EQ(a.supports("floor"), (Ids{"A", "B", "C"}));
    const std::set<std::tuple<std::string, std::string, bool>> want = {
        {"floor", "A", true}, {"floor", "B", false}, {"floor", "C", false},
        {"A", "B", true},     {"A", "C", false},     {"B", "C", true}};
    EXPECT_EQ(a.relations(), want);
    // Sorted by (supporter, supported) index.
    EXPECT_TRUE(std::is_sorted(a.report.support.begin(), a.report.support.end(),
                               [](const SupportRelation& x, const SupportRelation& y) {
                                 return std::tie(x.supporter, x.supported) < std::tie(y.supporter, y.supported);
                               }));
  }
}

// --------------------------------------------- Figures 2.5 and 5.4 (a)-(d)

// Figure 2.5 / 5.4 class "the topmost supports a lower one", also class (d)
// "support across a vertical separating plane": B leans with its foot on the
// floor and its top edge on A's vertical face; A (1 m tall, COM z 0.5) is the
// topmost object, B (COM z 0.39) is lower. Contact forces: B gets a horizontal
// push 0.103 m_B g from A (see LeaningSlabNeedsTheWall), A resists it easily
// (tipping about its far edge needs 0.2 m_A >= 0.08 m_B). Without A, B falls:
// SUPP(A, B). Without B, A stands alone. There is no ACT between them.
TEST(Support, TopmostSupportsLowerAcrossVerticalPlane) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("lean_on_taller.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("A"), Ids{"B"});
    EXPECT_EQ(a.supports("B"), Ids{});
    EXPECT_TRUE(a.relations().count({"A", "B", true}));
    EXPECT_FALSE(a.acts().count({"B", "A"}));
    EXPECT_FALSE(a.acts().count({"A", "B"}));
    EXPECT_GT(a.doc.scene.objects[a.idx("A")].centreOfMass().z(), a.doc.scene.objects[a.idx("B")].centreOfMass().z());
  }
}

// Figure 5.4 class 1 (bidirectional SUPP), as a tent: two slabs leaning on each
// other. Each is a ladder whose wall is the other; without either, the other
// rests on one edge with its COM 0.079 m off it and falls. Each supports the other.
TEST(Support, TentSlabsSupportEachOther) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("tent.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("P"), Ids{"Q"});
    EXPECT_EQ(a.supports("Q"), Ids{"P"});
    EXPECT_TRUE(a.relations().count({"P", "Q", true}));
    EXPECT_TRUE(a.relations().count({"Q", "P", true}));
    EXPECT_EQ(a.supports("floor"), (Ids{"P", "Q"}));
  }
}

// Figure 5.4 class 1 again, the topmost object holding up the one below it: the
// counterweight on the overhanging plank (lever.json). The weight (top) acts on
// the plank; without the weight the plank tips about the table edge (COM 0.3
// beyond it); without the plank the weight has nothing under it.
TEST(Support, CounterweightAndPlankSupportEachOther) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("lever.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("weight"), Ids{"plank"});
    EXPECT_EQ(a.supports("plank"), Ids{"weight"});
    EXPECT_EQ(a.supports("table"), (Ids{"plank", "weight"}));
    EXPECT_TRUE(a.acts().count({"weight", "plank"}));
    EXPECT_TRUE(a.acts().count({"plank", "table"}));
  }
}

// Figure 5.4 class (c): ACT(plank, middle) holds but middle does not support
// the plank. Pillars left [-0.6, -0.4], middle [0.15, 0.35], right [0.4, 0.6];
// plank COM at x = 0. Without middle or right the plank stays on the other two
// (0 lies between them); without left it rests on [0.15, 0.6] and tips.
TEST(Support, ActingOnAPillarIsNotBeingSupportedByIt) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("bridge_three_pillars.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_TRUE(a.acts().count({"plank", "middle"}));
    EXPECT_EQ(a.supports("middle"), Ids{});
    EXPECT_EQ(a.supports("right"), Ids{});
    EXPECT_EQ(a.supports("left"), Ids{"plank"});
    EXPECT_EQ(a.supports("plank"), Ids{});
  }
}

// ------------------------------------------------------------------ bridges

// Plank COM over the gap between two pillars: either pillar alone leaves it
// resting on the other with its COM 0.4-0.6 m outside that pillar's top.
TEST(Support, BridgeOverGapIsSupportedByBothPillars) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("bridge_two_pillars.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("left"), Ids{"plank"});
    EXPECT_EQ(a.supports("right"), Ids{"plank"});
    EXPECT_EQ(a.supports("plank"), Ids{});
  }
}

// Plank x in [-0.6, 1.6], COM at 0.5, over the middle of the right pillar's top
// [0.4, 0.6] (0.1 m margin both ways): without the left pillar it balances on
// the right one; without the right one it rests on [-0.6, -0.4] only and falls.
TEST(Support, BridgeWithComOverOnePillarIsSupportedByThatPillarOnly) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("bridge_com_over_pillar.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("left"), Ids{});
    EXPECT_EQ(a.supports("right"), Ids{"plank"});
  }
}

// ------------------------------------------------------------- round shapes

// Lying cylinders and barrels touch the floor along a line, a band or a short
// segment right under their COM: they stand, and the floor supports them.
TEST(Support, LyingCylinderAndBarrelStand) {
  const Quat roll(Eigen::AngleAxisd(pi / 2, Vec3::UnitX()));
  const json cyl = {{"id", "cyl"},
                    {"shape", {{"type", "cylinder"}, {"radius", 0.2}, {"height", 0.6}}},
                    {"pose", {{"position", {-0.5, 0, 0.2}}, {"orientation", quatJson(roll)}}}};
  const json barrel = {{"id", "barrel"},
                       {"shape", {{"type", "barrel"}, {"radius", 0.15}, {"radius_mid", 0.2}, {"height", 0.6}}},
                       {"pose", {{"position", {0.5, 0, 0.2}}, {"orientation", quatJson(roll)}}}};
  const json standing = {{"id", "standing"},
                         {"shape", {{"type", "barrel"}, {"radius", 0.15}, {"radius_mid", 0.2}, {"height", 0.5}}},
                         {"pose", {{"position", {0, 1, 0.25}}}}};
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects", {floorJson(), cyl, barrel, standing}}}, mode);
    EXPECT_TRUE(a.report.equilibrium) << "unstable: " << ::testing::PrintToString(a.unstable());
    EXPECT_EQ(a.supports("floor"), (Ids{"barrel", "cyl", "standing"}));
    EXPECT_EQ(a.supports("cyl"), Ids{});
    EXPECT_EQ(a.supports("barrel"), Ids{});
  }
}

// groove.json: C3 rests on C1 and C2 on facets tilted 35 deg. Without C1 it rests
// on C2's facet alone, whose force must hold C3's weight straight up: 35 deg off
// the facet normal, a friction ratio of tan 35 = 0.70 > mu = 0.5. It slides off.
// C1 and C2 stand alone (C3's push is light against their masses). Each lower
// cylinder supports C3.
TEST(Support, CylinderInGrooveIsSupportedByBoth) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("groove.json", mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("C1"), Ids{"C3"});
    EXPECT_EQ(a.supports("C2"), Ids{"C3"});
    EXPECT_EQ(a.supports("C3"), Ids{});
    EXPECT_TRUE(a.acts().count({"C3", "C1"}));
    EXPECT_TRUE(a.acts().count({"C3", "C2"}));
  }
}

// ------------------------------------------------------------ yawed boxes

// Equal 0.4 squares, the upper yawed 30 deg on the lower: the octagon contact is
// centred under its COM. The lower one supports it.
TEST(Support, YawedBoxOnBoxIsSupported) {
  const Quat yaw(Eigen::AngleAxisd(pi / 6, Vec3::UnitZ()));
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects",
                                     {floorJson(), boxJson("low", {0.4, 0.4, 0.2}, {0, 0, 0.1}),
                                      boxJson("up", {0.4, 0.4, 0.2}, {0, 0, 0.3}, yaw),
                                      boxJson("top", {0.2, 0.2, 0.2}, {0, 0, 0.5}, yaw.inverse())}}},
                                   mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("low"), (Ids{"top", "up"}));
    EXPECT_EQ(a.supports("up"), Ids{"top"});
    EXPECT_EQ(a.supports("top"), Ids{});
  }
}

// Two boxes side by side on the floor, touching across a vertical plane: no ACT
// between them and neither supports the other (the side contact carries only a
// normal force, which neither needs).
TEST(Support, SideBySideBoxesDoNotSupportEachOther) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects",
                                     {floorJson(), boxJson("A", {0.4, 0.4, 0.2}, {0, 0, 0.1}),
                                      boxJson("B", {0.4, 0.4, 0.2}, {0.4, 0, 0.1})}}},
                                   mode);
    ASSERT_EQ(a.contacts.size(), 3u);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("A"), Ids{});
    EXPECT_EQ(a.supports("B"), Ids{});
    const std::set<std::pair<std::string, std::string>> want = {{"A", "floor"}, {"B", "floor"}};
    EXPECT_EQ(a.acts(), want);
  }
}

// C (x in [-0.1, 0.3], COM 0.1) lies across A (x in [-0.41, -0.01]) and B
// (x in [0.01, 0.41]). Its COM is over B's part [0.01, 0.3] of the contact: B
// alone holds it, A alone ([-0.1, -0.01]) does not. So B supports C, A does not,
// although C acts on both.
TEST(Support, BoxAcrossTwoBoxesIsSupportedByTheOneUnderItsCom) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects",
                                     {floorJson(), boxJson("A", {0.4, 0.4, 0.2}, {-0.21, 0, 0.1}),
                                      boxJson("B", {0.4, 0.4, 0.2}, {0.21, 0, 0.1}),
                                      boxJson("C", {0.4, 0.4, 0.2}, {0.1, 0, 0.3})}}},
                                   mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_TRUE(a.acts().count({"C", "A"}));
    EXPECT_TRUE(a.acts().count({"C", "B"}));
    EXPECT_EQ(a.supports("A"), Ids{});
    EXPECT_EQ(a.supports("B"), Ids{"C"});
  }
}

// Point contacts carry load. Lower L (0.4 x 0.2 x 0.2 rolled 45 deg about x)
// stands on its bottom edge; upper U (0.2 x 0.4 x 0.2 pitched 45 deg about y)
// rests on L's top edge where the edges cross, at (0.05, 0, 0.2 sqrt 2). With
// U's COM straight above that point (and above L's bottom edge) all forces are
// vertical and in line: at rest (balanced), and L supports U. Moved 3 cm along
// y, U's COM is off its only contact point: U cannot be at rest, L can.
TEST(Support, BoxBalancedOnCrossedEdges) {
  const double h = 0.1 * std::sqrt(2.0);
  const Quat roll(Eigen::AngleAxisd(pi / 4, Vec3::UnitX())), pitch(Eigen::AngleAxisd(pi / 4, Vec3::UnitY()));
  for (double dy : {0.0, 0.03}) {
    for (SupportAnalysis mode : kBoth) {
      SCOPED_TRACE(std::string(name(mode)) + " dy " + std::to_string(dy));
      const Analysis a = analyzeJson({{"objects",
                                       {floorJson(), boxJson("L", {0.4, 0.2, 0.2}, {0, 0, h}, roll),
                                        boxJson("U", {0.2, 0.4, 0.2}, {0.05, dy, 3 * h}, pitch)}}},
                                     mode);
      ASSERT_EQ(a.contacts.size(), 2u);
      if (dy == 0.0) {
        EXPECT_TRUE(a.report.equilibrium);
        EXPECT_EQ(a.supports("L"), Ids{"U"});
        EXPECT_EQ(a.supports("U"), Ids{});
        EXPECT_TRUE(a.acts().count({"U", "L"}));
      } else {
        EXPECT_FALSE(a.report.equilibrium);
        EXPECT_EQ(a.unstable(), Ids{"U"});
      }
    }
  }
}

// ---------------------------------------------------- scenes not at rest

// Upper box yawed 45 deg with its COM at x = 0.25, beyond the lower box's edge
// x = 0.2: the contact polygon lies in x <= 0.2, so it cannot stand.
TEST(Support, YawedBoxWithComBeyondItsSupportIsUnstable) {
  const Quat yaw(Eigen::AngleAxisd(pi / 4, Vec3::UnitZ()));
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects",
                                     {floorJson(), boxJson("low", {0.4, 0.4, 0.2}, {0, 0, 0.1}),
                                      boxJson("up", {0.4, 0.4, 0.2}, {0.25, 0, 0.3}, yaw)}}},
                                   mode);
    ASSERT_EQ(a.contacts.size(), 2u);
    EXPECT_FALSE(a.report.equilibrium);
    EXPECT_EQ(a.unstable(), Ids{"up"});
  }
}

// A box floating 5 cm above its neighbour has no contact at all: unstable. The
// box under it is fine.
TEST(Support, FloatingBoxIsUnstable) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects",
                                     {floorJson(), boxJson("low", {0.4, 0.4, 0.2}, {0, 0, 0.1}),
                                      boxJson("float", {0.4, 0.4, 0.2}, {0, 0, 0.35})}}},
                                   mode);
    EXPECT_FALSE(a.report.equilibrium);
    EXPECT_EQ(a.unstable(), Ids{"float"});
    EXPECT_EQ(a.supports("low"), Ids{});
  }
}

// A block on a 30 deg ramp with mu = 0.5 < tan 30 = 0.577 slides off.
TEST(Support, BlockSlidingOffRampIsUnstable) {
  const Quat q(Eigen::AngleAxisd(pi / 6, Vec3::UnitY()));
  json ramp = boxJson("ramp", {2, 1, 0.2}, {0, 0, 0}, q);
  ramp["static"] = true;
  const json block = boxJson("block", {0.2, 0.2, 0.2}, q * Vec3(0, 0, 0.2), q);
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson({{"objects", {ramp, block}}}, mode);
    EXPECT_FALSE(a.report.equilibrium);
    EXPECT_EQ(a.unstable(), Ids{"block"});
  }
}

// The joint-equilibrium case: staircase.json, where each body alone with its
// neighbours held stands (EachBodyAloneStandsButTheStaircaseDoesNot) but B + C
// have their joint COM 0.045 beyond A's edge. The scene cannot be at rest; B and
// C tip together, A stays.
TEST(Support, StaircaseWithJointComBeyondItsSupportIsNotAtRest) {
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyze("staircase.json", mode);
    EXPECT_FALSE(a.report.equilibrium);
    EXPECT_EQ(a.unstable(), (Ids{"B", "C"}));
  }
}

// SupportOptions::when_unstable, on the staircase with a stack of two boxes
// beside it (1 m away: no contact): what a pile that cannot stand reports.
TEST(Support, WhenUnstableChoosesWhatTheReportHolds) {
  json s = test::readAnalysisJson("staircase.json");
  s["objects"].push_back(boxJson("low", {0.4, 0.4, 0.2}, {1.2, 0, 0.1}));
  s["objects"].push_back(boxJson("top", {0.4, 0.4, 0.2}, {1.2, 0, 0.3}));
  const SceneDocument doc = parseScene(s, "support_test");
  const std::vector<Contact> contacts = findContacts(doc.scene);
  auto report = [&](SupportOptions::WhenUnstable when) {
    SupportOptions options;
    options.side_friction_when_needed = false;
    options.when_unstable = when;
    return analyzeSupport(doc.scene, contacts, options);
  };
  const SupportReport everything = report(SupportOptions::WhenUnstable::kEverything);
  const SupportReport objects = report(SupportOptions::WhenUnstable::kUnstableObjects);
  const SupportReport nothing = report(SupportOptions::WhenUnstable::kNothing);
  for (const SupportReport* r : {&everything, &objects, &nothing}) EXPECT_FALSE(r->equilibrium);
  for (const SupportReport* r : {&everything, &objects}) {
    EXPECT_EQ(r->unstable_ids, (Ids{"B", "C"}));
    EXPECT_EQ(r->undetermined_ids, (Ids{"A", "B", "C"}));
    EXPECT_FALSE(r->act.empty());
  }
  const int low = 4;
  ASSERT_EQ(doc.scene.objects[low].id, "low");
  EXPECT_EQ(everything.supports_ids.at(low), Ids{"top"});  // the stack apart is answered
  EXPECT_TRUE(objects.supports_ids.empty());
  EXPECT_TRUE(nothing.unstable.empty());
  EXPECT_TRUE(nothing.act.empty());
  EXPECT_TRUE(nothing.supports_ids.empty());
  EXPECT_EQ(nothing.lps.residual, 0);  // nobody was blamed
}

// The same staircase with B heavy enough (m_B >= 2.8 m_C possible) is at rest.
TEST(Support, StaircaseWithHeavyMiddleIsAtRest) {
  json s = test::readAnalysisJson("staircase.json");
  entry(s, "B")["mass"] = {30, 50};
  entry(s, "C")["mass"] = {1, 10};
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson(s, mode);
    EXPECT_TRUE(a.report.equilibrium);
    EXPECT_EQ(a.supports("A"), (Ids{"B", "C"}));
    EXPECT_EQ(a.supports("B"), Ids{"C"});
  }
}

// The lever with a counterweight too light for any masses in bounds (weight
// [1, 2] against 3 m_plank >= 3): not at rest; plank and weight both go.
TEST(Support, LeverWithLightCounterweightIsNotAtRest) {
  json s = test::readAnalysisJson("lever.json");
  entry(s, "weight")["mass"] = {1, 2};
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis a = analyzeJson(s, mode);
    EXPECT_FALSE(a.report.equilibrium);
    EXPECT_EQ(a.unstable(), (Ids{"plank", "weight"}));
  }
}

// ------------------------------------------------- cascade versus local

// staircase_prop.json: the prop D under B's overhang keeps B + C up. Removing D,
// each of B and C alone (neighbours held) could still stand, so Algorithm 5.2
// (local) finds no SUPP(D, .); jointly B + C tip over A's edge, which the
// cascade finds: SUPP(D, B) and SUPP(D, C). Removing A leaves B on D only (B's
// COM 0.15 is outside D's top [0.25, 0.35]): B and C fall (cascade).
TEST(Support, CascadeFindsJointFailuresThatLocalAnalysisMisses) {
  const Analysis cascade = analyze("staircase_prop.json", SupportAnalysis::kCascade);
  EXPECT_TRUE(cascade.report.equilibrium);
  EXPECT_EQ(cascade.supports("D"), (Ids{"B", "C"}));
  EXPECT_EQ(cascade.supports("A"), (Ids{"B", "C"}));
  EXPECT_EQ(cascade.supports("B"), Ids{"C"});
  EXPECT_EQ(cascade.supports("C"), Ids{});
  EXPECT_TRUE(cascade.relations().count({"D", "B", false})) << "B alone with C held does not need D";

  const Analysis local = analyze("staircase_prop.json", SupportAnalysis::kLocal);
  EXPECT_TRUE(local.report.equilibrium);
  EXPECT_EQ(local.supports("D"), Ids{});
  EXPECT_EQ(local.supports("B"), Ids{"C"});
}

// Mass bounds change the cascade's answer: with B in [30, 50] and C in [1, 10]
// the staircase can stand on A alone (m_B >= 2.8 m_C is possible), so the prop D
// supports nothing; A still supports B and C (B's COM 0.15 is off D's top).
TEST(Support, MassBoundsDecideWhetherThePropSupports) {
  json s = test::readAnalysisJson("staircase_prop.json");
  entry(s, "B")["mass"] = {30, 50};
  entry(s, "C")["mass"] = {1, 10};
  const Analysis a = analyzeJson(s, SupportAnalysis::kCascade);
  EXPECT_TRUE(a.report.equilibrium);
  EXPECT_EQ(a.supports("D"), Ids{});
  EXPECT_EQ(a.supports("A"), (Ids{"B", "C"}));
}

// --------------------------------------------------------------- frames

// The scene rotated so that its up is the file's +y, and yawed 37 deg on top
// (internal = Rz(-37 deg) * original): the answers must be the same by id.
json toYUp(const json& zup) {
  const Mat3 R_IS = (Eigen::AngleAxisd(37 * pi / 180, Vec3::UnitZ()) * Eigen::AngleAxisd(pi / 2, Vec3::UnitX())).toRotationMatrix();
  const Quat q_SI(R_IS.transpose());
  json s = zup;
  const Vec3 up = q_SI * Vec3::UnitZ();
  s["up"] = {up.x(), up.y(), up.z()};
  for (json& o : s["objects"]) {
    json& pose = o["pose"];
    const Vec3 p(pose["position"][0].get<double>(), pose["position"][1].get<double>(), pose["position"][2].get<double>());
    Quat q = Quat::Identity();
    if (pose.contains("orientation")) {
      const json& j = pose["orientation"];
      q = Quat(j[3].get<double>(), j[0].get<double>(), j[1].get<double>(), j[2].get<double>()).normalized();
    } else if (pose.contains("rpy")) {
      const json& j = pose["rpy"];
      q = Quat(Eigen::AngleAxisd(j[2].get<double>(), Vec3::UnitZ()) * Eigen::AngleAxisd(j[1].get<double>(), Vec3::UnitY()) *
               Eigen::AngleAxisd(j[0].get<double>(), Vec3::UnitX()));
      pose.erase("rpy");
    }
    const Vec3 p_S = q_SI * p;
    pose["position"] = {p_S.x(), p_S.y(), p_S.z()};
    pose["orientation"] = quatJson(q_SI * q);
  }
  return s;
}

TEST(Support, YUpSceneGivesTheSameAnswersAsZUp) {
  for (const char* file : {"stack3.json", "lean_on_taller.json", "tent.json", "lever.json", "bridge_three_pillars.json",
                           "bridge_com_over_pillar.json", "groove.json", "staircase.json", "staircase_prop.json"}) {
    for (SupportAnalysis mode : kBoth) {
      SCOPED_TRACE(std::string(file) + " " + name(mode));
      const json zup = test::readAnalysisJson(file);
      const json yup = toYUp(zup);
      ASSERT_NEAR(yup["up"][1].get<double>(), 1.0, 1e-12);
      const Analysis z = analyzeJson(zup, mode), y = analyzeJson(yup, mode);
      EXPECT_EQ(y.report.equilibrium, z.report.equilibrium);
      EXPECT_EQ(y.unstable(), z.unstable());
      EXPECT_EQ(y.relations(), z.relations());
      for (const SceneObject& o : z.doc.scene.objects) EXPECT_EQ(y.supports(o.id), z.supports(o.id)) << o.id;
      EXPECT_EQ(y.contacts.size(), z.contacts.size());
      if (std::string(file) != "tent.json") {  // the tent's ridge plane is not unique
        EXPECT_EQ(y.acts(), z.acts());
      }
    }
  }
}

// Written by hand in the thesis' frame (y up, ground in xz): the stack of three.
TEST(Support, HandWrittenYUpStackMatchesZUpStack) {
  const json yup = json::parse(R"({
    "up": [0, 1, 0],
    "objects": [
      {"id": "floor", "static": true, "shape": {"type": "box", "size": [4, 0.1, 4]}, "pose": {"position": [0, -0.05, 0]}},
      {"id": "A", "shape": {"type": "box", "size": [0.4, 0.2, 0.4]}, "pose": {"position": [0, 0.1, 0]}},
      {"id": "B", "shape": {"type": "box", "size": [0.4, 0.2, 0.4]}, "pose": {"position": [0, 0.3, 0]}},
      {"id": "C", "shape": {"type": "box", "size": [0.4, 0.2, 0.4]}, "pose": {"position": [0, 0.5, 0]}}
    ]})");
  for (SupportAnalysis mode : kBoth) {
    SCOPED_TRACE(name(mode));
    const Analysis y = analyzeJson(yup, mode), z = analyze("stack3.json", mode);
    EXPECT_TRUE(y.report.equilibrium);
    EXPECT_EQ(y.relations(), z.relations());
    EXPECT_EQ(y.acts(), z.acts());
    EXPECT_EQ(y.supports("A"), (Ids{"B", "C"}));
  }
}

// ------------------------------------------------------------ determinism

// The parallel removals give the same report as one thread.
TEST(Support, ThreadCountDoesNotChangeTheReport) {
  for (const char* file : {"staircase_prop.json", "groove.json", "tent.json", "double_lever.json"}) {
    for (SupportAnalysis mode : kBoth) {
      SCOPED_TRACE(std::string(file) + " " + name(mode));
      const Analysis one = analyze(readScene(test::analysisDataPath(file)), mode, 1);
      const Analysis many = analyze(readScene(test::analysisDataPath(file)), mode, 4);
      EXPECT_EQ(one.relations(), many.relations());
      EXPECT_EQ(one.report.supports, many.report.supports);
      EXPECT_EQ(one.report.equilibrium, many.report.equilibrium);
    }
  }
}

// ---------------------------------------------------- fallingAfterRemoval

// double_lever.json: plank (1 kg) on the table with two 2 kg counterweights; each
// alone is too light (0.2 < 0.3), both together enough (0.4 >= 0.3). Removing w1
// tips the plank and w2 with it. With the plank held, nothing moves; with w2
// held in place nothing moves either: to tip, the plank would have to lift the
// part under w2 (left of the table edge), which the held w2 blocks.
TEST(Support, FallingAfterRemovalHonoursHeldObjects) {
  const SceneDocument doc = readScene(test::analysisDataPath("double_lever.json"));
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const EquilibriumSolver solver(doc.scene, contacts);
  const int plank = *doc.scene.find("plank"), w1 = *doc.scene.find("w1"), w2 = *doc.scene.find("w2");
  EXPECT_EQ(fallingAfterRemoval(solver, doc.scene, {w1}), (std::vector<int>{plank, w2}));
  EXPECT_TRUE(fallingAfterRemoval(solver, doc.scene, {w1}, {plank}).empty());
  EXPECT_TRUE(fallingAfterRemoval(solver, doc.scene, {w1}, {w2}).empty());
  EXPECT_EQ(fallingAfterRemoval(solver, doc.scene, {plank}), (std::vector<int>{w1, w2}));
  EXPECT_TRUE(fallingAfterRemoval(solver, doc.scene, {w1, w2}, {plank}).empty());
  // The same cascade stopped at its first mover: one of those that fall, or none.
  for (const auto& [removed, held] : std::vector<std::pair<std::vector<int>, std::vector<int>>>{
           {{w1}, {}}, {{w1}, {plank}}, {{w1}, {w2}}, {{plank}, {}}, {{w1, w2}, {plank}}}) {
    const std::vector<int> falling = fallingAfterRemoval(solver, doc.scene, removed, held);
    const std::optional<int> first = firstToMove(solver, doc.scene, removed, held);
    EXPECT_EQ(first.has_value(), !falling.empty());
    if (first) {
      EXPECT_NE(std::find(falling.begin(), falling.end(), *first), falling.end());
    }
  }
}

TEST(Support, DoubleLeverCosts) {
  const Analysis a = analyze("double_lever.json", SupportAnalysis::kCascade);
  EXPECT_TRUE(a.report.equilibrium);
  EXPECT_EQ(a.supports("w1"), (Ids{"plank", "w2"}));
  EXPECT_EQ(a.supports("w2"), (Ids{"plank", "w1"}));
  EXPECT_EQ(a.supports("plank"), (Ids{"w1", "w2"}));
}

// Relations and every object list of the report carry the objects' ids, in both
// analyses; the staircase (cannot stand) fills the unstable and undetermined lists.
TEST(Support, ReportNamesItsObjectsById) {
  size_t relations = 0, supported = 0, unstable = 0, undetermined = 0;
  for (const SceneDocument& doc : test::analysisScenes())
    for (SupportAnalysis mode : {SupportAnalysis::kCascade, SupportAnalysis::kLocal}) {
      SupportOptions options;
      options.analysis = mode;
      const SupportReport r = analyzeSupport(doc.scene, findContacts(doc.scene), options);
      for (const SupportRelation& s : r.support) {
        test::expectId(doc.scene, s.supporter, s.supporter_id);
        test::expectId(doc.scene, s.supported, s.supported_id);
      }
      relations += r.support.size();
      ASSERT_EQ(r.supports_ids.size(), r.supports.size());
      for (size_t i = 0; i < r.supports.size(); ++i) {
        test::expectIds(doc.scene, r.supports[i], r.supports_ids[i]);
        supported += r.supports[i].size();
      }
      test::expectIds(doc.scene, r.unstable, r.unstable_ids);
      test::expectIds(doc.scene, r.undetermined, r.undetermined_ids);
      unstable += r.unstable.size();
      undetermined += r.undetermined.size();
    }
  EXPECT_GT(relations, 20u);
  EXPECT_EQ(supported, relations);
  EXPECT_GT(unstable, 0u);
  EXPECT_GT(undetermined, 0u);
}

}  // namespace
}  // namespace unpile
