#pragma once
// Reads a fuzzer's bytes as the numbers a harness needs; past the end every
// read gives zero, so any input is a valid (if dull) case.
#include <unpile/core/types.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace unpile::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::int16_t int16() {
    const std::uint16_t lo = byte(), hi = byte();
    return static_cast<std::int16_t>(lo | (hi << 8));
  }
  // A value in [-range, range] on a grid of 65536 steps: near-equal and equal
  // values (touching faces, coplanar points) are as likely as any other.
  double symmetric(double range) { return range * int16() / 32768.0; }
  // A length in [min, max] spread over the decades between them.
  double logUniform(double min, double max) {
    const double u = byte() / 255.0;
    return min * std::pow(max / min, u);
  }
  Vec3 vec3(double range) {
    const double x = symmetric(range), y = symmetric(range);
    return {x, y, symmetric(range)};
  }
  // A unit quaternion, or the identity for about a third of the inputs (axis-aligned cases).
  Quat orientation() {
    if (byte() % 3 == 0) return Quat::Identity();
    // Read in sequence: the order of a call's arguments is the compiler's
    // choice, and the corpus must replay the same case under gcc and clang.
    const double w = symmetric(1.0), x = symmetric(1.0), y = symmetric(1.0), z = symmetric(1.0);
    Quat q(w, x, y, z);
    if (q.norm() < 1e-3) return Quat::Identity();
    return q.normalized();
  }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// A check that holds for every input; a violation aborts, which libFuzzer and
// the replay test both report as a failure.
#define FUZZ_CHECK(condition)                                                               \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition);    \
      std::abort();                                                                         \
    }                                                                                       \
  } while (0)

}  // namespace unpile::fuzz
