// Clouds written by PCL 1.13 and Open3D 0.16 themselves (tests/data/clouds, made
// by tools/pcl_clouds/) read back to exactly the points they were given: same
// float bits, NaN where the organized cloud has no return, PCL's viewpoint, and
// the organized width x height.
#include <unpile/sensing/cloud_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace unpile {
namespace {

constexpr int kCols = 4, kRows = 3;

// knownPoint of make_pcl_clouds.cpp, the same float operations.
LabelledPoint knownPoint(int i, bool organized) {
  LabelledPoint p;
  p.x = -0.5f + 0.25f * static_cast<float>(i % kCols) + 1e-3f * static_cast<float>(i);
  p.y = 0.125f * static_cast<float>(i / kCols) - 0.0625f * static_cast<float>(i);
  p.z = 1.0f + 0.1f * static_cast<float>(i);
  p.label = 7u * static_cast<std::uint32_t>(i);
  if (organized && i % 5 == 1) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  return p;
}

std::string data(const std::string& name) { return std::string(UNPILE_TEST_DATA) + "/clouds/" + name; }

void expectSameFloat(float got, float want) {
  if (std::isnan(want)) EXPECT_TRUE(std::isnan(got));
  else EXPECT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(want)) << got << " vs " << want;
}

// PCL's sensor pose: origin (-0.5, 0.25, 1.5), 0.3 rad about (0, 0.6, 0.8).
void expectPclViewpoint(const CloudHeader& h) {
  EXPECT_NEAR((h.viewpoint_position - Vec3(-0.5, 0.25, 1.5)).norm(), 0.0, 1e-6);
  const Quat want(Eigen::AngleAxisd(0.3, Vec3(0.0, 0.6, 0.8)));
  EXPECT_NEAR(h.viewpoint_orientation.angularDistance(want), 0.0, 1e-5);
}

TEST(PclClouds, EveryEncodingReadsBackThePointsPclWrote) {
  for (bool organized : {false, true})
    for (const char* kind : {"ascii.pcd", "binary.pcd", "binary_compressed.pcd", "ascii.ply", "binary.ply"}) {
      const std::string file = std::string(organized ? "organized_" : "xyzl_") + kind;
      SCOPED_TRACE(file);
      const Cloud cloud = readCloud(data(file));
      ASSERT_EQ(cloud.points.size(), std::size_t{kCols * kRows});
      for (int i = 0; i < kCols * kRows; ++i) {
        const LabelledPoint want = knownPoint(i, organized);
        expectSameFloat(cloud.points[i].x, want.x);
        expectSameFloat(cloud.points[i].y, want.y);
        expectSameFloat(cloud.points[i].z, want.z);
        EXPECT_EQ(cloud.points[i].label, want.label);
      }
      EXPECT_EQ(cloud.header.width, organized ? std::size_t{kCols} : 0u);
      EXPECT_EQ(cloud.header.height, organized ? std::size_t{kRows} : 1u);
      expectPclViewpoint(cloud.header);
    }
}

TEST(PclClouds, ColourAndNormalFieldsAroundXyzAreSkipped) {
  for (const char* file : {"xyzrgbnormal_binary.pcd", "xyzrgbnormal_binary_compressed.pcd", "xyzrgbnormal_binary.ply"}) {
    SCOPED_TRACE(file);
    const Cloud cloud = readCloud(data(file));
    ASSERT_EQ(cloud.points.size(), std::size_t{kCols * kRows});
    for (int i = 0; i < kCols * kRows; ++i) {
      const LabelledPoint want = knownPoint(i, false);
      expectSameFloat(cloud.points[i].x, want.x);
      expectSameFloat(cloud.points[i].y, want.y);
      expectSameFloat(cloud.points[i].z, want.z);
      EXPECT_EQ(cloud.points[i].label, 0u);
    }
    expectPclViewpoint(cloud.header);
  }
}

// Open3D writes x y z normals rgb (PCD, float32) or x y z as double with nx ny nz
// and uchar colours (PLY): the float points it was given come back, bit for bit
// except from its ASCII PLY, whose numbers have 6 significant digits (1.9 for
// the float 1.90000009537).
TEST(PclClouds, Open3dCloudsReadBackThePointsItWrote) {
  for (const char* file : {"open3d_ascii.pcd", "open3d_binary.pcd", "open3d_binary_compressed.pcd", "open3d_binary.ply",
                           "open3d_ascii.ply"}) {
    SCOPED_TRACE(file);
    const bool six_digits = std::string(file) == "open3d_ascii.ply";
    const Cloud cloud = readCloud(data(file));
    ASSERT_EQ(cloud.points.size(), std::size_t{kCols * kRows});
    for (int i = 0; i < kCols * kRows; ++i) {
      const LabelledPoint want = knownPoint(i, false);
      const float got[3] = {cloud.points[i].x, cloud.points[i].y, cloud.points[i].z}, wanted[3] = {want.x, want.y, want.z};
      for (int k = 0; k < 3; ++k) {
        if (six_digits) {
          EXPECT_NEAR(got[k], wanted[k], 5e-6 * std::abs(wanted[k]));
        } else {
          expectSameFloat(got[k], wanted[k]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace unpile
