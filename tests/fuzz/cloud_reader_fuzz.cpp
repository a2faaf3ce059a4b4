// Fuzz harness: the PCD and PLY readers (the first byte picks the format) on
// arbitrary bytes. Bad files end in std::runtime_error, never a crash or an
// allocation the file does not pay for; a cloud that reads is written in both
// encodings and reads back the same.
#include <unpile/sensing/cloud_io.hpp>

#include "fuzz_input.hpp"

#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  if (size == 0) return 0;
  const CloudFormat format = data[0] % 2 ? CloudFormat::ply : CloudFormat::pcd;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<LabelledPoint> points;
  try {
    points = decodeCloud(bytes, format).points;
  } catch (const std::runtime_error&) {
    return 0;
  }
  auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  for (bool binary : {false, true}) {
    const std::vector<LabelledPoint> again = decodeCloud(encodeCloud(points, format, binary), format).points;
    FUZZ_CHECK(again.size() == points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      FUZZ_CHECK(again[i].label == points[i].label);
      FUZZ_CHECK(same(again[i].x, points[i].x) && same(again[i].y, points[i].y) && same(again[i].z, points[i].z));
    }
  }
  return 0;
}
