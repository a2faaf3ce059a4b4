// The contact band, the last step of the automatic friction model
// (SupportOptions::contact_band): a settled carton pile (tests/data/settled/
// box49_band.json, seed 18 of the evaluation set, docs/evaluation.md) whose
// carton B48 rests on one edge of another, its other two supports 5.3 and 9.8 mm
// away, cannot stand in the thesis' model nor with side friction alone, but
// stands once the contacts of B48 are found within the band. Piles that stand
// without the band keep their answers.
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace unpile
