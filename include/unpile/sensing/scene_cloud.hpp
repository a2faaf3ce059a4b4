#pragma once
// The point cloud a scene file names (its "cloud" field, docs/format.md), in the
// internal z-up frame: what decide reads for the pair features and view draws.
#include <unpile/io/scene_io.hpp>
#include <unpile/sensing/cloud_io.hpp>

#include <optional>
#include <vector>

namespace unpile {

// A cloud file's point rotated by R (cloudInWorld and DbafCloud share it, so the same bits).
inline Vec3 rotatedPoint(const Mat3& R, const LabelledPoint& p) { return R * Vec3(p.x, p.y, p.z); }
// Its x alone, the same bits: Eigen sums each row of the product from the left,
// without fused operations (tests/sensing/scene_cloud_test.cpp checks the bits).
inline double rotatedX(const Mat3& R, const LabelledPoint& p) {
  return R(0, 0) * double(p.x) + R(0, 1) * double(p.y) + R(0, 2) * double(p.z);
}

// The points of a cloud file (in the scene file's frame) in the internal z-up frame.
Vec3List cloudInWorld(const SceneDocument& doc, const std::vector<LabelledPoint>& cloud);

// The scan that the scene's "cloud" field names (relative to sceneFolder), as
// the file holds it (the scene file's frame) without an organized cloud's rays
// that had no return; nullopt when the scene names no cloud. A missing or
// unreadable file is an InputError naming the scene and the field.
std::optional<std::vector<LabelledPoint>> readSceneScan(const SceneDocument& doc);
// The same in the internal z-up frame (cloudInWorld).
std::optional<Vec3List> readSceneCloud(const SceneDocument& doc);

}  // namespace unpile
