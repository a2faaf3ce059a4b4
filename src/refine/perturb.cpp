#include <unpile/refine/perturb.hpp>

#include <cmath>
#include <numbers>
#include <random>

namespace unpile {
namespace {

// Box-Muller on the raw 64-bit engine: std::normal_distribution differs between
// standard libraries, and the same seed must give the same scene everywhere.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()(double sigma) {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;          // [0, 1)
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

Scene perturb(const Scene& scene, const PerturbOptions& options) {
  Scene noisy = scene;
  Gaussian noise(options.seed);
  const double sigma_r = options.sigma_rotation_deg * std::numbers::pi / 180.0;
  for (SceneObject& o : noisy.objects) {
    if (o.is_static) continue;
    const Vec3 dt(noise(options.sigma_translation), noise(options.sigma_translation), noise(options.sigma_translation));
    // Noise on the roll, pitch and yaw of the pose: R' = Rz(y+dy) Ry(p+dp) Rx(r+dr).
    const Vec3 ypr = o.X_WO.linear().eulerAngles(2, 1, 0);
    const Vec3 noisy_ypr = ypr + Vec3(noise(sigma_r), noise(sigma_r), noise(sigma_r));
    const Mat3 R = (Eigen::AngleAxisd(noisy_ypr[0], Vec3::UnitZ()) * Eigen::AngleAxisd(noisy_ypr[1], Vec3::UnitY()) *
                    Eigen::AngleAxisd(noisy_ypr[2], Vec3::UnitX())).toRotationMatrix();
    o.X_WO.linear() = R;
    o.X_WO.translation() += dt;
  }
  return noisy;
}

PoseError poseError(const Scene& refined, const Scene& truth, const Scene& initial) {
  PoseError e;
  for (const SceneObject& r : refined.objects) {
    const auto t = truth.find(r.id);
    const auto d = initial.find(r.id);
    if (!t || !d || truth.objects[*t].is_static) continue;
    const Vec3& p_truth = truth.objects[*t].X_WO.translation();
    e.ipe += (initial.objects[*d].X_WO.translation() - p_truth).norm();
    e.rpe += (r.X_WO.translation() - p_truth).norm();
  }
  e.per = e.ipe > 0.0 ? (e.ipe - e.rpe) / e.ipe * 100.0 : 0.0;
  return e;
}

}  // namespace unpile
