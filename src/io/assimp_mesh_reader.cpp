// The assimp plugin (unpile_assimp-VERSION.so, see backend_plugin.hpp): mesh files read
// with assimp, for io::readMeshFile.
#include "io/mesh_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <charconv>
#include <stdexcept>

namespace unpile::io {
namespace {

// assimp reads single-precision floats: a float is widened through its shortest
// decimal, so that 0.3 in a text file is 0.3, not 0.30000001192092896.
double widened(float x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  double y = x;
  std::from_chars(buffer, end, y);
  return y;
}

// The node's meshes with its transform (and its parents') applied, then its children's.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, std::vector<Vec3List>& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    Vec3List vertices;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      vertices.emplace_back(widened(p.x), widened(p.y), widened(p.z));
    }
    if (!vertices.empty()) out.push_back(std::move(vertices));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

}  // namespace
}  // namespace unpile::io

// The meshes come back through `meshes`: a C entry cannot return a C++ object.
extern "C" __attribute__((visibility("default"))) void unpileReadMeshFile(const std::string& path,
                                                                          std::vector<unpile::Vec3List>& meshes) {
  Assimp::Importer importer;
  // No post-processing: aiProcess_PreTransformVertices would merge meshes that share a material.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode) throw std::runtime_error(importer.GetErrorString());
  meshes.clear();
  unpile::io::collect(*scene, *scene->mRootNode, aiMatrix4x4(), meshes);
  if (meshes.empty()) throw std::runtime_error("no vertices in the file");
}
