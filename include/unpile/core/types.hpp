#pragma once
// The scalar and vector types used everywhere in unpile (Eigen, double precision).
// Frames follow Drake's monogram notation: X_WB is body B's pose in world W,
// p_WC is point C expressed in W, R_WB a rotation.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <vector>

namespace unpile {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Isometry3 = Eigen::Isometry3d;
using Vec3List = std::vector<Vec3, Eigen::aligned_allocator<Vec3>>;

// Objects in results. A result record that names objects by their index in
// Scene::objects also names them by id, beside the index, filled where the
// record is made, so that it says which objects it means without the scene:
// an index `x` has `x_id` beside it (`object` has `id`), a list of indices `xs`
// has `xs_ids`, in the same order. Vectors with one entry per scene object
// (poses, translations, deviations, views) are indexed like Scene::objects and
// carry no ids; so is sensing's ScanPoint, one per measured point, whose
// `object` is the label written into point clouds.

// Gravity acts along -z in unpile's internal frame (REP-103); scenes with another
// "up" are rotated into this frame on read and back on write.
inline const Vec3 kUp{0.0, 0.0, 1.0};

}  // namespace unpile
