// Reads a cloud unpile wrote with PCL and prints what PCL sees: size, organized
// width x height, sensor origin and orientation, the first points. Not built by
// CMake; see tests/data/clouds/README.md.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string path = argv[1];
  // The PCLPointCloud2 readers: PCL 1.13's PointCloud<T> PLY reader drops the pose in fromPCLPointCloud2.
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f o;
  Eigen::Quaternionf q;
  const bool ply = path.size() > 4 && path.substr(path.size() - 4) == ".ply";
  if ((ply ? pcl::io::loadPLYFile(path, blob, o, q) : pcl::io::loadPCDFile(path, blob, o, q)) != 0) return 1;
  pcl::PointCloud<pcl::PointXYZL> c;
  pcl::fromPCLPointCloud2(blob, c);
  std::printf("points %zu width %u height %u\norigin %.9g %.9g %.9g\norientation xyzw %.9g %.9g %.9g %.9g\n",
              c.size(), c.width, c.height, o.x(), o.y(), o.z(), q.x(), q.y(), q.z(), q.w());
  for (std::size_t i = 0; i < c.size() && i < 4; ++i)
    std::printf("%.9g %.9g %.9g %u\n", c[i].x, c[i].y, c[i].z, c[i].label);
  return 0;
}
