// The cloud a scene file names: read relative to the scene's folder, turned into
// the internal z-up frame, the rays without a return left out.
#include <unpile/core/error.hpp>
#include <unpile/core/random.hpp>
#include <unpile/sensing/scene_cloud.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace unpile {
namespace {

TEST(CloudInWorld, TheFilesUpBecomesPlusZ) {
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/io/yup_scene.json");
  const Vec3List points = cloudInWorld(doc, {{0.0f, 2.0f, 0.0f, 3}, {1.0f, 0.0f, 0.0f, 0}});
  EXPECT_TRUE(points[0].isApprox(Vec3(0, 0, 2), 1e-12));  // the file's y (up) is our z
  EXPECT_NEAR(points[1].norm(), 1.0, 1e-12);              // a rotation
  EXPECT_NEAR(points[1].z(), 0.0, 1e-12);                 // horizontal stays horizontal
}

// DbafCloud bins a file's points by rotatedX and stores rotatedPoint: the two
// must agree to the bit, or a point would land in another slab than the list's.
TEST(RotatedPoint, ItsXAloneHasTheSameBits) {
  Random random(5);
  for (int r = 0; r < 200; ++r) {
    const Mat3 R = random.rotation().toRotationMatrix();
    for (int k = 0; k < 500; ++k) {
      const LabelledPoint p{static_cast<float>(random.uniform(-20, 20)), static_cast<float>(random.uniform(-20, 20)),
                            static_cast<float>(random.uniform(-20, 20)), 0};
      ASSERT_EQ(rotatedX(R, p), rotatedPoint(R, p).x()) << r << " " << k;
    }
  }
}

TEST(ReadSceneCloud, ReadsTheNamedFileBesideTheSceneWithoutMissingReturns) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("unpile_scene_cloud_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scans");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::ofstream(dir / "scans" / "c.ply", std::ios::binary)
      << encodeCloud({{0.5f, 0.25f, 1.0f, 0}, {nan, nan, nan, 0}, {-1.0f, 2.0f, 0.125f, 1}}, CloudFormat::ply, true);
  const nlohmann::json objects = nlohmann::json::array(
      {{{"id", "a"}, {"shape", {{"type", "box"}, {"size", {0.1, 0.1, 0.1}}}}, {"pose", {{"position", {0, 0, 0}}}}}});
  const std::string name = (dir / "scene.json").string();

  const std::optional<Vec3List> cloud =
      readSceneCloud(parseScene({{"objects", objects}, {"cloud", "scans/c.ply"}}, name));
  ASSERT_TRUE(cloud.has_value());
  ASSERT_EQ(cloud->size(), 2u);  // the ray without a return is left out
  EXPECT_EQ((*cloud)[0], Vec3(0.5, 0.25, 1.0));
  EXPECT_EQ((*cloud)[1], Vec3(-1.0, 2.0, 0.125));

  EXPECT_FALSE(readSceneCloud(parseScene({{"objects", objects}}, name)).has_value());
  try {
    readSceneCloud(parseScene({{"objects", objects}, {"cloud", "scans/none.ply"}}, name));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(name + ": field 'cloud': no such file", 0), 0u) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace unpile
