#include <unpile/core/decimal.hpp>
#include <unpile/exchange/exchange.hpp>
#include <unpile/geometry/inertia.hpp>

#include "text_format.hpp"

#include <sstream>

namespace unpile {
namespace {

using exchange::numbers;
using exchange::xmlEscaped;

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
std::string origin(const Isometry3& X) {
  const Vec3 ypr = X.linear().eulerAngles(2, 1, 0);
  return "<origin xyz=\"" + numbers(X.translation()) + "\" rpy=\"" + numbers(Vec3(ypr[2], ypr[1], ypr[0])) + "\"/>";
}

// A name for the root link that no object has.
std::string rootName(const Scene& scene) {
  std::string name = "world";
  while (scene.find(name)) name += "_";
  return name;
}

}  // namespace

UrdfExport toUrdf(const Scene& scene, const std::string& robot_name, const std::string& mesh_folder) {
  UrdfExport result;
  const std::string root = rootName(scene);
  std::ostringstream links, joints;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const SceneObject& o = scene.objects[i];
    const std::string name = xmlEscaped(o.id);
    links << "  <link name=\"" << name << "\">\n";
    if (!o.is_static) {
      const double mass = exportedMass(o);
      const Mat3 I = shapeInertia(o.shape, mass);
      Isometry3 X_OC = Isometry3::Identity();
      X_OC.translation() = o.shape.centroid();
      links << "    <inertial>\n      " << origin(X_OC) << "\n      <mass value=\"" << shortestDecimal(mass) << "\"/>\n"
            << "      <inertia ixx=\"" << shortestDecimal(I(0, 0)) << "\" ixy=\"" << shortestDecimal(I(0, 1))
            << "\" ixz=\"" << shortestDecimal(I(0, 2)) << "\" iyy=\"" << shortestDecimal(I(1, 1)) << "\" iyz=\""
            << shortestDecimal(I(1, 2)) << "\" izz=\"" << shortestDecimal(I(2, 2)) << "\"/>\n    </inertial>\n";
    }
    const auto& parts = o.shape.parts();
    for (int k = 0; k < static_cast<int>(parts.size()); ++k) {
      std::string geometry;
      if (const auto& half = parts[k].hull.boxHalfExtents()) {
        geometry = "<box size=\"" + numbers(2.0 * *half) + "\"/>";
      } else {
        const std::string file = mesh_folder + "/" + std::to_string(i) + "_" + std::to_string(k) + ".obj";
        result.meshes.emplace_back(file, hullObj(parts[k].hull, o.id));
        geometry = "<mesh filename=\"" + xmlEscaped(file) + "\"/>";
      }
      for (const char* element : {"visual", "collision"})
        links << "    <" << element << ">\n      " << origin(parts[k].X_OP) << "\n      <geometry>" << geometry
              << "</geometry>\n    </" << element << ">\n";
    }
    links << "  </link>\n";
    joints << "  <joint name=\"" << name << "_joint\" type=\"" << (o.is_static ? "fixed" : "floating") << "\">\n"
           << "    <parent link=\"" << root << "\"/>\n    <child link=\"" << name << "\"/>\n    " << origin(o.X_WO)
           << "\n  </joint>\n";
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- written by unpile export: SI units, z up -->\n<robot name=\""
      << xmlEscaped(robot_name) << "\">\n  <link name=\"" << root << "\"/>\n"
      << links.str() << joints.str() << "</robot>\n";
  result.urdf = out.str();
  return result;
}

}  // namespace unpile
