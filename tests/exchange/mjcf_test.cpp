// MJCF export against MuJoCo itself (Debian libmujoco 2.2.2): the exported
// settled piles load, every body starts where the scene has it (pose, mass,
// centre of mass as MuJoCo computes them from the geoms), and after 1 s of
// simulation nothing of the settled box pile has moved more than the oracle's
// thresholds. (Piles of cylinders and barrels do move in MuJoCo 2.2: its
// mesh-mesh collisions, by libccd, give one contact point per pair, so a flat
// face rests on a single point; docs/format.md, "export".)
#include <unpile/exchange/exchange.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/simulation/oracle.hpp>

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>

namespace unpile {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using Model = std::unique_ptr<mjModel, ModelDeleter>;
using Data = std::unique_ptr<mjData, DataDeleter>;

Model loadMjcf(const std::string& xml, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << xml;
  char error[1000] = "";
  Model model(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  std::filesystem::remove(path);
  EXPECT_TRUE(model) << error;
  return model;
}

Vec3 vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }
Quat quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }  // MuJoCo: w x y z

// Loads the exported pile and checks its bodies against the scene; returns the model and its data at t = 0.
std::pair<Model, Data> loadedAsTheSceneHasIt(const SceneDocument& doc, const std::string& pile) {
  Model model = loadMjcf(toMjcf(doc.scene, pile), pile);
  if (!model) return {};
  EXPECT_EQ(model->nbody, doc.scene.movableCount() + 1);  // and the world body
  Data data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  int body = 0;
  for (int i : doc.scene.movableObjects()) {
    const SceneObject& o = doc.scene.objects[i];
    const int b = mj_name2id(model.get(), mjOBJ_BODY, o.id.c_str());
    EXPECT_EQ(b, ++body) << o.id;  // bodies in scene order, after the world body
    EXPECT_LT((vec(data->xpos + 3 * b) - o.X_WO.translation()).norm(), 1e-9) << o.id;
    EXPECT_LT(quat(data->xquat + 4 * b).angularDistance(Quat(o.X_WO.linear())), 1e-9) << o.id;
    EXPECT_NEAR(model->body_mass[b], exportedMass(o), 1e-9 * exportedMass(o)) << o.id;
    EXPECT_LT((vec(data->xipos + 3 * b) - o.centreOfMass()).norm(), 1e-6) << o.id;
  }
  return {std::move(model), std::move(data)};
}

SceneDocument settled(const std::string& pile) {
  return readScene(std::string(UNPILE_TEST_DATA) + "/settled/" + pile);
}

TEST(Mjcf, SettledBoxPileStaysAtRestInMujoco) {
  const SceneDocument doc = settled("box50.json");
  const auto [model, data] = loadedAsTheSceneHasIt(doc, "box50");
  ASSERT_TRUE(model);
  std::vector<Vec3> com0;  // per body, the world body's included
  std::vector<Quat> q0;
  for (int b = 0; b < model->nbody; ++b) {
    com0.push_back(vec(data->xipos + 3 * b));
    q0.push_back(quat(data->xquat + 4 * b));
  }
  const int steps = static_cast<int>(std::lround(1.0 / model->opt.timestep));
  for (int s = 0; s < steps; ++s) mj_step(model.get(), data.get());
  const OracleOptions oracle;
  double worst_translation = 0, worst_rotation_deg = 0;
  for (int b = 1; b < model->nbody; ++b) {
    worst_translation = std::max(worst_translation, (vec(data->xipos + 3 * b) - com0[b]).norm());
    worst_rotation_deg =
        std::max(worst_rotation_deg, quat(data->xquat + 4 * b).angularDistance(q0[b]) * 180 / std::numbers::pi);
  }
  EXPECT_LT(worst_translation, oracle.translation_threshold);
  EXPECT_LT(worst_rotation_deg, oracle.rotation_threshold_deg);
  EXPECT_LT(data->maxuse_con, model->nconmax);  // the exported contact room sufficed
  std::printf("box50 in MuJoCo, 1 s: largest move %.4f m, largest turn %.2f deg, contacts %d, rows %d\n", worst_translation,
              worst_rotation_deg, data->maxuse_con, data->maxuse_efc);
}

// Cylinders and barrels are meshes: MuJoCo's own hull of their vertices has the scene's mass and centre of mass.
TEST(Mjcf, SettledMixedPileOfMeshesLoadsAsTheSceneHasIt) {
  const auto [model, data] = loadedAsTheSceneHasIt(settled("mix50.json"), "mix50");
  ASSERT_TRUE(model);
  EXPECT_GT(model->nmesh, 0);
}

// Box sizes, the w-first quaternion and the friction priorities, read back from the model.
TEST(Mjcf, BoxesFrictionAndQuaternionOrderReadBack) {
  Scene scene;
  SceneObject floor;
  floor.id = "floor";
  floor.shape = Shape(ConvexPolyhedron::box({4, 4, 0.1}));
  floor.is_static = true;
  floor.friction = 0.9;
  floor.X_WO.translation() = Vec3(0, 0, -0.05);
  SceneObject box;
  box.id = "B<1>";
  box.shape = Shape(ConvexPolyhedron::box({0.6, 0.4, 0.2}));
  box.friction = 0.3;
  box.mass_min = 2;
  box.mass_max = 6;
  box.X_WO.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  box.X_WO.translation() = Vec3(0.1, 0.2, 0.3);
  scene.objects = {floor, box};
  const Model model = loadMjcf(toMjcf(scene, "two"), "two");
  ASSERT_TRUE(model);
  const int b = mj_name2id(model.get(), mjOBJ_BODY, "B<1>");
  ASSERT_EQ(b, 1);
  EXPECT_LT(quat(model->body_quat + 4 * b).angularDistance(Quat(box.X_WO.linear())), 1e-12);
  EXPECT_NEAR(model->body_mass[b], 4.0, 1e-12);
  const int g = mj_name2id(model.get(), mjOBJ_GEOM, "B<1>/0"), f = mj_name2id(model.get(), mjOBJ_GEOM, "floor/0");
  EXPECT_EQ(vec(model->geom_size + 3 * g), Vec3(0.3, 0.2, 0.1));
  EXPECT_EQ(vec(model->geom_size + 3 * f), Vec3(2, 2, 0.05));
  // The lower friction wins the contact: the box's geom has the higher priority.
  EXPECT_GT(model->geom_priority[g], model->geom_priority[f]);
  EXPECT_EQ(model->geom_friction[3 * g], 0.3);
}

}  // namespace
}  // namespace unpile
