// The "mesh" shape (assimp): a box mesh's hull is the analytic box, from OBJ and
// from STL; "scale" scales it; "convex_parts" makes one part per mesh in the file;
// a missing or unreadable file is an InputError naming file, object and field.
#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

#include <algorithm>

namespace unpile {
namespace {

using nlohmann::json;

const ConvexPolyhedron& hullOf(const SceneDocument& doc, const std::string& id, std::size_t part = 0) {
  return doc.scene.objects[*doc.scene.find(id)].shape.parts().at(part).hull;
}

// Same vertex set (any order) and the same faces' normals as the analytic polyhedron.
void expectSameHull(const ConvexPolyhedron& read, const ConvexPolyhedron& analytic, const Vec3& offset = Vec3::Zero()) {
  ASSERT_EQ(read.vertices().size(), analytic.vertices().size());
  for (const Vec3& v : analytic.vertices()) {
    const bool found = std::any_of(read.vertices().begin(), read.vertices().end(),
                                   [&](const Vec3& w) { return (w - (v + offset)).norm() < 1e-12; });
    EXPECT_TRUE(found) << v.transpose();
  }
  EXPECT_EQ(read.faces().size(), analytic.faces().size());
  EXPECT_NEAR(read.volume(), analytic.volume(), 1e-12);
  EXPECT_LT((read.centroid() - analytic.centroid() - offset).norm(), 1e-12);
}

TEST(MeshShape, HullOfABoxMeshIsTheAnalyticBoxFromObjAndStl) {
  const SceneDocument doc = readScene(test::ioDataPath("mesh_shapes.json"));
  const ConvexPolyhedron box = ConvexPolyhedron::box({0.6, 0.4, 0.2});
  expectSameHull(hullOf(doc, "obj_box"), box);
  expectSameHull(hullOf(doc, "stl_box"), box);
  expectSameHull(hullOf(doc, "tiny_box"), ConvexPolyhedron::box({0.3, 0.2, 0.1}));
}

TEST(MeshShape, ConvexPartsAreTheFilesMeshesAndTheHullCoversThemAll) {
  const SceneDocument doc = readScene(test::ioDataPath("mesh_shapes.json"));
  const Shape& ell = doc.scene.objects[*doc.scene.find("ell")].shape;
  ASSERT_EQ(ell.parts().size(), 2u);
  expectSameHull(ell.parts()[0].hull, ConvexPolyhedron::box({1, 0.2, 0.2}));
  expectSameHull(ell.parts()[1].hull, ConvexPolyhedron::box({0.2, 0.2, 0.6}), Vec3(0.4, 0, 0.4));
  EXPECT_NEAR(ell.volume(), 0.04 + 0.024, 1e-12);
  // The hull of the same file: the convex hull of the L (bar and post corners), larger than the L.
  const ConvexPolyhedron& hull = hullOf(doc, "ell_hull");
  EXPECT_GT(hull.volume(), ell.volume() + 1e-3);
  EXPECT_LT((hull.localAabb().max - Vec3(0.5, 0.1, 0.7)).norm(), 1e-12);
  EXPECT_LT((hull.localAabb().min - Vec3(-0.5, -0.1, -0.1)).norm(), 1e-12);
}

// The scene's file relative to its own folder, and errors that name the object and the field.
TEST(MeshShape, BadMeshFilesAreInputErrors) {
  auto messageOf = [](const json& shape) {
    json scene = {{"objects", {{{"id", "M"}, {"shape", shape}, {"pose", {{"position", {0, 0, 0}}}}}}}};
    try {
      parseScene(scene, test::ioDataPath("inline.json"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(messageOf({{"type", "mesh"}, {"file", "meshes/none.obj"}}).find(
                "inline.json: object 'M': field 'shape.file': no such file: "),
            std::string::npos);
  EXPECT_NE(messageOf({{"type", "mesh"}, {"file", "meshes/broken.obj"}}).find("object 'M': field 'shape.file': "),
            std::string::npos);
  EXPECT_NE(messageOf({{"type", "mesh"}}).find("field 'shape.file': missing"), std::string::npos);
  EXPECT_NE(messageOf({{"type", "mesh"}, {"file", "meshes/box.obj"}, {"scale", -1}}).find("field 'shape.scale'"),
            std::string::npos);
  EXPECT_EQ(messageOf({{"type", "mesh"}, {"file", "meshes/box.obj"}}), "no error");
}

}  // namespace
}  // namespace unpile
