// The analysis on physics-settled piles (tests/data/settled, made by `unpile
// generate ... --seed 5`): the regional certificates give exactly the answers of
// one LP per component, verdict by verdict and support set by support set; parts
// of a pile that do not touch do not change each other's answers; and a carton
// that only friction across vertical contacts can hold stands by default.
#include <unpile/io/scene_io.hpp>
#include <unpile/statics/support.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace unpile {
namespace {

const char* const kPiles[] = {"box50.json", "cylinder40.json", "barrel40.json", "mix50.json"};

Scene settledPile(const std::string& name) {
  return readScene(std::string(UNPILE_TEST_DATA) + "/settled/" + name).scene;
}

SupportReport analyze(const Scene& scene, bool regional,
                      StaticsOptions::FailureScope scope = StaticsOptions::FailureScope::kComponent) {
  SupportOptions options;
  options.statics.regional_certificates = regional;
  options.statics.failure_scope = scope;
  options.threads = 1;
  return analyzeSupport(scene, findContacts(scene), options);
}

void expectSameReport(const SupportReport& a, const SupportReport& b) {
  EXPECT_EQ(a.equilibrium, b.equilibrium);
  EXPECT_EQ(a.side_friction, b.side_friction);
  EXPECT_EQ(a.unstable, b.unstable);
  EXPECT_EQ(a.undetermined, b.undetermined);
  EXPECT_EQ(a.supports, b.supports);
}

// SupportOptions::first_mover_only, as plans ask: the same safe removals as
// the whole cascade, and for each unsafe one a single object of its support set.
TEST(SettledPiles, FirstMoverOnlyFindsTheSameSafeRemovals) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    const std::vector<Contact> contacts = findContacts(scene);
    SupportOptions options;
    options.threads = 1;
    const SupportReport whole = analyzeSupport(scene, contacts, options);
    options.first_mover_only = true;
    const SupportReport first = analyzeSupport(scene, contacts, options);
    EXPECT_EQ(first.equilibrium, whole.equilibrium);
    EXPECT_EQ(first.undetermined, whole.undetermined);
    int unsafe = 0;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      if (whole.supports[i].empty()) {
        EXPECT_TRUE(first.supports[i].empty()) << scene.objects[i].id;
        continue;
      }
      ++unsafe;
      ASSERT_EQ(first.supports[i].size(), 1u) << scene.objects[i].id;
      EXPECT_TRUE(std::binary_search(whole.supports[i].begin(), whole.supports[i].end(), first.supports[i][0]));
    }
    EXPECT_GT(unsafe, 3);
    EXPECT_LT(first.lps.plain + first.lps.regional + first.lps.residual,
              whole.lps.plain + whole.lps.regional + whole.lps.residual);
  }
}

// A single removal: the pile's movable objects but z, free, and z gone.
struct Removal {
  std::vector<int> rest;
  std::vector<char> removed;
};
Removal removalOf(const Scene& scene, int z) {
  Removal r{{}, std::vector<char>(scene.objects.size(), 0)};
  for (int i : scene.movableObjects())
    if (i != z) r.rest.push_back(i);
  r.removed[z] = 1;
  return r;
}

// Two solvers of a pile with side friction: the default (certificates) and the
// plain one (every query one LP), whose verdicts the default must give.
struct SolverPair {
  explicit SolverPair(const Scene& scene) : contacts(findContacts(scene)) {
    StaticsOptions side;
    side.side_friction = true;
    StaticsOptions plain_options = side;
    plain_options.regional_certificates = false;
    regional = std::make_unique<EquilibriumSolver>(scene, contacts, side);
    plain = std::make_unique<EquilibriumSolver>(scene, contacts, plain_options);
  }
  std::vector<Contact> contacts;
  std::unique_ptr<EquilibriumSolver> regional, plain;
};

// Every support set of the default (regional) analysis equals that of the plain
// one, and the regional path did run: each pile is one component of 8 or more.
TEST(SettledPiles, RegionalCertificatesGiveThePlainAnswers) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    const SupportReport regional = analyze(scene, true), plain = analyze(scene, false);
    expectSameReport(regional, plain);
    EXPECT_GT(regional.lps.regional, 0);
    EXPECT_EQ(plain.lps.regional, 0);
    EXPECT_LT(regional.lps.columns, plain.lps.columns) << "the regions should be smaller LPs";
  }
}

// Likewise with the failures taken from the nearest region.
TEST(SettledPiles, RegionalCertificatesGiveThePlainAnswersWithNearestFailures) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    expectSameReport(analyze(scene, true, StaticsOptions::FailureScope::kNearest),
                     analyze(scene, false, StaticsOptions::FailureScope::kNearest));
  }
}

// Verdict by verdict: with one object removed and every other movable object
// free, the regional answer (from the reference of the whole pile) is the plain
// one, whether the rest stands or not.
TEST(SettledPiles, EachRemovalVerdictMatchesTheWholeLp) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    const SolverPair solvers(scene);
    EquilibriumSolver& regional = *solvers.regional;
    const EquilibriumSolver& plain = *solvers.plain;
    const std::vector<int> movable = scene.movableObjects();
    if (!regional.setReference(movable, std::vector<char>(scene.objects.size(), 0))) continue;  // it does not stand
    int falls = 0;
    for (int z : movable) {
      const Removal r = removalOf(scene, z);
      const bool stands = plain.canStand(r.rest, r.removed);
      EXPECT_EQ(regional.canStand(r.rest, r.removed), stands) << "without " << scene.objects[z].id;
      falls += !stands;
    }
    EXPECT_GT(falls, 0) << "some removal should make the rest fail";
  }
}

// The barrier (StaticsOptions::barrier_rows = 0: every LP) and the dual simplex
// (none) give the same verdict for the rest of the pile without each object,
// and for each of its neighbours alone, the others held: LPs of every size.
TEST(SettledPiles, TheBarrierGivesTheDualSimplexVerdicts) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    const std::vector<Contact> contacts = findContacts(scene);
    StaticsOptions barrier_options, dual_options;
    barrier_options.side_friction = dual_options.side_friction = true;
    barrier_options.regional_certificates = dual_options.regional_certificates = false;
    barrier_options.barrier_rows = 0;
    dual_options.barrier_rows = std::numeric_limits<int>::max();
    const EquilibriumSolver barrier(scene, contacts, barrier_options), dual(scene, contacts, dual_options);
    int falls = 0;
    for (int z : scene.movableObjects()) {
      const Removal r = removalOf(scene, z);
      const bool stands = dual.canStand(r.rest, r.removed);
      EXPECT_EQ(barrier.canStand(r.rest, r.removed), stands) << "without " << scene.objects[z].id;
      falls += !stands;
      for (int k : dual.contactsOf()[z]) {
        const int x = contacts[k].a == z ? contacts[k].b : contacts[k].a;
        if (scene.objects[x].is_static) continue;
        EXPECT_EQ(barrier.canStand({x}, r.removed), dual.canStand({x}, r.removed))
            << scene.objects[x].id << " without " << scene.objects[z].id;
      }
    }
    EXPECT_GT(falls, 0) << "some removal should make the rest fail";
    EXPECT_EQ(barrier.lpCounts().failed + dual.lpCounts().failed, 0);
  }
}

// A plan's step: the reference moved on past a removal that moves nothing (by
// a region, not the whole LP) still gives the plain verdict for every further
// removal. A wrong reference would make "stands" certificates lie.
TEST(SettledPiles, AdvancedReferenceGivesThePlainVerdicts) {
  for (const char* name : kPiles) {
    SCOPED_TRACE(name);
    const Scene scene = settledPile(name);
    const SolverPair solvers(scene);
    EquilibriumSolver& regional = *solvers.regional;
    const EquilibriumSolver& plain = *solvers.plain;
    const int n = static_cast<int>(scene.objects.size());
    const std::vector<int> movable = scene.movableObjects();
    if (!regional.setReference(movable, std::vector<char>(n, 0))) continue;
    auto without = [&](const std::vector<char>& removed) {
      std::vector<int> rest;
      for (int i : movable)
        if (!removed[i]) rest.push_back(i);
      return rest;
    };
    std::vector<char> taken(n, 0);
    int steps = 0;
    for (int z : movable) {  // take three removals that move nothing, one after the other
      std::vector<char> removed = taken;
      removed[z] = 1;
      if (steps == 3 || !plain.canStand(without(removed), removed)) continue;
      taken = removed;
      ASSERT_TRUE(regional.advanceReference(without(taken), taken));
      ++steps;
    }
    EXPECT_EQ(steps, 3);
    EXPECT_LT(regional.lpCounts().plain, 1 + steps) << "some step should have moved on by a region";
    int falls = 0;
    for (int z : movable) {
      if (taken[z]) continue;
      std::vector<char> removed = taken;
      removed[z] = 1;
      const bool stands = plain.canStand(without(removed), removed);
      EXPECT_EQ(regional.canStand(without(removed), removed), stands) << "without " << scene.objects[z].id;
      falls += !stands;
    }
    EXPECT_GT(falls, 0);
  }
}

// Two copies of a pile, 20 m apart: each object's answers are those of the pile
// alone. Nothing done about one part changes the other.
TEST(SettledPiles, UnconnectedPartsDoNotChangeEachOther) {
  const Scene one = settledPile("box50.json");
  Scene two = one;
  for (const SceneObject& o : one.objects) {
    SceneObject copy = o;
    copy.id += "_copy";
    copy.X_WO.pretranslate(Vec3(20.0, 0.0, 0.0));
    two.objects.push_back(copy);
  }
  const SupportReport alone = analyze(one, true), both = analyze(two, true);
  const int n = static_cast<int>(one.objects.size());
  for (int i = 0; i < n; ++i) {
    std::vector<int> shifted;
    for (int x : alone.supports[i]) shifted.push_back(x + n);
    EXPECT_EQ(both.supports[i], alone.supports[i]) << one.objects[i].id;
    EXPECT_EQ(both.supports[i + n], shifted) << one.objects[i].id << "_copy";
  }
  EXPECT_EQ(both.equilibrium, alone.equilibrium);
}

// A carton wedged between two walls, clear of the floor: only friction across
// the two vertical contacts can hold it. The thesis' model (no friction there)
// finds it cannot stand; the default notices the pile cannot stand without
// side friction and answers with it, and says so.
TEST(SettledPiles, CartonHeldOnlyBySideFrictionStandsByDefault) {
  Scene scene;
  scene.objects = {test::box("floor", {2, 2, 0.1}, {0, 0, -0.05}, true),
                   test::box("left", {0.1, 1, 1}, {-0.25, 0, 0.5}, true),
                   test::box("right", {0.1, 1, 1}, {0.25, 0, 0.5}, true),
                   test::box("carton", {0.4, 0.4, 0.3}, {0, 0, 0.5})};
  for (SceneObject& o : scene.objects) o.friction = 0.5;
  const std::vector<Contact> contacts = findContacts(scene);
  SupportOptions thesis;
  thesis.side_friction_when_needed = false;
  const SupportReport strict = analyzeSupport(scene, contacts, thesis);
  EXPECT_FALSE(strict.equilibrium);
  EXPECT_FALSE(strict.side_friction);
  EXPECT_EQ(strict.unstable, std::vector<int>{3});

  const SupportReport report = analyzeSupport(scene, contacts);
  EXPECT_TRUE(report.equilibrium);
  EXPECT_TRUE(report.side_friction);
  EXPECT_TRUE(report.side_friction_automatic);
  EXPECT_TRUE(report.unstable.empty());
  // Either wall alone is not enough: each supports the carton.
  EXPECT_EQ(report.supports[1], std::vector<int>{3});
  EXPECT_EQ(report.supports[2], std::vector<int>{3});
}

// A pile that stands in the thesis' model keeps the thesis' model; one that
// needs side friction gets it. Both stand, as physics had them.
TEST(SettledPiles, TheThesisModelIsKeptWhereThePileStandsWithIt) {
  const SupportReport mix = analyze(settledPile("mix50.json"), true);
  EXPECT_TRUE(mix.equilibrium);
  EXPECT_FALSE(mix.side_friction);
  EXPECT_FALSE(mix.side_friction_automatic);
  const SupportReport box = analyze(settledPile("box50.json"), true);
  EXPECT_TRUE(box.equilibrium);
  EXPECT_TRUE(box.side_friction);
  EXPECT_TRUE(box.side_friction_automatic);
}

}  // namespace
}  // namespace unpile
