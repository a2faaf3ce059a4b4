// The contact band, the last step of the automatic friction model
// (SupportOptions::contact_band): a settled carton pile (tests/data/settled/
// box49_band.json, seed 18 of the evaluation set, docs/evaluation.md) whose
// carton B48 rests on one edge of another, its other two supports 5.3 and 9.8 mm
// away, cannot stand in the thesis' model nor with side friction alone, but
// stands once the contacts of B48 are found within the band. Piles that stand
// without the band keep their answers, and the band finds no faces where the
// contact tolerance sees an edge.
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

Scene settledPile(const std::string& name) {
  return readScene(std::string(UNPILE_TEST_DATA) + "/settled/" + name).scene;
}

AnalysisOptions withBand(double band) {
  AnalysisOptions options;
  options.support.threads = 1;
  options.support.contact_band = band;
  return options;
}

TEST(ContactBand, SettledCartonOnAnEdgeStandsByDefault) {
  const Scene scene = settledPile("box49_band.json");
  AnalysisOptions thesis = withBand(0.01);
  thesis.support.side_friction_when_needed = false;
  const SceneAnalysis strict = analyzeScene(scene, thesis);
  EXPECT_FALSE(strict.support.equilibrium);
  EXPECT_EQ(frictionModelName(strict.support), "thesis");

  const SceneAnalysis side_only = analyzeScene(scene, withBand(0.0));
  EXPECT_FALSE(side_only.support.equilibrium);
  EXPECT_EQ(frictionModelName(side_only.support), "side_friction");
  EXPECT_EQ(side_only.support.unstable_ids, std::vector<std::string>{"B48"});

  const SceneAnalysis banded = analyzeScene(scene, withBand(0.01));
  EXPECT_TRUE(banded.support.equilibrium);
  EXPECT_EQ(frictionModelName(banded.support), "side_friction_contact_band");
  EXPECT_TRUE(banded.support.undetermined.empty());
  EXPECT_EQ(banded.support.marginal_ids, std::vector<std::string>{"B48"}) << "held only by the band's contacts";
  // B48 gained contacts farther apart than the contact tolerance, none beyond the band.
  int far = 0;
  for (const Contact& c : banded.contacts)
    if (c.a_id == "B48" || c.b_id == "B48") {
      EXPECT_LE(c.gap, 0.01);
      far += c.gap > 0.005;
    }
  EXPECT_GE(far, 1);
  for (const ObjectDecision& o : banded.decision.objects) EXPECT_TRUE(o.determined) << o.id;
}

// A pile that stands with side friction alone: the band changes nothing.
TEST(ContactBand, PilesThatStandWithoutItKeepTheirAnswers) {
  const Scene scene = settledPile("box50.json");
  const SceneAnalysis without = analyzeScene(scene, withBand(0.0));
  const SceneAnalysis with = analyzeScene(scene, withBand(0.01));
  ASSERT_TRUE(without.support.equilibrium);
  EXPECT_EQ(frictionModelName(with.support), frictionModelName(without.support));
  EXPECT_EQ(with.contacts.size(), without.contacts.size());
  EXPECT_EQ(with.support.supports, without.support.supports);
}

// A box pitched 1 deg onto one bottom edge, its opposite edge 0.4 sin 1 deg =
// 7.0 mm above the floor, inside the band: it cannot stand on the edge, and the
// band must not make the far edge part of a face contact that would hold it.
TEST(ContactBand, BoxTiltedOntoAnEdgeKeepsItsEdge) {
  const double tilt = std::numbers::pi / 180;
  const double z = 0.2 * std::sin(tilt) + 0.1 * std::cos(tilt);  // the low edge on the floor
  const nlohmann::json objects = {
      {{"id", "floor"}, {"static", true}, {"shape", {{"type", "box"}, {"size", {4, 4, 0.1}}}},
       {"pose", {{"position", {0, 0, -0.05}}}}},
      {{"id", "box"}, {"shape", {{"type", "box"}, {"size", {0.4, 0.3, 0.2}}}},
       {"pose", {{"position", {0, 0, z}}, {"orientation", {0, -std::sin(tilt / 2), 0, std::cos(tilt / 2)}}}}}};
  const Scene scene = parseScene(nlohmann::json{{"objects", objects}}, "tilted").scene;
  const SceneAnalysis a = analyzeScene(scene, withBand(0.01));
  EXPECT_FALSE(a.support.equilibrium);
  EXPECT_EQ(frictionModelName(a.support), "side_friction");
  EXPECT_EQ(a.support.unstable_ids, std::vector<std::string>{"box"});
  ASSERT_EQ(a.contacts.size(), 1u);
  EXPECT_EQ(a.contacts[0].type, ContactType::kEdgeFace);
  EXPECT_EQ(a.contacts[0].points.size(), 2u);
}

}  // namespace
}  // namespace unpile
