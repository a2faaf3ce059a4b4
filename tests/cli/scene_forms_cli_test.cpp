// The geometry_msgs/Pose-style named form of poses reads as the array form does,
// and a misspelt field is kept but named in a warning (docs/format.md).
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <filesystem>
#include <string>

namespace {

using nlohmann::json;
using unpile::test::Cli;
using unpile::test::examplePath;
using unpile::test::slurp;

// Every pose of `scene` rewritten as {"position": {"x": …}, "orientation": {"x": …, "w": …}}.
json named(json scene) {
  for (json& o : scene["objects"]) {
    json& pose = o["pose"];
    const json p = pose["position"];
    pose["position"] = {{"x", p[0]}, {"y", p[1]}, {"z", p[2]}};
    if (pose.contains("orientation")) {
      const json q = pose["orientation"];
      pose["orientation"] = {{"x", q[0]}, {"y", q[1]}, {"z", q[2]}, {"w", q[3]}};
    }
  }
  return scene;
}

TEST_F(Cli, NamedPoseFormGivesByteIdenticalAnalysis) {
  const json arrays = json::parse(slurp(examplePath("boxes20_detected.json")));
  ASSERT_TRUE(arrays["objects"][0]["pose"]["orientation"].is_array());
  write("arrays.json", arrays.dump(2));
  write("named.json", named(arrays).dump(2));
  for (const std::string command : {"analyze", "plan"}) {
    const auto from_arrays = run(command + " arrays.json");
    const auto from_named = run(command + " named.json");
    ASSERT_EQ(from_arrays.status, 0) << from_arrays.err;
    ASSERT_EQ(from_named.status, 0) << from_named.err;
    EXPECT_EQ(from_named.out, from_arrays.out) << command;
  }
}

TEST_F(Cli, RefineKeepsTheNamedFormOfMovedPoses) {
  write("named.json", named(json::parse(slurp(examplePath("boxes20_detected.json")))).dump(2));
  const auto r = run("refine named.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json refined = r.outJson();
  int moved = 0;
  const json input = json::parse(slurp(path("named.json")));
  for (std::size_t k = 0; k < refined["objects"].size(); ++k) {
    const json& pose = refined["objects"][k]["pose"];
    EXPECT_TRUE(pose["position"].is_object()) << k;
    EXPECT_TRUE(pose["position"].contains("z")) << k;
    moved += pose != input["objects"][k]["pose"];
  }
  EXPECT_GT(moved, 0);  // the detected pile floats: refine lowers it
}

TEST_F(Cli, NamedFieldsAreCheckedByName) {
  json scene = named(json::parse(slurp(examplePath("boxes20_detected.json"))));
  scene["objects"][0]["pose"]["orientation"].erase("w");
  write("bad.json", scene.dump(2));
  const auto r = run("analyze bad.json");
  EXPECT_EQ(r.status, 2);
  const std::string id = scene["objects"][0]["id"];
  EXPECT_NE(r.err.find("object '" + id + "': field 'pose.orientation.w': missing"), std::string::npos) << r.err;
}

TEST_F(Cli, FieldOneEditFromAKnownOneIsWarnedAboutAndKept) {
  json scene = json::parse(slurp(examplePath("boxes20_truth.json")));
  json& first = scene["objects"][0];
  const std::string id = first["id"];
  first["frction"] = 0.3;        // a deletion
  first["pose"]["rpy "] = 1;      // an insertion: unknown fields of the pose are checked too
  first["comment"] = "fragile";  // unknown and unlike any known field: no warning
  scene["contianer"] = {{"type", "iso20"}};  // a swap of neighbours
  write("typos.json", scene.dump(2));
  const auto r = run("validate typos.json --out checked.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: typos.json: object '" + id + "': field 'frction': unknown, kept as is; did you mean "
                       "'friction'?"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("field 'pose.rpy ': unknown, kept as is; did you mean 'rpy'?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("field 'contianer': unknown, kept as is; did you mean 'container'?"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("comment"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 3) << r.err;

  const auto rewritten = run("refine typos.json");
  ASSERT_EQ(rewritten.status, 0) << rewritten.err;
  EXPECT_EQ(rewritten.outJson()["objects"][0]["frction"], 0.3);
  EXPECT_EQ(rewritten.outJson()["contianer"], scene["contianer"]);
}

}  // namespace

namespace {

// A scene written to another folder names its mesh files (and cloud) relative to
// that folder, so it reads back as the original did; written beside the
// original it keeps the author's names.
TEST_F(Cli, WrittenScenesNameTheirFilesRelativeToWhereTheyAreWritten) {
  namespace fs = std::filesystem;
  const fs::path data = fs::path(UNPILE_TEST_DATA) / "io";
  fs::create_directories(path("src"));
  fs::create_directories(path("sub"));
  fs::copy(data / "meshes", path("src/meshes"));
  json scene = json::parse(slurp(data / "mesh_shapes.json"));
  scene["cloud"] = "meshes/none.pcd";  // only renamed: perturb and validate do not read it
  write("src/scene.json", scene.dump());

  const unpile::test::Result perturbed = run("perturb src/scene.json --sigma-t 0.001 --seed 1 --out sub/noisy.json");
  ASSERT_EQ(perturbed.status, 0) << perturbed.err;
  const unpile::test::Result valid = run("validate sub/noisy.json");
  EXPECT_EQ(valid.status, 0) << valid.err;
  const json written = json::parse(slurp(path("sub/noisy.json")));
  EXPECT_EQ(written["objects"][1]["shape"]["file"], "../src/meshes/box.obj");
  EXPECT_EQ(written["cloud"], "../src/meshes/none.pcd");

  const unpile::test::Result beside = run("perturb sub/noisy.json --seed 2 --out sub/again.json");
  ASSERT_EQ(beside.status, 0) << beside.err;
  EXPECT_EQ(json::parse(slurp(path("sub/again.json")))["objects"][1]["shape"]["file"], "../src/meshes/box.obj");
}

}  // namespace
