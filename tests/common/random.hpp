#pragma once
// Deterministic random numbers for randomised test cases: the standard
// distributions are implementation-defined, so the transforms of the engine's
// output are written out here (the library's own unpile::Random draws its
// Gaussians differently; these keep the cases the tests were written with).
#include <unpile/core/types.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace unpile::test {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int index(int n) { return static_cast<int>(uniform() * n); }
  bool chance(double p) { return uniform() < p; }
  double gaussian() {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  Vec3 unit() {
    for (;;) {
      const Vec3 v(gaussian(), gaussian(), gaussian());
      if (v.norm() > 1e-6) return v.normalized();
    }
  }
  Mat3 rotation() {
    Quat q(gaussian(), gaussian(), gaussian(), gaussian());
    q.normalize();
    return q.toRotationMatrix();
  }
  Mat3 yaw() { return Eigen::AngleAxisd(uniform(0, 2 * std::numbers::pi), Vec3::UnitZ()).toRotationMatrix(); }
  // A rotation by at most `max_angle` (rad) about a random horizontal axis.
  Mat3 tilt(double max_angle) {
    const double phi = uniform(0, 2 * std::numbers::pi);
    return Eigen::AngleAxisd(uniform(0, max_angle), Vec3(std::cos(phi), std::sin(phi), 0)).toRotationMatrix();
  }
  Vec3 inBall(double radius) {
    for (;;) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.squaredNorm() <= 1.0) return radius * v;
    }
  }

 private:
  std::mt19937_64 engine_;
};

// The pose with rotation R and translation p.
inline Isometry3 pose(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

}  // namespace unpile::test
