// Pose refinement (thesis §4.2): A* (Algorithm 4.2), depth-limited search
// (Algorithm 4.3) and unpile's sequential LP, on hand-built configurations with
// known answers and on perturbed stacked piles.
#include <unpile/geometry/sat.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/perturb.hpp>
#include <unpile/refine/refine.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/scene/overlaps.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

constexpr RefineMethod kAllMethods[] = {RefineMethod::kAStar, RefineMethod::kDls, RefineMethod::kSlp};

using test::box;

RefineOptions withMethod(RefineMethod method) {
  RefineOptions options;
  options.method = method;
  return options;
}

// The deepest inter-penetration of any pair that is not static-static, by an
// all-pairs loop over the object-level SAT query (independent of findOverlaps and
// its broad phase).
double deepestPair(const Scene& scene, const std::vector<Vec3>& translations) {
  const Scene moved = applyTranslations(scene, translations);
  double deepest = 0.0;
  for (size_t a = 0; a < moved.objects.size(); ++a)
    for (size_t b = a + 1; b < moved.objects.size(); ++b) {
      if (moved.objects[a].is_static && moved.objects[b].is_static) continue;
      const Penetration p = penetration(moved.objects[a].shape, moved.objects[a].X_WO, moved.objects[b].shape,
                                        moved.objects[b].X_WO, SatMode::kAllAxes);
      deepest = std::max(deepest, p.depth);
    }
  return deepest;
}

double totalDepth(const Scene& scene, const std::vector<Vec3>& translations = {}) {
  double total = 0.0;
  for (const PairOverlap& o : findOverlaps(scene, translations)) total += o.penetration.depth;
  return total;
}

void expectStaticUnmoved(const Scene& scene, const RefineResult& result) {
  ASSERT_EQ(result.translations.size(), scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].is_static) {
      EXPECT_EQ(result.translations[i].x(), 0.0) << scene.objects[i].id;
      EXPECT_EQ(result.translations[i].y(), 0.0) << scene.objects[i].id;
      EXPECT_EQ(result.translations[i].z(), 0.0) << scene.objects[i].id;
    }
}

Scene noisyPile(int boxes, std::uint64_t seed) {
  return perturb(stackedBoxPile({.boxes = boxes, .seed = seed}), {.seed = seed + 100});
}

// ---------------------------------------------------------------------------
// (a) The toy configuration of thesis Figure 4.2, with unit cubes along x:
//   W (static) x in [-1, 0], A [0, 1], B [0.875, 1.875], C [1.9375, 2.9375].
// A and B overlap by 1/8 along x (their MTV; along y and z the overlap is 1).
// Moving A by the MTV (-x) runs it 1/8 into W, whose only action moves A back to
// the start (s2 of the figure); moving B by -MTV (+x) runs it 1/16 into C (s3),
// and moving C by +1/16 reaches the goal s4. Hand-derived answer: B by +1/8 and
// C by +1/16 along x; W and A stay. It is also the least total translation,
// so the LP must find it too (all numbers are dyadic, so A*/DLS are exact).
Scene figure42() {
  Scene s;
  s.objects.push_back(box("W", Vec3::Ones(), {-0.5, 0, 0}, true));
  s.objects.push_back(box("A", Vec3::Ones(), {0.5, 0, 0}));
  s.objects.push_back(box("B", Vec3::Ones(), {1.375, 0, 0}));
  s.objects.push_back(box("C", Vec3::Ones(), {2.4375, 0, 0}));
  return s;
}

TEST(RefineFigure42, InitialStateHasOnlyTheAbOverlap) {
  const std::vector<PairOverlap> overlaps = findOverlaps(figure42());
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_EQ(overlaps[0].a, 1);
  EXPECT_EQ(overlaps[0].b, 2);
  EXPECT_DOUBLE_EQ(overlaps[0].penetration.depth, 0.125);
  EXPECT_NEAR(overlaps[0].penetration.normal.x(), -1.0, 1e-12);  // from B towards A
}

TEST(RefineFigure42, SearchesMoveBThenC) {
  const Scene scene = figure42();
  for (RefineMethod method : {RefineMethod::kAStar, RefineMethod::kDls}) {
    SCOPED_TRACE(toString(method));
    const RefineResult r = refine(scene, withMethod(method));
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.method, method);
    EXPECT_EQ(r.initial_overlaps, 1);
    EXPECT_EQ(r.remaining_overlaps, 0);
    EXPECT_EQ(r.remaining_depth, 0.0);
    expectStaticUnmoved(scene, r);
    EXPECT_EQ(r.translations[1], Vec3::Zero());  // A
    EXPECT_EQ(r.translations[2], Vec3(0.125, 0, 0));   // B
    EXPECT_EQ(r.translations[3], Vec3(0.0625, 0, 0));  // C
    EXPECT_DOUBLE_EQ(r.total_translation, 0.1875);
    // s1, s2, s3, s4 and nothing else: the back-move of s2 is never taken.
    EXPECT_LE(r.nodes, 4);
  }
}

TEST(RefineFigure42, LinearProgramFindsTheSameLeastTranslation) {
  const Scene scene = figure42();
  const RefineResult r = refine(scene, withMethod(RefineMethod::kSlp));
  EXPECT_TRUE(r.success);
  expectStaticUnmoved(scene, r);
  EXPECT_NEAR((r.translations[1] - Vec3::Zero()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.translations[2] - Vec3(0.125, 0, 0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.translations[3] - Vec3(0.0625, 0, 0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.total_translation, 0.1875, 1e-6);
  EXPECT_LE(deepestPair(scene, r.translations), 1e-6);
}

TEST(RefineFigure42, DepthLimitOfOneActionCannotReachTheGoal) {
  // (e) The goal is two actions deep: limit 1 is a cutoff, limit 2 succeeds.
  const Scene scene = figure42();
  RefineOptions options = withMethod(RefineMethod::kDls);
  options.max_depth = 1;
  const RefineResult shallow = refine(scene, options);
  EXPECT_FALSE(shallow.success);
  EXPECT_GT(shallow.remaining_overlaps, 0);
  EXPECT_LE(shallow.remaining_depth, 0.125);
  expectStaticUnmoved(scene, shallow);
  options.max_depth = 2;
  const RefineResult enough = refine(scene, options);
  EXPECT_TRUE(enough.success);
  EXPECT_EQ(enough.translations[2], Vec3(0.125, 0, 0));
  EXPECT_EQ(enough.translations[3], Vec3(0.0625, 0, 0));
}

TEST(Refine, SceneWithoutOverlapsIsLeftAlone) {
  Scene scene = figure42();
  scene.objects[2].X_WO.translation().y() = 1.0;  // B beside A and C, touching neither
  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    const RefineResult r = refine(scene, withMethod(method));
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.initial_overlaps, 0);
    EXPECT_EQ(r.total_translation, 0.0);
    for (const Vec3& t : r.translations) EXPECT_EQ(t, Vec3::Zero());
  }
}

// ---------------------------------------------------------------------------
// (b), (c) Perturbed stacked piles: every success is really free of
// inter-penetration, and the container never moves.
TEST(RefinePiles, SuccessMeansNoPairDeeperThanAMicrometre) {
  for (int boxes : {10, 20, 30}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Scene scene = noisyPile(boxes, seed);
      ASSERT_GT(findOverlaps(scene).size(), 0u) << "the noise should make neighbours inter-penetrate";
      for (RefineMethod method : kAllMethods) {
        SCOPED_TRACE(toString(method) + " N=" + std::to_string(boxes) + " seed=" + std::to_string(seed));
        RefineOptions options = withMethod(method);
        if (method == RefineMethod::kAStar) options.max_nodes = 300;  // keeps the test quick
        const RefineResult r = refine(scene, options);
        expectStaticUnmoved(scene, r);
        if (method == RefineMethod::kSlp) {
          EXPECT_TRUE(r.success);
        }
        if (r.success) {
          EXPECT_LE(deepestPair(scene, r.translations), 1e-6);
          EXPECT_EQ(r.remaining_overlaps, 0);
        } else {
          EXPECT_GT(r.remaining_overlaps, 0);
          EXPECT_GT(deepestPair(scene, r.translations), kOverlapTolerance);
        }
        double sum = 0.0;
        for (const Vec3& t : r.translations) sum += t.norm();
        EXPECT_NEAR(r.total_translation, sum, 1e-12);
      }
    }
  }
}

TEST(RefinePiles, StaticObjectsNeverMoveEvenWhenTheyOverlap) {
  // (c) Push boxes into the floor and a wall: only the boxes may give way.
  Scene scene = stackedBoxPile({.boxes = 12, .seed = 5});
  for (SceneObject& o : scene.objects) {
    if (o.is_static) continue;
    o.X_WO.translation().z() -= 0.04;  // into the floor (and the box below rises into it)
  }
  const int wall = *scene.find("wall_back");
  const int b1 = *scene.find("B1");
  scene.objects[b1].X_WO.translation().x() = Iso20::kLength;  // half into the back wall
  Scene copy = scene;
  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    const RefineResult r = refine(scene, withMethod(method));
    expectStaticUnmoved(scene, r);
    EXPECT_EQ(r.translations[wall], Vec3::Zero());
    if (r.success) {
      EXPECT_LE(deepestPair(scene, r.translations), 1e-6);
    }
  }
  // refine() takes the scene by const reference and leaves it as it was.
  for (size_t i = 0; i < scene.objects.size(); ++i)
    EXPECT_TRUE(scene.objects[i].X_WO.isApprox(copy.objects[i].X_WO, 0.0));
}

// ---------------------------------------------------------------------------
// (d) Node limits: the count is respected, a failure says so, and the state
// returned is no worse than the start.
TEST(RefineLimits, NodeLimitIsRespected) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Scene scene = noisyPile(30, seed);
    const double initial_depth = totalDepth(scene);
    for (RefineMethod method : kAllMethods) {
      SCOPED_TRACE(toString(method) + " seed=" + std::to_string(seed));
      RefineOptions options = withMethod(method);
      options.max_nodes = 10;
      options.max_iterations = 1;  // the LP's counterpart of the node limit
      const RefineResult r = refine(scene, options);
      EXPECT_LE(r.nodes, method == RefineMethod::kSlp ? 1 : 10);
      EXPECT_GE(r.nodes, 1);
      expectStaticUnmoved(scene, r);
      EXPECT_EQ(r.remaining_overlaps > 0, !r.success);
      EXPECT_LE(r.remaining_depth, initial_depth + 1e-12);
      EXPECT_NEAR(r.remaining_depth, totalDepth(scene, r.translations), 1e-12);
    }
  }
}

TEST(RefineLimits, SearchesWithTenNodesCannotSolveAThirtyBoxPile) {
  const Scene scene = noisyPile(30, 1);
  ASSERT_GT(findOverlaps(scene).size(), 10u);  // each action resolves at most one pair
  for (RefineMethod method : {RefineMethod::kAStar, RefineMethod::kDls}) {
    SCOPED_TRACE(toString(method));
    RefineOptions options = withMethod(method);
    options.max_nodes = 10;
    const RefineResult r = refine(scene, options);
    EXPECT_FALSE(r.success);
    EXPECT_GT(r.remaining_overlaps, 0);
    EXPECT_LT(r.remaining_depth, totalDepth(scene));  // it did make progress
  }
}

TEST(RefineLimits, DepthLimitedSearchWithSmallLimitsDoesNotCrash) {
  // (e)
  const Scene scene = noisyPile(30, 2);
  const double initial_depth = totalDepth(scene);
  for (int depth : {0, 1, 2, 5}) {
    SCOPED_TRACE(depth);
    RefineOptions options = withMethod(RefineMethod::kDls);
    options.max_depth = depth;
    const RefineResult r = refine(scene, options);
    EXPECT_FALSE(r.success);  // 20+ overlapping pairs, at most `depth` actions
    EXPECT_GT(r.remaining_overlaps, 0);
    EXPECT_LE(r.remaining_depth, initial_depth);
    EXPECT_LE(r.nodes, options.max_nodes);
    expectStaticUnmoved(scene, r);
    if (depth == 0) {
      EXPECT_EQ(r.total_translation, 0.0);
    }
  }
}

// ---------------------------------------------------------------------------
// (f) A unit cube wedged between two static walls 0.875 m apart (large in y and
// z, so that every minimum translation is along x): no solution exists.
TEST(RefineImpossible, BoxWedgedBetweenStaticWallsFails) {
  Scene scene;
  scene.objects.push_back(box("wall_a", {10, 20, 20}, {-5.4375, 0, 0}, true));
  scene.objects.push_back(box("cube", Vec3::Ones(), Vec3::Zero()));
  scene.objects.push_back(box("wall_b", {10, 20, 20}, {5.4375, 0, 0}, true));
  ASSERT_EQ(findOverlaps(scene).size(), 2u);
  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    const RefineResult r = refine(scene, withMethod(method));
    EXPECT_FALSE(r.success);
    EXPECT_GT(r.remaining_overlaps, 0);
    EXPECT_LE(r.remaining_depth, 0.125 + 1e-9);
    EXPECT_EQ(r.translations[0], Vec3::Zero());
    EXPECT_EQ(r.translations[2], Vec3::Zero());
    EXPECT_LE(r.nodes, RefineOptions{}.max_nodes);
  }
}

// Two identical boxes at the same pose on a floor (a duplicated detection):
// every search separates them, and the floor stays.
TEST(RefineDegenerate, IdenticalBoxesAtOnePoseAreSeparated) {
  Scene scene;
  scene.objects.push_back(box("floor", {4, 4, 0.1}, {0, 0, -0.05}, true));
  scene.objects.push_back(box("a", {0.4, 0.4, 0.4}, {0, 0, 0.2}));
  scene.objects.push_back(box("twin", {0.4, 0.4, 0.4}, {0, 0, 0.2}));
  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    const RefineResult r = refine(scene, withMethod(method));
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.translations[0], Vec3::Zero());
    EXPECT_LE(deepestPair(scene, r.translations), kOverlapTolerance);
  }
}

// ---------------------------------------------------------------------------
// (g) A y-up scene gives the same answer as the same scene rotated to z up.
// R maps the z-up file frame to the y-up one: rotation by -90 degrees about x,
// (x, y, z) -> (x, z, -y).
TEST(RefineFrames, YUpSceneEqualsZUpScene) {
  const Scene pile = noisyPile(10, 4);
  nlohmann::json z_up = newSceneJson(pile, false);
  z_up["up"] = {0, 0, 1};
  const Quat R(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()));
  nlohmann::json y_up = z_up;
  y_up["up"] = {0, 1, 0};
  for (nlohmann::json& object : y_up["objects"]) {
    nlohmann::json& pose = object["pose"];
    const auto& p = pose["position"];
    const Vec3 p_S = R * Vec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    pose["position"] = {p_S.x(), p_S.y(), p_S.z()};
    Quat q = Quat::Identity();
    if (pose.contains("orientation")) {
      const auto& o = pose["orientation"];
      q = Quat(o[3].get<double>(), o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
    }
    ASSERT_FALSE(pose.contains("rpy"));
    const Quat q_S = R * q;
    pose["orientation"] = {q_S.x(), q_S.y(), q_S.z(), q_S.w()};
  }
  const SceneDocument doc_z = parseScene(z_up, "z_up.json");
  const SceneDocument doc_y = parseScene(y_up, "y_up.json");
  ASSERT_EQ(doc_z.scene.objects.size(), doc_y.scene.objects.size());
  ASSERT_GT(findOverlaps(doc_z.scene).size(), 0u);
  ASSERT_EQ(findOverlaps(doc_z.scene).size(), findOverlaps(doc_y.scene).size());

  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    RefineOptions options = withMethod(method);
    if (method == RefineMethod::kAStar) options.max_nodes = 500;
    const RefineResult rz = refine(doc_z.scene, options);
    const RefineResult ry = refine(doc_y.scene, options);
    EXPECT_EQ(rz.success, ry.success);
    EXPECT_NEAR(rz.total_translation, ry.total_translation, 1e-6);
    for (size_t k = 0; k < doc_z.object_of_entry.size(); ++k) {
      const int iz = doc_z.object_of_entry[k], iy = doc_y.object_of_entry[k];
      ASSERT_EQ(doc_z.scene.objects[iz].id, doc_y.scene.objects[iy].id);
      const Vec3 t_file_z = doc_z.q_IS.inverse() * rz.translations[iz];  // identity for z up
      const Vec3 t_file_y = doc_y.q_IS.inverse() * ry.translations[iy];
      EXPECT_LE((R * t_file_z - t_file_y).norm(), 1e-6) << doc_z.scene.objects[iz].id;
    }
  }
}

// ---------------------------------------------------------------------------
// (j) Determinism: same input, bit-identical translations.
TEST(RefineDeterminism, SameInputSameTranslations) {
  const Scene scene = noisyPile(20, 7);
  for (RefineMethod method : kAllMethods) {
    SCOPED_TRACE(toString(method));
    RefineOptions options = withMethod(method);
    if (method == RefineMethod::kAStar) options.max_nodes = 500;
    const RefineResult first = refine(scene, options);
    const Scene copy = scene;
    const RefineResult second = refine(copy, options);
    EXPECT_EQ(first.success, second.success);
    EXPECT_EQ(first.nodes, second.nodes);
    ASSERT_EQ(first.translations.size(), second.translations.size());
    for (size_t i = 0; i < first.translations.size(); ++i) EXPECT_EQ(first.translations[i], second.translations[i]);
    EXPECT_EQ(first.total_translation, second.total_translation);
  }
}

// The default tries DLS on few overlaps and keeps its answer when it is
// overlap-free (Figure 4.2: two moves for one pair), else answers with SLP (a
// noisy 30-box pile has more overlaps than DLS is tried on).
TEST(RefineAuto, DlsWhereItSucceedsAtOnceElseSlp) {
  const Scene toy = figure42();
  const RefineResult automatic = refine(toy), dls = refine(toy, withMethod(RefineMethod::kDls));
  EXPECT_TRUE(automatic.success);
  EXPECT_EQ(automatic.method, RefineMethod::kDls);
  EXPECT_EQ(automatic.translations, dls.translations);

  const Scene pile = noisyPile(30, 1);
  ASSERT_GT(findOverlaps(pile).size(), 16u);
  const RefineResult big = refine(pile), slp = refine(pile, withMethod(RefineMethod::kSlp));
  EXPECT_EQ(big.method, RefineMethod::kSlp);
  EXPECT_EQ(big.success, slp.success);
  EXPECT_EQ(big.translations, slp.translations);
}

TEST(RefineApi, MethodNamesRoundTrip) {
  for (RefineMethod method : kAllMethods) EXPECT_EQ(refineMethodFromString(toString(method)), method);
  EXPECT_THROW(refineMethodFromString("bfs"), std::invalid_argument);
  EXPECT_EQ(RefineOptions{}.method, RefineMethod::kAuto);
  EXPECT_EQ(refineMethodFromString("auto"), RefineMethod::kAuto);
  EXPECT_EQ(RefineOptions{}.max_nodes, 5000);
  EXPECT_EQ(RefineOptions{}.max_depth, 1000);
}

TEST(RefineApi, ApplyTranslationsMovesEachObject) {
  const Scene scene = figure42();
  std::vector<Vec3> t(scene.objects.size(), Vec3::Zero());
  t[2] = Vec3(0.125, -1, 2);
  const Scene moved = applyTranslations(scene, t);
  EXPECT_EQ(moved.objects[2].X_WO.translation(), Vec3(1.5, -1, 2));
  EXPECT_EQ(moved.objects[1].X_WO.translation(), scene.objects[1].X_WO.translation());
  EXPECT_TRUE(moved.objects[2].X_WO.linear().isApprox(scene.objects[2].X_WO.linear(), 0.0));
}

}  // namespace
}  // namespace unpile
