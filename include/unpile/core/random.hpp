#pragma once
// unpile's one source of seeded random numbers: the same numbers with every
// standard library. std::mt19937_64 is fully specified, the std distributions
// are not, so the transforms of its raw 64-bit output are our own.
#include <unpile/core/types.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace unpile {

// SplitMix64 (Steele, Lea, Flood 2014): decorrelates nearby seeds, e.g. to derive
// independent streams from one seed.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Stream `k` of `seed`, its engine seeded apart from the other streams' by
  // SplitMix64, so that work split into items (the rows of a scan) draws the
  // same numbers in any order and on any number of threads.
  static Random stream(std::uint64_t seed, std::uint64_t k) { return Random(splitmix64(splitmix64(seed) ^ k)); }

  // The raw 64-bit engine output.
  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, 1): the top 53 bits of one engine output.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi) (lo when lo == hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (multiply-shift; bias below 2^-53 * n).
  int index(int n) { return static_cast<int>(uniform() * n); }
  // Normal with mean 0 and deviation sigma: Box-Muller on two engine outputs,
  // the first value only.
  double gaussian(double sigma = 1.0) {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]: log(u1) is finite
    const double u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Uniformly distributed rotation (Shoemake 1992, "Uniform random rotations").
  Quat rotation() {
    const double u1 = uniform(), u2 = 2.0 * std::numbers::pi * uniform(), u3 = 2.0 * std::numbers::pi * uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return Quat(a * std::cos(u2), a * std::sin(u2), b * std::sin(u3), b * std::cos(u3)).normalized();  // (w, x, y, z)
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace unpile
