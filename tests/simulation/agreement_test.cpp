// Agreement of the analysis with the oracle: the confusion counts per removal
// and per ordered pair, the listed disagreements, merging reports.
#include <unpile/simulation/agreement.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace unpile {
namespace {

SceneObject box(const std::string& id, const Vec3& size, const Vec3& centre, bool is_static = false) {
  SceneObject o;
  o.id = id;
  o.shape = Shape(ConvexPolyhedron::box(size));
  o.X_WO.translation() = centre;
  o.is_static = is_static;
  o.mass_min = o.mass_max = 10.0;
  return o;
}

// floor, then movable A, B, C (indices 1, 2, 3)
Scene threeBoxes() {
  Scene s;
  s.objects = {box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true), box("A", {0.4, 0.4, 0.4}, {0, 0, 0.2}),
               box("B", {0.4, 0.4, 0.4}, {0, 0, 0.6}), box("C", {0.4, 0.4, 0.4}, {1, 0, 0.2})};
  return s;
}

SceneAnalysis analysisWith(const std::vector<std::vector<int>>& supports) {
  SceneAnalysis a;
  for (int k = 0; k < 3; ++k) {
    ObjectDecision d;
    d.object = k + 1;
    d.supports = supports[k];
    d.cost = static_cast<int>(d.supports.size());
    a.decision.objects.push_back(d);
  }
  return a;
}

OracleResult oracleWith(const std::vector<std::vector<int>>& moved) {
  OracleResult r;
  for (int k = 0; k < 3; ++k) {
    RemovalOutcome o;
    o.removed = k + 1;
    o.moved = moved[k];
    r.removals.push_back(o);
  }
  return r;
}

TEST(Confusion, Rates) {
  Confusion c;
  c.add(true, true);
  c.add(true, false);
  c.add(false, true);
  c.add(false, false);
  c.add(false, false);
  EXPECT_EQ(c.total(), 5);
  EXPECT_DOUBLE_EQ(c.accuracy(), 0.6);
  EXPECT_DOUBLE_EQ(c.precision(), 0.5);
  EXPECT_DOUBLE_EQ(c.recall(), 0.5);
  EXPECT_DOUBLE_EQ(Confusion{}.accuracy(), 1.0);
}

TEST(Agreement, CountsRemovalsAndOrderedPairs) {
  const Scene s = threeBoxes();
  // local: A supports B (right); cascade: A supports B and C (C wrong); oracle: removing A moves B.
  const SceneAnalysis local = analysisWith({{2}, {}, {}});
  const SceneAnalysis cascade = analysisWith({{2, 3}, {}, {}});
  const PileAgreement p = comparePile("pile.json", "box", s, local, cascade, oracleWith({{2}, {}, {}}));
  EXPECT_EQ(p.objects, 3);
  EXPECT_EQ(p.local.removal.tp, 1);
  EXPECT_EQ(p.local.removal.tn, 2);
  EXPECT_EQ(p.local.pair.tp, 1);
  EXPECT_EQ(p.local.pair.tn, 5);  // 3 x 2 ordered pairs
  EXPECT_TRUE(p.local.disagreements.empty());
  EXPECT_EQ(p.cascade.removal.tp, 1);  // unsafe either way: the removal agrees...
  EXPECT_EQ(p.cascade.pair.fp, 1);     // ...but the pair (A, C) does not
  ASSERT_EQ(p.cascade.disagreements.size(), 1u);
  EXPECT_EQ(p.cascade.disagreements[0].removed, "A");
  EXPECT_EQ(p.cascade.disagreements[0].analysis, (std::vector<std::string>{"B", "C"}));
  EXPECT_EQ(p.cascade.disagreements[0].oracle, (std::vector<std::string>{"B"}));
}

TEST(Agreement, MissedRemovalIsAFalseNegative) {
  const Scene s = threeBoxes();
  const SceneAnalysis none = analysisWith({{}, {}, {}});
  const PileAgreement p = comparePile("p", "-", s, none, none, oracleWith({{2}, {}, {1}}));
  EXPECT_EQ(p.local.removal.fn, 2);
  EXPECT_EQ(p.local.removal.tn, 1);
  EXPECT_EQ(p.local.pair.fn, 2);
  EXPECT_DOUBLE_EQ(p.local.removal.recall(), 0.0);
}

TEST(Agreement, ReportsMergeByConcatenation) {
  const Scene s = threeBoxes();
  const SceneAnalysis local = analysisWith({{2}, {}, {}});
  const SceneAnalysis cascade = analysisWith({{2, 3}, {}, {}});
  const PileAgreement p1 = comparePile("a.json", "box", s, local, cascade, oracleWith({{2}, {}, {}}));
  const PileAgreement p2 = comparePile("b.json", "mix", s, local, cascade, oracleWith({{}, {}, {}}));
  const nlohmann::json both = agreementJson({p1, p2});
  nlohmann::json merged = agreementJson(agreementFromJson(agreementJson({p1})));
  for (PileAgreement& p : agreementFromJson(agreementJson({p2}))) {
    std::vector<PileAgreement> all = agreementFromJson(merged);
    all.push_back(p);
    merged = agreementJson(all);
  }
  EXPECT_EQ(both.dump(), merged.dump());
  EXPECT_EQ(both["total"]["piles"], 2);
  EXPECT_EQ(both["total"]["removals"], 6);
  EXPECT_EQ(both["total"]["cascade"]["pair"]["fp"], 3);  // (A, C) in a, (A, B) and (A, C) in b
  EXPECT_EQ(both["by_kind"]["mix"]["piles"], 1);
  EXPECT_THROW(agreementFromJson(nlohmann::json::object()), std::invalid_argument);
  const std::string table = agreementTable({p1, p2});
  EXPECT_NE(table.find("per removal"), std::string::npos);
  EXPECT_NE(table.find("b.json  removed A: analysis [B]  oracle []"), std::string::npos);
}

}  // namespace
}  // namespace unpile
