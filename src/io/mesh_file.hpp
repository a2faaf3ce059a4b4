#pragma once
// Triangle meshes from files (OBJ, STL, PLY, ... as assimp reads them) for the
// scene's "mesh" shape: the vertices of each mesh in the file, with the file's
// node transforms applied, in the file's units.
#include <unpile/core/types.hpp>

#include <string>
#include <vector>

namespace unpile::io {

// One vertex list per mesh in the file (an OBJ's "o"/"g" groups, an STL's
// solid). Throws std::runtime_error with assimp's reason when the file cannot
// be read or holds no vertices.
std::vector<Vec3List> readMeshFile(const std::string& path);

}  // namespace unpile::io
