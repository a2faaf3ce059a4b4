// Invariances of the analysis (issue 13): the same answers, object by object and
// compared by id, after a rigid motion of the whole scene about the vertical
// axis, after a translation by kilometres, after reordering the objects and
// after relabelling them; the SAT and the contacts are symmetric in (A, B).
// On random stacked piles of every kind and on physics-settled piles.
#include <unpile/contacts/contacts.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/geometry/sat.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace unpile {
namespace {

struct NamedScene {
  std::string name;
  Scene scene;
};

std::vector<NamedScene> piles() {
  std::vector<NamedScene> out;
  for (const char* name : {"box50.json", "mix50.json"})
    out.push_back({name, readScene(std::string(UNPILE_TEST_DATA) + "/settled/" + name).scene});
  for (auto [kind, seed] : {std::pair{PileKind::kBox, 3u}, std::pair{PileKind::kMix, 7u}}) {
    StackedPileOptions o;
    o.kind = kind;
    o.seed = seed;
    o.boxes = 16;
    o.segments = 12;
    out.push_back({"stacked " + toString(kind) + " seed " + std::to_string(seed), stackedBoxPile(o)});
  }
  return out;
}

// What the analysis says, keyed by id so that it does not depend on order or frame.
struct Answers {
  bool equilibrium = true;
  std::set<std::string> unstable, undetermined, safest;
  // supporter, supported. Not `direct` (the supported one fails without the
  // supporter alone): one relation of mix50 flips it under a 37 degree turn, a
  // removal LP within rounding of feasible (docs/hardening.md).
  std::set<std::pair<std::string, std::string>> support;
  std::map<std::string, std::tuple<std::set<std::string>, int, bool>> objects;  // supports, cost, determined
  std::set<std::tuple<std::string, std::string, std::string>> contacts;  // a, b (sorted), type
};

Answers answers(const Scene& scene, const std::map<std::string, std::string>& rename = {}) {
  auto id = [&](const std::string& s) {
    const auto it = rename.find(s);
    return it == rename.end() ? s : it->second;
  };
  auto ids = [&](const std::vector<std::string>& v) {
    std::set<std::string> s;
    for (const std::string& x : v) s.insert(id(x));
    return s;
  };
  AnalysisOptions options;
  options.support.threads = 1;
  const SceneAnalysis a = analyzeScene(scene, options);
  Answers r;
  r.equilibrium = a.support.equilibrium;
  r.unstable = ids(a.support.unstable_ids);
  r.undetermined = ids(a.support.undetermined_ids);
  r.safest = ids(a.decision.safest_ids);
  for (const SupportRelation& s : a.support.support) r.support.insert({id(s.supporter_id), id(s.supported_id)});
  for (const ObjectDecision& o : a.decision.objects) r.objects[id(o.id)] = {ids(o.supports_ids), o.cost, o.determined};
  for (const Contact& c : a.contacts)
    r.contacts.insert({std::min(id(c.a_id), id(c.b_id)), std::max(id(c.a_id), id(c.b_id)), toString(c.type)});
  return r;
}

void expectSame(const Answers& a, const Answers& b) {
  EXPECT_EQ(a.equilibrium, b.equilibrium);
  EXPECT_EQ(a.unstable, b.unstable);
  EXPECT_EQ(a.undetermined, b.undetermined);
  EXPECT_EQ(a.safest, b.safest);
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.objects, b.objects);
  EXPECT_EQ(a.contacts, b.contacts);
}

Scene moved(const Scene& scene, const Isometry3& X_NW) {
  Scene out = scene;
  for (SceneObject& o : out.objects) o.X_WO = X_NW * o.X_WO;
  return out;
}

TEST(Invariance, RigidMotionAboutTheVerticalAxis) {
  for (const NamedScene& pile : piles()) {
    SCOPED_TRACE(pile.name);
    const Answers reference = answers(pile.scene);
    ASSERT_FALSE(reference.support.empty());  // a pile whose answers mean something
    for (double degrees : {90.0, 37.0, -151.0}) {
      SCOPED_TRACE(degrees);
      Isometry3 X = Isometry3::Identity();
      X.linear() = Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vec3::UnitZ()).toRotationMatrix();
      X.translation() = Vec3(1.5, -2.0, 0.25);
      expectSame(answers(moved(pile.scene, X)), reference);
    }
  }
}

TEST(Invariance, TranslationByKilometres) {
  for (const NamedScene& pile : piles()) {
    SCOPED_TRACE(pile.name);
    Isometry3 X = Isometry3::Identity();
    X.translation() = Vec3(4000.0, -2500.0, 1000.0);
    expectSame(answers(moved(pile.scene, X)), answers(pile.scene));
  }
}

TEST(Invariance, ReorderingTheObjects) {
  for (const NamedScene& pile : piles()) {
    SCOPED_TRACE(pile.name);
    for (unsigned seed : {1u, 2u}) {
      Scene shuffled = pile.scene;
      std::mt19937 random(seed);
      std::shuffle(shuffled.objects.begin(), shuffled.objects.end(), random);
      expectSame(answers(shuffled), answers(pile.scene));
    }
    Scene reversed = pile.scene;
    std::reverse(reversed.objects.begin(), reversed.objects.end());
    expectSame(answers(reversed), answers(pile.scene));
  }
}

TEST(Invariance, RelabellingTheObjects) {
  for (const NamedScene& pile : piles()) {
    SCOPED_TRACE(pile.name);
    // New ids that sort in the opposite order of the old ones.
    Scene relabelled = pile.scene;
    std::map<std::string, std::string> back;
    const int n = static_cast<int>(relabelled.objects.size());
    for (int i = 0; i < n; ++i) {
      const std::string id = "obj" + std::to_string(1000 + n - i);
      back[id] = relabelled.objects[i].id;
      relabelled.objects[i].id = id;
    }
    expectSame(answers(relabelled, back), answers(pile.scene));
  }
}

TEST(Invariance, SatAndContactsAreSymmetricInTheirTwoObjects) {
  for (const NamedScene& pile : piles()) {
    SCOPED_TRACE(pile.name);
    const std::vector<SceneObject>& objects = pile.scene.objects;
    int touching = 0;
    for (size_t a = 0; a < objects.size(); ++a)
      for (size_t b = a + 1; b < objects.size(); ++b) {
        const SceneObject &A = objects[a], &B = objects[b];
        if (!A.aabb().overlaps(B.aabb(), 0.01)) continue;
        const Penetration ab = penetration(A.shape, A.X_WO, B.shape, B.X_WO, SatMode::kAllAxes);
        const Penetration ba = penetration(B.shape, B.X_WO, A.shape, A.X_WO, SatMode::kAllAxes);
        EXPECT_NEAR(ab.depth, ba.depth, 1e-12) << A.id << " " << B.id;
        for (const ShapePart& pa : A.shape.parts())
          for (const ShapePart& pb : B.shape.parts()) {
            const auto cab = contactBetween(pa.hull, A.X_WO * pa.X_OP, pb.hull, B.X_WO * pb.X_OP);
            const auto cba = contactBetween(pb.hull, B.X_WO * pb.X_OP, pa.hull, A.X_WO * pa.X_OP);
            ASSERT_EQ(cab.has_value(), cba.has_value()) << A.id << " " << B.id;
            if (!cab) continue;
            ++touching;
            EXPECT_NEAR(cab->gap, cba->gap, 1e-12);
            EXPECT_EQ(cab->type, cba->type) << A.id << " " << B.id;
            EXPECT_EQ(cab->points.size(), cba->points.size()) << A.id << " " << B.id;
            EXPECT_LT((cab->normal + cba->normal).norm(), 1e-9) << A.id << " " << B.id;
          }
      }
    EXPECT_GT(touching, 10);
  }
}

}  // namespace
}  // namespace unpile
