#include <unpile/exchange/exchange.hpp>

#include "text_format.hpp"

#include <sstream>

namespace unpile {
namespace {

// One hull's vertices posed by X and its faces, vertex numbers from `first` (OBJ counts from 1).
void writeHull(std::ostringstream& out, const ConvexPolyhedron& hull, const Isometry3& X, int first) {
  for (const Vec3& p : hull.vertices()) out << "v " << exchange::numbers(X * p) << "\n";
  for (const Face& face : hull.faces()) {
    out << "f";
    for (int v : face.vertices) out << " " << first + v;
    out << "\n";
  }
}

// OBJ names end at white space.
std::string objName(const std::string& id) {
  std::string name = id;
  for (char& c : name)
    if (static_cast<unsigned char>(c) <= ' ') c = '_';
  return name;
}

}  // namespace

std::string toObj(const Scene& scene) {
  std::ostringstream out;
  out << "# written by unpile export: metres, z up\n";
  int first = 1;
  for (const SceneObject& o : scene.objects) {
    out << "o " << objName(o.id) << "\n";
    for (const ShapePart& part : o.shape.parts()) {
      writeHull(out, part.hull, o.X_WO * part.X_OP, first);
      first += static_cast<int>(part.hull.vertices().size());
    }
  }
  return out.str();
}

std::string hullObj(const ConvexPolyhedron& hull, const std::string& name) {
  std::ostringstream out;
  out << "# written by unpile export: metres\no " << objName(name) << "\n";
  writeHull(out, hull, Isometry3::Identity(), 1);
  return out.str();
}

}  // namespace unpile
