#include <unpile/sensing/cloud_io.hpp>

#include "cloud_fields.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace unpile {
namespace {

static_assert(std::endian::native == std::endian::little, "binary clouds are written little endian");

// A cloud file's bytes, from one descriptor: mapped read-only when it is a
// regular file (the kernel hands over the page cache's pages, where a copy of a
// 300k-point cloud cost `decide` 1200 fresh pages, page faults being dear in
// virtual machines, and the copy itself); read in pieces otherwise (a pipe, a
// FIFO, an empty file), from the same descriptor, so a FIFO's writer is not lost
// to a second open. A regular file truncated by another process while it is
// being decoded faults the mapping (SIGBUS): the price of not copying it.
class CloudFileBytes {
 public:
  explicit CloudFileBytes(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error("point cloud: cannot open " + path);
    struct stat status {};
    if (::fstat(fd_, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
      void* data = ::mmap(nullptr, static_cast<std::size_t>(status.st_size), PROT_READ, MAP_PRIVATE, fd_, 0);
      if (data != MAP_FAILED) {
        mapped_ = {static_cast<const char*>(data), static_cast<std::size_t>(status.st_size)};
        return;
      }
    }
    std::array<char, 1 << 16> chunk;
    while (true) {
      const ssize_t got = ::read(fd_, chunk.data(), chunk.size());
      if (got > 0) read_.append(chunk.data(), static_cast<std::size_t>(got));
      else if (got == 0) break;
      else if (const int error = errno; error != EINTR) {
        ::close(fd_);
        throw std::runtime_error("point cloud: cannot read " + path + ": " + std::strerror(error));
      }
    }
  }
  ~CloudFileBytes() {
    if (!mapped_.empty()) ::munmap(const_cast<char*>(mapped_.data()), mapped_.size());
    ::close(fd_);
  }
  CloudFileBytes(const CloudFileBytes&) = delete;
  CloudFileBytes& operator=(const CloudFileBytes&) = delete;
  std::string_view bytes() const { return mapped_.empty() ? std::string_view(read_) : mapped_; }

 private:
  int fd_;
  std::string_view mapped_;
  std::string read_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void appendFloat(std::string& out, float v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

void appendDouble(std::string& out, double v) {
  char buffer[40];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

template <class T>
void appendRaw(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace

CloudFormat cloudFormatFromPath(const std::string& path) {
  const std::string p = lower(path);
  auto ends = [&](const std::string& s) { return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0; };
  if (ends(".pcd")) return CloudFormat::pcd;
  if (ends(".ply")) return CloudFormat::ply;
  throw std::invalid_argument("the cloud file name must end in .pcd or .ply");
}

std::string encodeCloud(const std::vector<LabelledPoint>& points, CloudFormat format, bool binary,
                        const CloudHeader& header) {
  const bool organized = header.width > 0;
  if (organized && header.width * header.height != points.size())
    throw std::invalid_argument("an organized cloud of " + std::to_string(header.width) + " x " +
                                std::to_string(header.height) + " needs that many points, not " +
                                std::to_string(points.size()));
  const std::size_t width = organized ? header.width : points.size(), height = organized ? header.height : 1;
  std::string out;
  out.reserve(512 + points.size() * (binary ? 16 : 40));
  const Vec3& t = header.viewpoint_position;
  const Quat q = header.viewpoint_orientation.normalized();
  auto numbers = [&](std::initializer_list<double> values) {
    bool first = true;
    for (double v : values) {
      if (!first) out += ' ';
      first = false;
      appendDouble(out, v);
    }
  };
  if (format == CloudFormat::pcd) {
    out += "# .PCD v0.7 - Point Cloud Data file format\n";
    for (const std::string& c : header.comments) out += "# " + oneLine(c) + "\n";
    out += "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";
    out += "WIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT ";
    numbers({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
    out += "\nPOINTS " + std::to_string(points.size()) + "\nDATA " + (binary ? "binary" : "ascii") + "\n";
  } else {
    out += std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") + " 1.0\n";
    for (const std::string& c : header.comments) out += "comment " + oneLine(c) + "\n";
    if (organized)
      out += "obj_info num_cols " + std::to_string(width) + "\nobj_info num_rows " + std::to_string(height) + "\n";
    out += "element vertex " + std::to_string(points.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\nproperty uint label\n"
           "element camera 1\n";
    for (const char* name : {"view_px", "view_py", "view_pz", "x_axisx", "x_axisy", "x_axisz", "y_axisx", "y_axisy",
                             "y_axisz", "z_axisx", "z_axisy", "z_axisz"})
      out += std::string("property float ") + name + "\n";
    out += "property int viewportx\nproperty int viewporty\nend_header\n";
  }
  for (const LabelledPoint& p : points) {
    if (binary) {
      appendRaw(out, p.x);
      appendRaw(out, p.y);
      appendRaw(out, p.z);
      appendRaw(out, p.label);
    } else {
      appendFloat(out, p.x);
      out += ' ';
      appendFloat(out, p.y);
      out += ' ';
      appendFloat(out, p.z);
      out += ' ';
      out += std::to_string(p.label);
      out += '\n';
    }
  }
  if (format == CloudFormat::ply) {  // the camera element as PCL's PLYWriter writes it: origin, rotation by rows
    const Mat3 r = q.toRotationMatrix();
    const float camera[12] = {float(t.x()),  float(t.y()),  float(t.z()),  float(r(0, 0)), float(r(0, 1)), float(r(0, 2)),
                              float(r(1, 0)), float(r(1, 1)), float(r(1, 2)), float(r(2, 0)), float(r(2, 1)), float(r(2, 2))};
    const std::int32_t viewport[2] = {static_cast<std::int32_t>(width), static_cast<std::int32_t>(height)};
    for (float v : camera) {
      if (binary) appendRaw(out, v);
      else appendFloat(out, v), out += ' ';
    }
    for (std::int32_t v : viewport) {
      if (binary) appendRaw(out, v);
      else out += std::to_string(v) + ' ';
    }
    if (!binary) out.back() = '\n';
  }
  return out;
}

Cloud decodeCloud(std::string_view bytes, CloudFormat format) {
  try {
    return format == CloudFormat::pcd ? cloud::decodePcd(bytes) : cloud::decodePly(bytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("point cloud: ") + e.what());
  }
}

Cloud readCloud(const std::string& path) {
  const CloudFileBytes file(path);
  return decodeCloud(file.bytes(), cloudFormatFromPath(path));
}

}  // namespace unpile
