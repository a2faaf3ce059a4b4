#pragma once
// Scenes for the tools robotics teams already use: MuJoCo's MJCF, URDF (ROS)
// and Wavefront OBJ meshes. Everything is in unpile's frame: metres, kilograms,
// z up, gravity -z. Boxes stay boxes; every other convex part is a mesh of its
// hull's vertices and faces.
#include <unpile/scene/scene.hpp>

#include <string>
#include <utility>
#include <vector>

namespace unpile {

// The mass given to a physics engine: the middle of the object's [min, max].
double exportedMass(const SceneObject& object);

// MJCF (MuJoCo 2.2): static objects are geoms of the world body, movable ones
// bodies with a free joint; a part's quaternion is written w x y z, as MJCF
// wants. MuJoCo takes the larger friction of two geoms in contact, the scene
// the smaller: geoms of less friction get a higher contact priority, so that
// theirs is used.
std::string toMjcf(const Scene& scene, const std::string& model_name);

// URDF: one link per object under a root link, static objects on fixed joints,
// movable ones on floating joints; inertia of the uniform solid about its centre
// of mass. Boxes are <box>; other parts are OBJ meshes named `mesh_folder`/<n>.obj,
// returned beside the URDF as (path, OBJ text).
struct UrdfExport {
  std::string urdf;
  std::vector<std::pair<std::string, std::string>> meshes;
};
UrdfExport toUrdf(const Scene& scene, const std::string& robot_name, const std::string& mesh_folder);

// Every object's parts posed in the world, one OBJ object ("o <id>") each, faces
// as the hull's polygons (counter-clockwise seen from outside).
std::string toObj(const Scene& scene);

// One convex hull in its own frame, as OBJ.
std::string hullObj(const ConvexPolyhedron& hull, const std::string& name);

}  // namespace unpile
