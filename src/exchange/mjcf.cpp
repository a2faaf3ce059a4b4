#include <unpile/core/decimal.hpp>
#include <unpile/exchange/exchange.hpp>

#include "text_format.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace unpile {
namespace {

using exchange::numbers;
using exchange::xmlEscaped;

std::string mjcfQuat(const Quat& q) {  // MJCF: w x y z
  return shortestDecimal(q.w()) + " " + shortestDecimal(q.x()) + " " + shortestDecimal(q.y()) + " " +
         shortestDecimal(q.z());
}

std::string meshName(int object, int part) { return "mesh" + std::to_string(object) + "_" + std::to_string(part); }

// Priority 0 for the highest friction, one more for each lower value.
std::map<double, int> frictionPriorities(const Scene& scene) {
  std::map<double, int> priority;
  for (const SceneObject& o : scene.objects) priority[o.friction] = 0;
  int rank = static_cast<int>(priority.size());
  for (auto& [friction, p] : priority) p = --rank;
  return priority;
}

}  // namespace

double exportedMass(const SceneObject& object) { return 0.5 * (object.mass_min + object.mass_max); }

std::string toMjcf(const Scene& scene, const std::string& model_name) {
  const std::map<double, int> priority = frictionPriorities(scene);
  std::ostringstream assets, world;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const SceneObject& o = scene.objects[i];
    const std::string name = xmlEscaped(o.id);
    const std::string indent = o.is_static ? "    " : "      ";
    if (!o.is_static) {
      const Quat q(o.X_WO.linear());
      world << "    <body name=\"" << name << "\" pos=\"" << numbers(o.X_WO.translation()) << "\" quat=\""
            << mjcfQuat(q) << "\">\n      <freejoint name=\"" << name << "\"/>\n";
    }
    const auto& parts = o.shape.parts();
    for (int k = 0; k < static_cast<int>(parts.size()); ++k) {
      const ShapePart& part = parts[k];
      // Geoms of a body are posed in the body's frame; the world body's in the world.
      const Isometry3 X = o.is_static ? Isometry3(o.X_WO * part.X_OP) : part.X_OP;
      world << indent << "<geom name=\"" << name << "/" << k << "\"";
      if (const auto& half = part.hull.boxHalfExtents()) {
        world << " type=\"box\" size=\"" << numbers(*half) << "\"";
      } else {
        world << " type=\"mesh\" mesh=\"" << meshName(i, k) << "\"";
        assets << "    <mesh name=\"" << meshName(i, k) << "\" vertex=\"";
        for (std::size_t v = 0; v < part.hull.vertices().size(); ++v)
          assets << (v ? " " : "") << numbers(part.hull.vertices()[v]);
        assets << "\"/>\n";
      }
      world << " pos=\"" << numbers(X.translation()) << "\" quat=\"" << mjcfQuat(Quat(X.linear())) << "\"";
      if (!o.is_static)
        world << " mass=\"" << shortestDecimal(exportedMass(o) * part.hull.volume() / o.shape.volume()) << "\"";
      world << " friction=\"" << shortestDecimal(o.friction) << " 0.005 0.0001\" priority=\"" << priority.at(o.friction)
            << "\"/>\n";
    }
    if (!o.is_static) world << "    </body>\n";
  }
  const int contact_room = 100 + 10 * static_cast<int>(scene.objects.size());
  std::ostringstream out;
  out << "<mujoco model=\"" << xmlEscaped(model_name) << "\">\n"
      << "  <!-- written by unpile export: SI units, z up -->\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <option gravity=\"0 0 -9.81\" timestep=\"0.002\" cone=\"elliptic\" impratio=\"10\"/>\n"
      // MuJoCo 2.2 preallocates contacts (100 by default): room for a pile's, 3 rows each.
      << "  <size nconmax=\"" << contact_room << "\" njmax=\"" << 3 * contact_room << "\"/>\n";
  if (!assets.str().empty()) out << "  <asset>\n" << assets.str() << "  </asset>\n";
  out << "  <worldbody>\n" << world.str() << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace unpile
