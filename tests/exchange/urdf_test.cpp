// URDF export read back by urdfdom (Debian liburdfdom, the ROS parser): links,
// joints, poses (rpy), box sizes, mesh files and inertia as the scene has them.
#include <unpile/exchange/exchange.hpp>
#include <unpile/geometry/inertia.hpp>
#include <unpile/io/scene_io.hpp>

#include <urdf_parser/urdf_parser.h>

#include <gtest/gtest.h>

#include <map>

namespace unpile {
namespace {

Isometry3 pose(const urdf::Pose& p) {
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  X.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return X;
}

TEST(Urdf, BundledSceneOfEveryShapeReadsBackInUrdfdom) {
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/io/all_shapes.json");
  const UrdfExport out = toUrdf(doc.scene, "all_shapes", "meshes");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(out.urdf);
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "all_shapes");
  EXPECT_EQ(model->getRoot()->name, "world");
  EXPECT_EQ(model->links_.size(), doc.scene.objects.size() + 1);
  std::size_t mesh_parts = 0;
  for (const SceneObject& o : doc.scene.objects) {
    const urdf::LinkConstSharedPtr link = model->getLink(o.id);
    ASSERT_TRUE(link) << o.id;
    const urdf::JointConstSharedPtr joint = model->getJoint(o.id + "_joint");
    ASSERT_TRUE(joint) << o.id;
    EXPECT_EQ(joint->type, o.is_static ? urdf::Joint::FIXED : urdf::Joint::FLOATING) << o.id;
    EXPECT_TRUE(pose(joint->parent_to_joint_origin_transform).isApprox(o.X_WO, 1e-12)) << o.id;
    ASSERT_EQ(link->collision_array.size(), o.shape.parts().size()) << o.id;
    for (std::size_t k = 0; k < o.shape.parts().size(); ++k) {
      const ShapePart& part = o.shape.parts()[k];
      const urdf::Collision& c = *link->collision_array[k];
      EXPECT_TRUE(pose(c.origin).isApprox(part.X_OP, 1e-12)) << o.id << " part " << k;
      if (const auto& half = part.hull.boxHalfExtents()) {
        ASSERT_EQ(c.geometry->type, urdf::Geometry::BOX) << o.id;
        const auto& box = static_cast<const urdf::Box&>(*c.geometry);
        EXPECT_EQ(Vec3(box.dim.x, box.dim.y, box.dim.z), 2.0 * *half) << o.id;
      } else {
        ASSERT_EQ(c.geometry->type, urdf::Geometry::MESH) << o.id;
        const auto& mesh = static_cast<const urdf::Mesh&>(*c.geometry);
        EXPECT_EQ(mesh.filename, out.meshes[mesh_parts++].first) << o.id;
      }
    }
    if (o.is_static) {
      EXPECT_FALSE(link->inertial) << o.id;
      continue;
    }
    ASSERT_TRUE(link->inertial) << o.id;
    EXPECT_DOUBLE_EQ(link->inertial->mass, exportedMass(o)) << o.id;
    EXPECT_TRUE(pose(link->inertial->origin).translation().isApprox(o.shape.centroid(), 1e-12)) << o.id;
    const Mat3 I = shapeInertia(o.shape, exportedMass(o));
    EXPECT_DOUBLE_EQ(link->inertial->ixx, I(0, 0)) << o.id;
    EXPECT_DOUBLE_EQ(link->inertial->iyz, I(1, 2)) << o.id;
  }
  EXPECT_EQ(mesh_parts, out.meshes.size());
  EXPECT_GT(mesh_parts, 0u);  // all_shapes has cylinders, barrels and convex objects
}

}  // namespace
}  // namespace unpile
