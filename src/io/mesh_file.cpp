#include "io/mesh_file.hpp"

#include "io/backend_plugin.hpp"

namespace unpile::io {

std::vector<Vec3List> readMeshFile(const std::string& path) {
  using Reader = std::vector<Vec3List>(const std::string&);
  // assimp is a plugin (assimp_mesh_reader.cpp): only scenes with mesh shapes load it.
  static Reader* const reader = reinterpret_cast<Reader*>(backendEntry("assimp", "unpileReadMeshFile"));
  return reader(path);
}

}  // namespace unpile::io
