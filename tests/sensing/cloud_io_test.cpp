// PCD and PLY clouds: what is written reads back, bit for bit in binary and to
// the same float in ASCII; headers as PCL and PLY readers expect them.
#include <unpile/sensing/cloud_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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
      const auto back = decodeCloud(bytes, format).points;
      ASSERT_EQ(back.size(), points.size());
      for (std::size_t k = 0; k < points.size(); ++k) {
        EXPECT_EQ(back[k].x, points[k].x);
        EXPECT_EQ(back[k].y, points[k].y);
        EXPECT_EQ(back[k].z, points[k].z);
        EXPECT_EQ(back[k].label, points[k].label);
      }
    }
}

// A regular file is mapped, anything else read from the same descriptor: a FIFO
// is opened once, so its writer keeps its reader, and a folder is named.
TEST(CloudIo, ReadsRegularFilesFifosAndNamesWhatItCannotRead) {
  const auto points = samplePoints();
  const std::string bytes = encodeCloud(points, CloudFormat::pcd, true, CloudHeader{});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("unpile-cloud-io-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "cloud.pcd").string(), fifo = (dir / "fifo.pcd").string();
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_EQ(readCloud(file).points.size(), points.size());

  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);  // waits for the reader
    for (std::size_t at = 0; fd >= 0 && at < bytes.size();) {
      const ssize_t put = ::write(fd, bytes.data() + at, std::min<std::size_t>(7, bytes.size() - at));
      if (put <= 0) break;
      at += static_cast<std::size_t>(put);
    }
    if (fd >= 0) ::close(fd);
  });
  std::vector<LabelledPoint> through_fifo;
  EXPECT_NO_THROW(through_fifo = readCloud(fifo).points);
  writer.join();
  ASSERT_EQ(through_fifo.size(), points.size());
  EXPECT_EQ(through_fifo[1].y, points[1].y);

  try {
    readCloud(dir.string());
    ADD_FAILURE() << "a folder read as a cloud";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read " + dir.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(readCloud((dir / "missing.pcd").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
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
  const std::string ply = encodeCloud(samplePoints(), CloudFormat::ply, false, header);
  EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("element vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uint label\n"
                     "element camera 1\nproperty float view_px\n"),
            std::string::npos);
  EXPECT_NE(ply.find("end_header\n0 0 0 0\n1.25 -2.5 3e-07 7\n"), std::string::npos);
  EXPECT_NE(ply.find("\n-0.5 0 1.2 1 0 0 0 1 0 0 0 1 4 1\n"), std::string::npos);  // origin, rotation rows, viewport
}

TEST(CloudIo, OrganizedCloudsKeepTheirGridAndPose) {
  std::vector<LabelledPoint> grid;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 6; ++i) grid.push_back(i == 4 ? LabelledPoint{nan, nan, nan, 0} : LabelledPoint{i * 0.5f, 1, 2, 3});
  CloudHeader header;
  header.width = 3;
  header.height = 2;
  header.viewpoint_position = Vec3(1, -2, 0.5);
  header.viewpoint_orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(0.6, 0.0, 0.8)));
  for (CloudFormat format : {CloudFormat::pcd, CloudFormat::ply})
    for (bool binary : {false, true}) {
      const Cloud back = decodeCloud(encodeCloud(grid, format, binary, header), format);
      ASSERT_EQ(back.points.size(), 6u);
      EXPECT_TRUE(std::isnan(back.points[4].x) && std::isnan(back.points[4].z));
      EXPECT_EQ(back.points[5].x, 2.5f);
      EXPECT_EQ(back.header.width, 3u);
      EXPECT_EQ(back.header.height, 2u);
      EXPECT_NEAR((back.header.viewpoint_position - header.viewpoint_position).norm(), 0.0, 1e-6);
      EXPECT_NEAR(back.header.viewpoint_orientation.angularDistance(header.viewpoint_orientation), 0.0, 1e-6);
    }
  header.width = 4;
  EXPECT_THROW(encodeCloud(grid, CloudFormat::pcd, true, header), std::invalid_argument);
}

TEST(CloudIo, ReadsForeignLayouts) {
  // PCL's usual XYZRGB ascii layout, no label.
  const std::string pcd =
      "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3 4.2e6\n-1 -2 -3 0\n";
  const auto p = decodeCloud(pcd, CloudFormat::pcd).points;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].x, -1.0f);
  EXPECT_EQ(p[0].label, 0u);
  EXPECT_THROW(decodeCloud("VERSION .7\nFIELDS x y\nPOINTS 1\nDATA ascii\n1 2\n", CloudFormat::pcd), std::runtime_error);
  EXPECT_THROW(decodeCloud("not a ply", CloudFormat::ply), std::runtime_error);
}

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// The message of what decodeCloud throws, "" when it reads the bytes.
std::string errorOf(const std::string& bytes, CloudFormat format) {
  try {
    decodeCloud(bytes, format);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(CloudIo, PcdPaddingAndCountsAreSkipped) {
  // A label before x, a 3-byte padding field `_` and a COUNT 2 double field after z.
  std::string pcd = "VERSION 0.7\nFIELDS label x _ y z pair\nSIZE 2 4 1 4 4 8\nTYPE U F U F F F\nCOUNT 1 1 3 1 1 2\n"
                    "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  for (int i = 0; i < 2; ++i) {
    put<std::uint16_t>(pcd, static_cast<std::uint16_t>(40 + i));
    put(pcd, 1.5f + i);
    pcd += "pad";
    put(pcd, -2.0f);
    put(pcd, 0.25f * i);
    put(pcd, 9.0);
    put(pcd, 10.0);
  }
  const Cloud c = decodeCloud(pcd, CloudFormat::pcd);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1].x, 2.5f);
  EXPECT_EQ(c.points[1].y, -2.0f);
  EXPECT_EQ(c.points[1].z, 0.25f);
  EXPECT_EQ(c.points[1].label, 41u);
  EXPECT_EQ(c.header.width, 0u);  // one row: not organized
  pcd.resize(pcd.size() - 1);
  EXPECT_NE(errorOf(pcd, CloudFormat::pcd).find("fewer than POINTS 2"), std::string::npos);
  const std::string ascii = "FIELDS x y z normal\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 3\nWIDTH 1\nHEIGHT 1\n"
                            "POINTS 1\nDATA ascii\nnan 2 3 0 0 1\n";
  EXPECT_TRUE(std::isnan(decodeCloud(ascii, CloudFormat::pcd).points[0].x));
}

TEST(CloudIo, BadPcdHeadersAreNamed) {
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  EXPECT_NE(errorOf(fields + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n", CloudFormat::pcd).find("WIDTH x HEIGHT"),
            std::string::npos);
  EXPECT_NE(errorOf("FIELDS x y z\nSIZE 4 4\nDATA ascii\n", CloudFormat::pcd).find("SIZE has 2 entries for 3"),
            std::string::npos);
  EXPECT_NE(errorOf("FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nPOINTS 0\nDATA ascii\n", CloudFormat::pcd)
                .find("field 'z': unsupported type F2"),
            std::string::npos);
  EXPECT_NE(errorOf(fields + "POINTS 1\nDATA ascii\n1 2 x\n", CloudFormat::pcd).find("bad number 'x'"),
            std::string::npos);
  EXPECT_NE(errorOf(fields + "POINTS 1\nDATA lzma\n", CloudFormat::pcd).find("DATA lzma"), std::string::npos);
  // Counts far beyond the data are errors, not huge allocations.
  EXPECT_NE(errorOf(fields + "POINTS 1000000000000000\nDATA ascii\n1 2 3\n", CloudFormat::pcd)
                .find("ascii data ends at point 1 of 1000000000000000"),
            std::string::npos);
  EXPECT_NE(errorOf(fields + "POINTS 1000000000000000\nDATA binary\n", CloudFormat::pcd).find("fewer than POINTS"),
            std::string::npos);
  std::string lzf = fields + "POINTS 1\nDATA binary_compressed\n";
  put<std::uint32_t>(lzf, 3);
  put<std::uint32_t>(lzf, 12);
  lzf += std::string("\x0b\x01\x02", 3);  // a run of 12 literals with 2 of them there
  EXPECT_NE(errorOf(lzf, CloudFormat::pcd).find("corrupt LZF data"), std::string::npos);
}

// LZF by hand: three literals, then a back reference of 6 bytes 3 back (overlapping its own output).
TEST(CloudIo, LzfBackReferencesMayOverlap) {
  std::string pcd = "FIELDS x _ y z\nSIZE 4 1 4 4\nTYPE F U F F\nCOUNT 1 1 1 1\nPOINTS 1\nDATA binary_compressed\n";
  // x = 1.0f (00 00 80 3f), _ = 0x00, then y and z = the 4 bytes before them: 00 80 3f 00 -> a back reference.
  const std::string packed("\x04\x00\x00\x80\x3f\x00\xc0\x03", 8);  // 5 literals; 8 bytes from 4 back
  put<std::uint32_t>(pcd, static_cast<std::uint32_t>(packed.size()));
  put<std::uint32_t>(pcd, 13);
  pcd += packed;
  const Cloud c = decodeCloud(pcd, CloudFormat::pcd);
  ASSERT_EQ(c.points.size(), 1u);
  float yz;
  const char bytes[4] = {'\x00', '\x80', '\x3f', '\x00'};
  std::memcpy(&yz, bytes, 4);
  EXPECT_EQ(c.points[0].x, 1.0f);
  EXPECT_EQ(c.points[0].y, yz);
  EXPECT_EQ(c.points[0].z, yz);
}

TEST(CloudIo, PlyElementsInAnyOrder) {
  // A face element before the vertices, extra vertex properties of other types around x y z.
  const std::string header = "element face 2\nproperty list uchar int vertex_indices\n"
                             "element vertex 3\nproperty double z\nproperty uchar red\nproperty float x\n"
                             "property list uchar float extra\nproperty int label\nproperty float y\n"
                             "element camera 1\nproperty float view_px\nproperty float view_py\nproperty float view_pz\n"
                             "end_header\n";
  const std::string ascii = "ply\nformat ascii 1.0\ncomment faces first\n" + header +
                            "3 0 1 2\n4 0 1 2 2\n"
                            "0.5 255 1 0 3 -1\n1.5 0 2 2 7 7 4 -2\n2.5 1 3 1 9 5 -3\n"
                            "4 5 6\n";
  std::string binary = "ply\nformat binary_little_endian 1.0\n" + header;
  for (int f = 0; f < 2; ++f) {
    put<std::uint8_t>(binary, 3);
    for (int k = 0; k < 3; ++k) put<std::int32_t>(binary, k);
  }
  const double z[3] = {0.5, 1.5, 2.5};
  const float x[3] = {1, 2, 3}, y[3] = {-1, -2, -3};
  const std::int32_t label[3] = {3, 4, 5};
  for (int i = 0; i < 3; ++i) {
    put(binary, z[i]);
    put<std::uint8_t>(binary, 9);
    put(binary, x[i]);
    put<std::uint8_t>(binary, static_cast<std::uint8_t>(i));
    for (int k = 0; k < i; ++k) put(binary, 8.0f);
    put(binary, label[i]);
    put(binary, y[i]);
  }
  for (float v : {4.0f, 5.0f, 6.0f}) put(binary, v);
  for (const std::string& bytes : {ascii, binary}) {
    const Cloud c = decodeCloud(bytes, CloudFormat::ply);
    ASSERT_EQ(c.points.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(c.points[i].x, x[i]);
      EXPECT_EQ(c.points[i].y, y[i]);
      EXPECT_EQ(c.points[i].z, static_cast<float>(z[i]));
    }
    EXPECT_EQ(c.points[1].label, 4u);
    EXPECT_EQ(c.header.viewpoint_position, Vec3(4, 5, 6));
  }
  EXPECT_NE(errorOf(binary.substr(0, binary.size() - 13), CloudFormat::ply).find("ends in element 'vertex'"),
            std::string::npos);
  // Big endian: the same values byte-swapped.
  std::string big = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n";
  big += std::string("\x3f\x80\x00\x00\x40\x00\x00\x00\xc0\x40\x00\x00", 12);
  EXPECT_EQ(decodeCloud(big, CloudFormat::ply).points[0].z, -3.0f);
}

TEST(CloudIo, BadPlyHeadersAreNamed) {
  const std::string start = "ply\nformat ascii 1.0\n";
  EXPECT_NE(errorOf(start + "element vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
                    CloudFormat::ply)
                .find("PLY vertex element has no x y z fields"),
            std::string::npos);
  EXPECT_NE(errorOf(start + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0\n", CloudFormat::ply)
                .find("one vertex element, it has 0"),
            std::string::npos);
  EXPECT_NE(errorOf(start + "element vertex 1\nproperty float x\nproperty float y\nproperty half z\nend_header\n",
                    CloudFormat::ply)
                .find("property 'z' has unknown type 'half'"),
            std::string::npos);
  EXPECT_NE(errorOf(start + "element vertex 1\nproperty list uchar float x\nproperty float y\nproperty float z\n"
                    "end_header\n1 0 0 0\n", CloudFormat::ply)
                .find("vertex property 'x' is a list"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat binary_middle_endian 1.0\nend_header\n", CloudFormat::ply).find("binary_middle_endian"),
            std::string::npos);
  EXPECT_NE(errorOf(start + "element vertex 3\nend_header\n", CloudFormat::ply).find("no x y z"), std::string::npos);
  std::string camera = "element vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement camera 1\n";
  for (const char* axis : {"x_axisx", "x_axisy", "x_axisz", "y_axisx", "y_axisy", "y_axisz", "z_axisx", "z_axisy", "z_axisz"})
    camera += std::string("property float ") + axis + "\n";
  EXPECT_NE(errorOf(start + camera + "end_header\n1 0 0 0 1 0 0 0 2\n", CloudFormat::ply).find("not a rotation"),
            std::string::npos);
  EXPECT_EQ(errorOf(start + camera + "end_header\n0 1 0 -1 0 0 0 0 1\n", CloudFormat::ply), "");
  // An element without properties holds nothing, whatever its count; one with a huge count runs out of data.
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  EXPECT_EQ(decodeCloud(start + "element empty 1000000000000000000\nelement vertex 1\n" + xyz + "end_header\n1 2 3\n",
                        CloudFormat::ply)
                .points.size(),
            1u);
  EXPECT_NE(errorOf(start + "element vertex 1000000000000000000\n" + xyz + "end_header\n1 2 3\n", CloudFormat::ply)
                .find("exceeds the file size"),
            std::string::npos);
  EXPECT_NE(errorOf(start + "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
                    "1 2 3\n", CloudFormat::ply)
                .find("ends in element 'vertex' property 'x'"),
            std::string::npos);
}

}  // namespace
}  // namespace unpile
