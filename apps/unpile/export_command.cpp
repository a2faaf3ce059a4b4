// export: a scene for MuJoCo (MJCF), ROS (URDF) or mesh tools (OBJ).
#include "commands.hpp"

#include <unpile/exchange/exchange.hpp>

#include <filesystem>
#include <memory>

namespace unpile::cli {

Action addExport(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--format", *format, "mjcf (MuJoCo), urdf (meshes in FILE's folder, <stem>_meshes/) or obj")
      ->required()
      ->check(CLI::IsMember({"mjcf", "urdf", "obj"}));
  app.add_option("--out", *out, "the file to write")->required();
  return [=] {
    checkWritable(*out);
    const SceneDocument doc = loadScene(*scene);
    const std::filesystem::path path(*out);
    const std::string name = doc.name == "-" ? "pile" : std::filesystem::path(doc.name).stem().string();
    if (*format == "mjcf") {
      writeText(toMjcf(doc.scene, name), *out);
    } else if (*format == "obj") {
      writeText(toObj(doc.scene), *out);
    } else {
      // Mesh paths are relative to the URDF, as ROS tools resolve them.
      const std::string folder = path.stem().string() + "_meshes";
      const UrdfExport urdf = toUrdf(doc.scene, name, folder);
      if (!urdf.meshes.empty()) std::filesystem::create_directories(path.parent_path() / folder);
      for (const auto& [file, text] : urdf.meshes) writeText(text, (path.parent_path() / file).string());
      writeText(urdf.urdf, *out);
    }
    return 0;
  };
}

}  // namespace unpile::cli
