// Physics-settled piles: same seed same bytes, settled and at rest, little
// inter-penetration, the shapes and materials the options ask for.
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/overlaps.hpp>
#include <unpile/simulation/generate.hpp>

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

namespace unpile {
namespace {

GenerateOptions small(PileKind kind, int objects, std::uint64_t seed) {
  GenerateOptions o;
  o.kind = kind;
  o.objects = objects;
  o.seed = seed;
  return o;
}

TEST(Generate, SameSeedGivesTheSameBytes) {
  const GeneratedPile a = generatePile(small(PileKind::kBox, 10, 42));
  const GeneratedPile b = generatePile(small(PileKind::kBox, 10, 42));
  EXPECT_EQ(a.json.dump(2), b.json.dump(2));
  const GeneratedPile c = generatePile(small(PileKind::kBox, 10, 43));
  EXPECT_NE(a.json["objects"].dump(), c.json["objects"].dump());
}

TEST(Generate, TenBoxesSettleWithoutInterPenetration) {
  const GeneratedPile pile = generatePile(small(PileKind::kBox, 10, 5));
  EXPECT_TRUE(pile.stats.settled);
  EXPECT_TRUE(pile.json["generation"]["settling"]["settled"].get<bool>());
  EXPECT_TRUE(pile.stats.lost.empty());
  EXPECT_EQ(pile.scene.movableCount(), 10);
  // Bullet leaves sub-millimetre overlaps (split impulse, margin 0); a few mm would be a failure.
  double deepest = 0.0;
  for (const PairOverlap& p : findOverlaps(pile.scene)) deepest = std::max(deepest, p.penetration.depth);
  EXPECT_LT(deepest, 0.003);
  EXPECT_DOUBLE_EQ(deepest, pile.stats.max_penetration);
  // At rest by the named thresholds...
  EXPECT_LT(pile.stats.max_linear_speed, GenerateOptions{}.rest.linear_speed);
  EXPECT_LT(pile.stats.max_angular_speed_deg, GenerateOptions{}.rest.angular_speed_deg);
  // ...and the scene as written stays put when simulated again from rest.
  std::vector<BodyMaterial> materials;
  for (const SceneObject& o : pile.scene.objects) materials.push_back(nominalMaterial(o));
  PhysicsWorld world(pile.scene, materials);
  world.reset();
  world.step(240);
  for (int i = 0; i < world.objectCount(); ++i) {
    if (pile.scene.objects[i].is_static) continue;
    EXPECT_LT((world.pose(i).translation() - pile.scene.objects[i].X_WO.translation()).norm(), 0.01)
        << pile.scene.objects[i].id;
  }
}

TEST(Generate, WritesPrimitivesTrueMaterialsAndParameters) {
  GenerateOptions o = small(PileKind::kMix, 9, 3);
  o.mass = {10.0, 20.0};
  o.friction = {0.5, 0.6};
  const GeneratedPile pile = generatePile(o);
  std::map<std::string, int> types;
  std::set<std::string> ids;
  for (const nlohmann::json& e : pile.json["objects"]) {
    ASSERT_FALSE(e.contains("static") && e["static"].get<bool>() && e["id"] != "ground") << e.dump();
    if (e["id"] == "ground") continue;
    ids.insert(e["id"].get<std::string>());
    const std::string type = e["shape"]["type"].get<std::string>();
    ++types[type];
    if (type != "box") {
      EXPECT_EQ(e["shape"]["segments"].get<int>(), 36);
    }
    ASSERT_TRUE(e["mass"].is_number());
    EXPECT_GE(e["mass"].get<double>(), 10.0);
    EXPECT_LE(e["mass"].get<double>(), 20.0);
    EXPECT_GE(e["friction"].get<double>(), 0.5);
    EXPECT_LE(e["friction"].get<double>(), 0.6);
  }
  EXPECT_EQ(types["box"], 3);
  EXPECT_EQ(types["cylinder"], 3);
  EXPECT_EQ(types["barrel"], 3);
  EXPECT_EQ(ids, (std::set<std::string>{"B1", "B2", "B3", "C1", "C2", "C3", "D1", "D2", "D3"}));
  const nlohmann::json& g = pile.json["generation"];
  EXPECT_EQ(g["kind"], "mix");
  EXPECT_EQ(g["seed"], 3);
  EXPECT_EQ(g["objects"], 9);
  EXPECT_EQ(g["container"], "iso20");
  EXPECT_EQ(g["mass"], nlohmann::json({10.0, 20.0}));
  EXPECT_EQ(pile.json["container"]["type"], "iso20");
  // Masses in the scene are single values: min == max.
  for (const SceneObject& s : pile.scene.objects) {
    if (!s.is_static) {
      EXPECT_EQ(s.mass_min, s.mass_max);
    }
  }
  // Everything is inside the container or on the ground in front of its door.
  for (const SceneObject& s : pile.scene.objects) {
    if (s.is_static) continue;
    const Vec3 c = s.centreOfMass();
    EXPECT_GT(c.z(), -0.2);
    EXPECT_LT(c.z(), 2.393);
    EXPECT_LT(std::abs(c.y()), 1.176 + 6.0);
  }
}

TEST(Generate, FloorAndPallet) {
  for (PileBase base : {PileBase::kFloor, PileBase::kPallet}) {
    GenerateOptions o = small(PileKind::kBox, 4, 11);
    o.base = base;
    const GeneratedPile pile = generatePile(o);
    EXPECT_FALSE(pile.json.contains("container"));
    EXPECT_TRUE(pile.scene.find("floor").has_value());
    EXPECT_EQ(pile.scene.find("pallet").has_value(), base == PileBase::kPallet);
    EXPECT_EQ(pile.scene.movableCount() + static_cast<int>(pile.stats.lost.size()), 4);
    EXPECT_TRUE(pile.stats.settled);
  }
}

TEST(Generate, RejectsNonsense) {
  GenerateOptions o = small(PileKind::kBox, 10, 1);
  o.mass = {5, 1};
  EXPECT_THROW(generatePile(o), std::invalid_argument);
  o = small(PileKind::kBox, 0, 1);
  EXPECT_THROW(generatePile(o), std::invalid_argument);
  o = small(PileKind::kBarrel, 3, 1);
  o.barrel_bulge = {0.9, 1.1};
  EXPECT_THROW(generatePile(o), std::invalid_argument);
  EXPECT_THROW(pileKindFromString("sphere"), std::invalid_argument);
  EXPECT_EQ(pileKindFromString("barrel"), PileKind::kBarrel);
}

TEST(Generate, TooManyObjectsDoNotFitUnderTheCeiling) {
  GenerateOptions o = small(PileKind::kBox, 400, 1);
  o.box_side = {0.9, 1.0};
  o.batch_time = 0.5;
  EXPECT_THROW(generatePile(o), std::runtime_error);
}

}  // namespace
}  // namespace unpile
