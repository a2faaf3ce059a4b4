// OBJ export read back by assimp (Debian libassimp, an independent reader): one
// object per scene object, its vertices where the scene puts them, its faces the
// hull's polygons, each wound counter-clockwise seen from outside.
#include <unpile/exchange/exchange.hpp>
#include <unpile/io/scene_io.hpp>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <gtest/gtest.h>

#include <map>

namespace unpile {
namespace {

struct ReadObject {
  Vec3List vertices;
  std::vector<std::vector<Vec3>> faces;
};

std::map<std::string, ReadObject> readObj(const std::string& text) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(text.data(), text.size(), 0, "obj");
  EXPECT_TRUE(scene) << importer.GetErrorString();
  std::map<std::string, ReadObject> objects;
  if (!scene) return objects;
  for (unsigned n = 0; n < scene->mRootNode->mNumChildren; ++n) {
    const aiNode* node = scene->mRootNode->mChildren[n];
    ReadObject& object = objects[node->mName.C_Str()];
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        std::vector<Vec3> face;
        for (unsigned k = 0; k < mesh->mFaces[f].mNumIndices; ++k) {
          const aiVector3D& v = mesh->mVertices[mesh->mFaces[f].mIndices[k]];
          face.emplace_back(v.x, v.y, v.z);
          object.vertices.emplace_back(v.x, v.y, v.z);
        }
        object.faces.push_back(face);
      }
    }
  }
  return objects;
}

TEST(Obj, EveryShapeReadsBackInAssimpWhereTheSceneHasIt) {
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/io/all_shapes.json");
  const std::map<std::string, ReadObject> read = readObj(toObj(doc.scene));
  ASSERT_EQ(read.size(), doc.scene.objects.size());
  for (const SceneObject& o : doc.scene.objects) {
    ASSERT_TRUE(read.count(o.id)) << o.id;
    const ReadObject& r = read.at(o.id);
    std::size_t faces = 0;
    for (const ShapePart& part : o.shape.parts()) faces += part.hull.faces().size();
    EXPECT_EQ(r.faces.size(), faces) << o.id;
    // Every vertex read is a posed hull vertex (assimp reads floats).
    for (const Vec3& v : r.vertices) {
      double nearest = 1e9;
      for (const ShapePart& part : o.shape.parts())
        for (const Vec3& p : part.hull.vertices()) nearest = std::min(nearest, (o.X_WO * part.X_OP * p - v).norm());
      EXPECT_LT(nearest, 1e-6) << o.id;
    }
    // Outward winding: each face's normal points away from the object's centre (parts are convex).
    if (o.shape.parts().size() == 1)
      for (const std::vector<Vec3>& f : r.faces) {
        const Vec3 normal = (f[1] - f[0]).cross(f[2] - f[0]);
        EXPECT_GT(normal.dot(f[0] - o.centreOfMass()), 0.0) << o.id;
      }
  }
}

TEST(Obj, HullInItsOwnFrameHasItsVerticesAndFaces) {
  const ConvexPolyhedron box = ConvexPolyhedron::box({0.6, 0.4, 0.2});
  const std::map<std::string, ReadObject> read = readObj(hullObj(box, "a box"));
  ASSERT_EQ(read.size(), 1u);
  const ReadObject& r = read.begin()->second;
  EXPECT_EQ(read.begin()->first, "a_box");
  EXPECT_EQ(r.faces.size(), 6u);
  for (const Vec3& v : r.vertices) EXPECT_TRUE(v.cwiseAbs().isApprox(Vec3(0.3, 0.2, 0.1), 1e-7)) << v.transpose();
}

}  // namespace
}  // namespace unpile
