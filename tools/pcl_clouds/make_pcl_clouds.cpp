// Writes the PCL reference clouds of tests/data/clouds with PCL itself (not built
// by CMake; PCL is not a dependency). The points are knownPoint(i) below, which
// tests/sensing/pcl_clouds_test.cpp computes again; see tests/data/clouds/README.md.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

constexpr int kCols = 4, kRows = 3;

// Point i of the 4 x 3 grid; every fifth has no return (NaN) in the organized clouds.
pcl::PointXYZL knownPoint(int i, bool organized) {
  pcl::PointXYZL p;
  p.x = -0.5f + 0.25f * (i % kCols) + 1e-3f * i;
  p.y = 0.125f * (i / kCols) - 0.0625f * i;
  p.z = 1.0f + 0.1f * i;
  p.label = 7u * i;
  if (organized && i % 5 == 1) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  return p;
}

template <class Cloud>
void setPose(Cloud& c) {
  c.sensor_origin_ = Eigen::Vector4f(-0.5f, 0.25f, 1.5f, 0.0f);
  c.sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f(0.0f, 0.6f, 0.8f)));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  for (bool organized : {false, true}) {
    pcl::PointCloud<pcl::PointXYZL> c;
    for (int i = 0; i < kCols * kRows; ++i) c.push_back(knownPoint(i, organized));
    if (organized) {
      c.width = kCols;
      c.height = kRows;
      c.is_dense = false;
    }
    setPose(c);
    const std::string name = dir + (organized ? "/organized_" : "/xyzl_");
    pcl::io::savePCDFileASCII(name + "ascii.pcd", c);
    pcl::io::savePCDFileBinary(name + "binary.pcd", c);
    pcl::io::savePCDFileBinaryCompressed(name + "binary_compressed.pcd", c);
    pcl::io::savePLYFileASCII(name + "ascii.ply", c);
    pcl::io::savePLYFileBinary(name + "binary.ply", c);
  }
  // Fields around x y z: colour, normals (PCL pads PointNormal and PointXYZRGBNormal).
  pcl::PointCloud<pcl::PointXYZRGBNormal> n;
  for (int i = 0; i < kCols * kRows; ++i) {
    const pcl::PointXYZL k = knownPoint(i, false);
    pcl::PointXYZRGBNormal p;
    p.x = k.x, p.y = k.y, p.z = k.z;
    p.r = 10 * i, p.g = 255 - i, p.b = 3;
    p.normal_x = 0.0f, p.normal_y = 0.6f, p.normal_z = 0.8f, p.curvature = 0.01f * i;
    n.push_back(p);
  }
  setPose(n);
  pcl::io::savePCDFileBinaryCompressed(dir + "/xyzrgbnormal_binary_compressed.pcd", n);
  pcl::io::savePCDFileBinary(dir + "/xyzrgbnormal_binary.pcd", n);
  pcl::io::savePLYFileBinary(dir + "/xyzrgbnormal_binary.ply", n);
  return 0;
}
