#pragma once
// The scalar and vector types used everywhere in unpile (Eigen, double precision).
// Frames follow Drake's monogram notation: X_WB is body B's pose in world W,
// p_WC is point C expressed in W, R_WB a rotation.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace unpile {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Isometry3 = Eigen::Isometry3d;
using Vec3List = std::vector<Vec3, Eigen::aligned_allocator<Vec3>>;

// Gravity acts along -z in unpile's internal frame (REP-103); scenes with another
// "up" are rotated into this frame on read and back on write.
inline const Vec3 kUp{0.0, 0.0, 1.0};

}  // namespace unpile
