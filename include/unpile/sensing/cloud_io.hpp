#pragma once
// Point clouds as PCD (PCL's format, v0.7) or PLY: fields x y z (float32, metres)
// and label (uint32, the index of the object a point was measured on).
#include <unpile/core/types.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace unpile {

struct LabelledPoint {
  float x = 0, y = 0, z = 0;
  std::uint32_t label = 0;
};

enum class CloudFormat { pcd, ply };

struct CloudHeader {
  // PCD VIEWPOINT / PLY comment: the sensor pose the points were taken from.
  Vec3 viewpoint_position = Vec3::Zero();
  Quat viewpoint_orientation = Quat::Identity();
  std::vector<std::string> comments;  // one line each
};

// The format from the file name's extension (.pcd or .ply, any case);
// throws std::invalid_argument otherwise.
CloudFormat cloudFormatFromPath(const std::string& path);

// The whole file as bytes. Binary PCD is "DATA binary" (little endian, as PCL
// writes it); binary PLY is binary_little_endian 1.0. ASCII numbers are the
// shortest decimal that reads back to the same float.
std::string encodeCloud(const std::vector<LabelledPoint>& points, CloudFormat format, bool binary,
                        const CloudHeader& header = {});

// Reads what encodeCloud writes (and PCD/PLY files with float x y z and an
// optional uint32 or int32 label, other fields skipped). Throws std::runtime_error.
std::vector<LabelledPoint> decodeCloud(const std::string& bytes, CloudFormat format);
std::vector<LabelledPoint> readCloud(const std::string& path);

}  // namespace unpile
