#include "io/mesh_file.hpp"

#include "io/backend_plugin.hpp"

namespace unpile::io {

std::vector<Vec3List> readMeshFile(const std::string& path) {
  using Reader = void(const std::string&, std::vector<Vec3List>&);
  // assimp is a plugin (assimp_mesh_reader.cpp): only scenes with mesh shapes load it.
  static Reader* const reader = reinterpret_cast<Reader*>(backendEntry("assimp", "unpileReadMeshFile"));
  std::vector<Vec3List> meshes;
  reader(path, meshes);
  return meshes;
}

}  // namespace unpile::io
