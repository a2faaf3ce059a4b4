#pragma once
// Point clouds as PCD (PCL's format, v0.7) or PLY: fields x y z (float32, metres)
// and label (uint32, the index of the object a point was measured on).
//
// Reading takes what PCL and Open3D write: PCD ascii, binary and
// binary_compressed (LZF), any fields in any order (x y z float32 or float64,
// an optional integer label; rgb, normals, padding `_` and COUNT > 1 skipped),
// organized clouds (WIDTH x HEIGHT, NaN where the sensor had no return); PLY
// ascii and binary of either endianness with its elements in any order (faces,
// PCL's camera element), list properties skipped.
#include <unpile/core/types.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace unpile {

struct LabelledPoint {
  float x = 0, y = 0, z = 0;
  std::uint32_t label = 0;
};

enum class CloudFormat { pcd, ply };

struct CloudHeader {
  // The sensor pose the points were taken from: PCD VIEWPOINT; in PLY PCL's
  // camera element (view_p*, *_axis*; read also from unpile's older
  // "comment viewpoint tx ty tz qw qx qy qz").
  Vec3 viewpoint_position = Vec3::Zero();
  Quat viewpoint_orientation = Quat::Identity();
  // Organized cloud: `width` columns by `height` rows, points row by row, NaN
  // x y z for no return. width 0 is an unorganized cloud (width = its size, height 1).
  std::size_t width = 0, height = 1;
  std::vector<std::string> comments;  // one line each; written, not read
};

struct Cloud {
  std::vector<LabelledPoint> points;  // as in the file, NaN points of organized clouds included
  CloudHeader header;                 // comments left empty
};

// The format from the file name's extension (.pcd or .ply, any case);
// throws std::invalid_argument otherwise.
CloudFormat cloudFormatFromPath(const std::string& path);

// The whole file as bytes. Binary PCD is "DATA binary" (little endian, as PCL
// writes it); binary PLY is binary_little_endian 1.0. ASCII numbers are the
// shortest decimal that reads back to the same float. An organized header
// (width > 0) needs width x height points.
std::string encodeCloud(const std::vector<LabelledPoint>& points, CloudFormat format, bool binary,
                        const CloudHeader& header = {});

// Throws std::runtime_error saying what is wrong with the file.
Cloud decodeCloud(std::string_view bytes, CloudFormat format);
Cloud readCloud(const std::string& path);

}  // namespace unpile
