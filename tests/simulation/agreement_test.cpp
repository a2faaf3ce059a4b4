// Agreement of the analysis with the oracle: the confusion counts per removal
// and per ordered pair, the listed disagreements, merging reports.
#include <unpile/simulation/agreement.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <map>
#include <string>
#include <vector>

namespace unpile {
namespace {

using test::box;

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
  EXPECT_DOUBLE_EQ(*c.accuracy(), 0.6);
  EXPECT_DOUBLE_EQ(*c.precision(), 0.5);
  EXPECT_DOUBLE_EQ(*c.recall(), 0.5);
}

// 0/0 is undefined, not perfect: nothing counted, nothing predicted positive,
// nothing to find.
TEST(Confusion, RatesOfNothingAreUndefined) {
  EXPECT_FALSE(Confusion{}.accuracy());
  Confusion negatives;  // all negative: no precision, no recall
  negatives.add(false, false);
  EXPECT_DOUBLE_EQ(*negatives.accuracy(), 1.0);
  EXPECT_FALSE(negatives.precision());
  EXPECT_FALSE(negatives.recall());
  Confusion missed;  // nothing predicted, something to find: recall 0, precision undefined
  missed.add(false, true);
  EXPECT_FALSE(missed.precision());
  EXPECT_DOUBLE_EQ(*missed.recall(), 0.0);
  Confusion alarm;  // predicted, nothing to find: precision 0, recall undefined
  alarm.add(true, false);
  EXPECT_DOUBLE_EQ(*alarm.precision(), 0.0);
  EXPECT_FALSE(alarm.recall());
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

// An undetermined object is not called safe: its removal counts as "unsafe",
// though it supports nothing.
TEST(Agreement, UndeterminedRemovalIsUnsafe) {
  const Scene s = threeBoxes();
  SceneAnalysis cascade = analysisWith({{}, {}, {}});
  cascade.decision.objects[2].determined = false;  // C
  const PileAgreement p = comparePile("pile.json", "box", s, cascade, cascade, oracleWith({{}, {}, {}}));
  EXPECT_EQ(p.cascade.removal.fp, 1);
  EXPECT_EQ(p.cascade.removal.tn, 2);
  EXPECT_EQ(p.cascade.pair.fp, 0);
}

TEST(Agreement, MissedRemovalIsAFalseNegative) {
  const Scene s = threeBoxes();
  const SceneAnalysis none = analysisWith({{}, {}, {}});
  const PileAgreement p = comparePile("p", "-", s, none, none, oracleWith({{2}, {}, {1}}));
  EXPECT_EQ(p.local.removal.fn, 2);
  EXPECT_EQ(p.local.removal.tn, 1);
  EXPECT_EQ(p.local.pair.fn, 2);
  EXPECT_DOUBLE_EQ(*p.local.removal.recall(), 0.0);
}

// Removal outcomes with each object's deviation from the control run.
RemovalOutcome removal(int removed, std::vector<int> moved, std::vector<double> translation,
                       std::vector<double> rotation_deg) {
  RemovalOutcome o;
  o.removed = removed;
  o.moved = std::move(moved);
  o.translation = std::move(translation);
  o.rotation_deg = std::move(rotation_deg);
  return o;
}

Contact touch(int a, int b) {
  Contact c;
  c.a = a;
  c.b = b;
  return c;
}

std::map<std::string, DisagreementCause> causesOf(const AnalysisAgreement& a) {
  std::map<std::string, DisagreementCause> causes;
  for (const Disagreement& d : a.disagreements)
    for (const PairDisagreement& p : d.pairs) causes[d.removed + ">" + p.id] = p.cause;
  return causes;
}

TEST(Agreement, SortsDisagreementsByCause) {
  const Scene s = threeBoxes();  // B rests on A; A and C on the floor
  SceneAnalysis local = analysisWith({{3}, {}, {}});
  local.contacts = {touch(1, 0), touch(2, 1), touch(3, 0)};
  OracleResult oracle;
  oracle.removals = {removal(1, {2}, {0, 0, 0.5, 0.015}, {0, 0, 30, 0}),   // B falls off; C crept
                     removal(2, {3}, {0, 0, 0, 0.3}, {0, 0, 0, 20}),       // C, far away, moved a lot
                     removal(3, {1}, {0, 0.03, 0, 0}, {0, 1, 0, 0})};      // A pushed by 3 cm
  const AnalysisAgreement a = comparePile("p", "box", s, local, local, oracle).local;
  const std::map<std::string, DisagreementCause> expected = {{"A>B", DisagreementCause::kHeldByAnalysis},
                                                             {"A>C", DisagreementCause::kCrept},
                                                             {"B>C", DisagreementCause::kKnockedOver},
                                                             {"C>A", DisagreementCause::kNudged}};
  EXPECT_EQ(causesOf(a), expected);

  // The same pile when the analysis finds B unable to rest as given.
  local.support.equilibrium = false;
  local.support.unstable = {2};
  const AnalysisAgreement u = comparePile("p", "box", s, local, local, oracle).local;
  EXPECT_EQ(causesOf(u).at("A>B"), DisagreementCause::kUnstableAsGiven);
  EXPECT_EQ(u.unstable, std::vector<std::string>{"B"});
  EXPECT_EQ(causesOf(u).at("C>A"), DisagreementCause::kNudged);

  const nlohmann::json j = agreementJson({comparePile("p", "box", s, local, local, oracle)});
  EXPECT_EQ(j["total"]["local"]["pair_disagreements_by_cause"]["unstable_as_given"], 1);
  EXPECT_EQ(j["total"]["local"]["pair_disagreements_by_cause"]["knocked_over"], 1);
  EXPECT_EQ(agreementJson(agreementFromJson(j)).dump(), j.dump());  // causes survive a merge
}

TEST(Agreement, FalseAlarmThatStayedPut) {
  const Scene s = threeBoxes();
  const SceneAnalysis local = analysisWith({{}, {}, {1}});  // "removing C drops A"
  OracleResult oracle;
  oracle.removals = {removal(1, {}, {0, 0, 0, 0}, {0, 0, 0, 0}), removal(2, {}, {0, 0, 0, 0}, {0, 0, 0, 0}),
                     removal(3, {}, {0, 0.001, 0, 0}, {0, 0.2, 0, 0})};
  const AnalysisAgreement a = comparePile("p", "box", s, local, local, oracle).local;
  EXPECT_EQ(causesOf(a), (std::map<std::string, DisagreementCause>{{"C>A", DisagreementCause::kStayed}}));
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
