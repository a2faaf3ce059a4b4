// PCD and PLY clouds: what is written reads back, bit for bit in binary and to
// the same float in ASCII; headers as PCL and PLY readers expect them.
#include <unpile/sensing/cloud_io.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace unpile {
namespace {

std::vector<LabelledPoint> samplePoints() {
  return {{0.0f, 0.0f, 0.0f, 0}, {1.25f, -2.5f, 3.0e-7f, 7}, {5.898f, 1.176f, 2.393f, 4294967295u},
          {-0.1f, 0.333333343f, 1e10f, 12}};
}

TEST(CloudIo, FormatsFromTheFileName) {
  EXPECT_EQ(cloudFormatFromPath("a/b.pcd"), CloudFormat::pcd);
  EXPECT_EQ(cloudFormatFromPath("B.PLY"), CloudFormat::ply);
  EXPECT_THROW(cloudFormatFromPath("cloud.xyz"), std::invalid_argument);
  EXPECT_THROW(cloudFormatFromPath("pcd"), std::invalid_argument);
}

TEST(CloudIo, RoundTripsInEveryFormat) {
  const auto points = samplePoints();
  for (CloudFormat format : {CloudFormat::pcd, CloudFormat::ply})
    for (bool binary : {false, true}) {
      CloudHeader header;
      header.comments = {"a comment\nwith a newline"};
      const std::string bytes = encodeCloud(points, format, binary, header);
      const auto back = decodeCloud(bytes, format);
      ASSERT_EQ(back.size(), points.size());
      for (std::size_t k = 0; k < points.size(); ++k) {
        EXPECT_EQ(back[k].x, points[k].x);
        EXPECT_EQ(back[k].y, points[k].y);
        EXPECT_EQ(back[k].z, points[k].z);
        EXPECT_EQ(back[k].label, points[k].label);
      }
    }
}

TEST(CloudIo, PcdHeaderFollowsPcl) {
  CloudHeader header;
  header.viewpoint_position = Vec3(-0.5, 0, 1.2);
  const std::string bytes = encodeCloud(samplePoints(), CloudFormat::pcd, true, header);
  EXPECT_NE(bytes.find("\nVERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 4\n"
                       "HEIGHT 1\nVIEWPOINT -0.5 0 1.2 1 0 0 0\nPOINTS 4\nDATA binary\n"),
            std::string::npos);
  const std::size_t data = bytes.find("DATA binary\n") + 12;
  EXPECT_EQ(bytes.size() - data, 4u * 16u);
  const std::string ply = encodeCloud(samplePoints(), CloudFormat::ply, false);
  EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("element vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uint label\n"
                     "end_header\n0 0 0 0\n1.25 -2.5 3e-07 7\n"),
            std::string::npos);
}

TEST(CloudIo, ReadsForeignLayouts) {
  // PCL's usual XYZRGB ascii layout, no label.
  const std::string pcd =
      "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3 4.2e6\n-1 -2 -3 0\n";
  const auto p = decodeCloud(pcd, CloudFormat::pcd);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].x, -1.0f);
  EXPECT_EQ(p[0].label, 0u);
  EXPECT_THROW(decodeCloud("VERSION .7\nFIELDS x y\nPOINTS 1\nDATA ascii\n1 2\n", CloudFormat::pcd), std::runtime_error);
  EXPECT_THROW(decodeCloud("VERSION .7\nFIELDS x y z\nPOINTS 1\nDATA binary_compressed\n", CloudFormat::pcd),
               std::runtime_error);
  EXPECT_THROW(decodeCloud("not a ply", CloudFormat::ply), std::runtime_error);
}

}  // namespace
}  // namespace unpile
