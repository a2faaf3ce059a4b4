// `unpile scan` as a user runs it: same seed, same bytes; the report; exit 2 and
// nothing written on bad input; a y-up scene gives the same cloud, rotated.
#include <unpile/sensing/cloud_io.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ScanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("unpile_scan_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const json& j) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << j.dump(1);
    return p;
  }
  // Exit status of `unpile scan ARGS`, stdout to out.json, stderr to err.txt.
  int run(const std::string& args) {
    const std::string cmd = std::string(UNPILE_BINARY) + " scan " + args + " > " + (dir_ / "out.json").string() +
                            " 2> " + (dir_ / "err.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  json pile(bool y_up = false) const {
    json objects = json::array();
    const double pos[3][3] = {{1.5, 0.0, 0.3}, {1.5, 0.7, 0.3}, {2.5, -0.3, 0.3}};
    for (int k = 0; k < 3; ++k) {
      const json p = y_up ? json{pos[k][0], pos[k][2], -pos[k][1]} : json{pos[k][0], pos[k][1], pos[k][2]};
      const json size = y_up ? json{0.6, 0.5, 0.6} : json{0.6, 0.6, 0.5};
      objects.push_back({{"id", "B" + std::to_string(k)},
                         {"shape", {{"type", "box"}, {"size", size}}},
                         {"pose", {{"position", p}}}});
    }
    objects[1]["material"] = "black";
    json scene = {{"container", {{"type", "iso20"}}}, {"objects", objects}};
    // y-up file: (x, z, -y) of the z-up one (the rotation taking +y to +z keeps x,
    // so the container's length stays along x).
    if (y_up) scene["up"] = {0, 1, 0};
    return scene;
  }
  std::string dir(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ScanCli, SameSeedSameBytes) {
  const fs::path scene = write("pile.json", pile());
  for (const char* ext : {".pcd", ".ply"}) {
    const std::string a = dir(std::string("a") + ext), b = dir(std::string("b") + ext), c = dir(std::string("c") + ext);
    const std::string common = " --sensor sr4000 --seed 5 --threads 1 --no-visibility --out ";
    ASSERT_EQ(run(scene.string() + common + a), 0) << slurp(dir_ / "err.txt");
    ASSERT_EQ(run(scene.string() + " --sensor sr4000 --seed 5 --threads 2 --no-visibility --out " + b), 0);
    ASSERT_EQ(run(scene.string() + " --sensor sr4000 --seed 6 --no-visibility --out " + c), 0);
    EXPECT_EQ(slurp(a), slurp(b));
    EXPECT_NE(slurp(a), slurp(c));
  }
  ASSERT_EQ(run(scene.string() + " --sensor sr4000 --seed 5 --ascii --out " + dir("t.pcd")), 0);
  const auto ascii = unpile::readCloud(dir("t.pcd")).points;
  const auto binary = unpile::readCloud(dir("a.pcd")).points;
  ASSERT_EQ(ascii.size(), binary.size());
  for (std::size_t k = 0; k < ascii.size(); ++k) ASSERT_EQ(ascii[k].x, binary[k].x);
}

TEST_F(ScanCli, ReportsWhatItSees) {
  const fs::path scene = write("pile.json", pile());
  ASSERT_EQ(run(scene.string() + " --sensor kinect --resolution-scale 0.25 --out " + dir("k.pcd") + " --scene-out " +
                dir("with_cloud.json")),
            0)
      << slurp(dir_ / "err.txt");
  const json r = json::parse(slurp(dir_ / "out.json"));
  EXPECT_EQ(r["sensor"]["name"], "kinect");
  EXPECT_EQ(r["sensor"]["resolution"], json({160, 120}));
  // The door station moved in until the pile's far end (x = 2.8) is within 0.9 of the Kinect's 3.5 m.
  EXPECT_NEAR(r["pose"]["position"][0].get<double>(), 2.8 - 0.9 * 3.5, 1e-12);
  EXPECT_EQ(r["pose"]["position"][1], 0.0);
  EXPECT_EQ(r["pose"]["position"][2], 2.393 / 2);
  EXPECT_EQ(r["seen"], json({"B0", "B2"}));  // B1 is black: seen by geometry, lost to dropout
  EXPECT_EQ(r["visible_layer"], json({"B0", "B1", "B2"}));
  int points = 0;
  for (const json& o : r["objects"]) points += o["points"].get<int>();
  EXPECT_EQ(points, r["points"].get<int>());
  const auto cloud = unpile::readCloud(dir("k.pcd")).points;
  EXPECT_EQ(static_cast<int>(cloud.size()), r["points"].get<int>());
  for (const auto& p : cloud) ASSERT_NE(r["objects"][p.label]["id"], "B1");
  const json with_cloud = json::parse(slurp(dir_ / "with_cloud.json"));
  EXPECT_EQ(with_cloud["cloud"], "k.pcd");
  EXPECT_EQ(with_cloud["objects"][1]["material"], "black");
}

// --organized: one point per ray in ray order, NaN and no label where nothing came
// back; the same points as the plain cloud; the grid and the sensor pose read back.
TEST_F(ScanCli, OrganizedCloudsHaveOnePointPerRay) {
  const fs::path scene = write("pile.json", pile());
  const std::string common = scene.string() + " --sensor kinect --resolution-scale 0.25 --no-visibility --out ";
  ASSERT_EQ(run(common + dir("plain.ply")), 0) << slurp(dir_ / "err.txt");
  for (const char* file : {"grid.pcd", "grid.ply"}) {
    ASSERT_EQ(run(common + dir(file) + " --organized"), 0) << slurp(dir_ / "err.txt");
    const json r = json::parse(slurp(dir_ / "out.json"));
    const unpile::Cloud grid = unpile::readCloud(dir(file)), plain = unpile::readCloud(dir("plain.ply"));
    EXPECT_EQ(grid.header.width, 160u);
    EXPECT_EQ(grid.header.height, 120u);
    ASSERT_EQ(grid.points.size(), r["rays"].get<std::size_t>());
    std::vector<unpile::LabelledPoint> returned;
    for (const auto& p : grid.points) {
      if (std::isnan(p.x)) {
        EXPECT_EQ(p.label, 4294967295u);
      } else {
        returned.push_back(p);
      }
    }
    ASSERT_EQ(returned.size(), plain.points.size());
    ASSERT_GT(returned.size(), 1000u);
    for (std::size_t k = 0; k < returned.size(); ++k) {
      ASSERT_EQ(returned[k].x, plain.points[k].x);
      ASSERT_EQ(returned[k].label, plain.points[k].label);
    }
    const json& position = r["pose"]["position"];
    EXPECT_NEAR(grid.header.viewpoint_position.x(), position[0].get<double>(), 1e-6);
    EXPECT_NEAR(grid.header.viewpoint_position.z(), position[2].get<double>(), 1e-6);
  }
  EXPECT_EQ(run(scene.string() + " --sensor lms200-tilt --organized --out " + dir("never.pcd")), 2);
  EXPECT_NE(slurp(dir_ / "err.txt").find("--organized"), std::string::npos);
  EXPECT_EQ(run(scene.string() + " --organized"), 2);
  EXPECT_FALSE(fs::exists(dir("never.pcd")));
}

TEST_F(ScanCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path scene = write("pile.json", pile());
  json bad = pile();
  bad["objects"][0]["material"] = {{"reflectivity", 2}};
  const fs::path bad_scene = write("bad.json", bad);
  const std::string out = dir("never.pcd");
  EXPECT_EQ(run(scene.string() + " --sensor hal9000 --out " + out), 2);
  EXPECT_NE(slurp(dir_ / "err.txt").find("--sensor"), std::string::npos);
  EXPECT_EQ(run(scene.string() + " --out " + dir("never.xyz")), 2);
  EXPECT_EQ(run(bad_scene.string() + " --out " + out), 2);
  const std::string err = slurp(dir_ / "err.txt");
  EXPECT_NE(err.find("'B0'"), std::string::npos);
  EXPECT_NE(err.find("material.reflectivity"), std::string::npos);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_EQ(run(scene.string() + " --sensor custom --fov 200 40 --out " + out), 2);
  EXPECT_EQ(run(scene.string() + " --look-at -0.5 0 1.1965 --out " + out), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir("never.xyz")));
}

// An output that cannot be written fails the command (exit 1) before any other is
// written: no cloud without its report.
TEST_F(ScanCli, UnwritableReportLeavesNoCloudBehind) {
  const fs::path scene = write("pile.json", pile());
  EXPECT_EQ(run(scene.string() + " --out " + dir("cloud.pcd") + " --report " + dir("nodir/r.json")), 1);
  EXPECT_NE(slurp(dir_ / "err.txt").find("no folder"), std::string::npos) << slurp(dir_ / "err.txt");
  EXPECT_EQ(run(scene.string() + " --out " + dir("cloud.pcd") + " --scene-out " + dir_.string()), 1);
  EXPECT_NE(slurp(dir_ / "err.txt").find("it is a folder"), std::string::npos) << slurp(dir_ / "err.txt");
  EXPECT_FALSE(fs::exists(dir("cloud.pcd")));
}

TEST_F(ScanCli, YUpSceneGivesTheSameCloudRotated) {
  const fs::path z = write("z.json", pile(false)), y = write("y.json", pile(true));
  ASSERT_EQ(run(z.string() + " --sensor fotonic-b70 --out " + dir("z.pcd")), 0) << slurp(dir_ / "err.txt");
  ASSERT_EQ(run(y.string() + " --sensor fotonic-b70 --out " + dir("y.pcd")), 0) << slurp(dir_ / "err.txt");
  const auto a = unpile::readCloud(dir("z.pcd")).points, b = unpile::readCloud(dir("y.pcd")).points;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 1000u);
  for (std::size_t k = 0; k < a.size(); ++k) {  // (x, y, z) z-up is (x, z, -y) in the y-up file
    ASSERT_NEAR(a[k].x, b[k].x, 1e-5);
    ASSERT_NEAR(a[k].y, -b[k].z, 1e-5);
    ASSERT_NEAR(a[k].z, b[k].y, 1e-5);
    ASSERT_EQ(a[k].label, b[k].label);
  }
}

}  // namespace
