#include <unpile/core/random.hpp>
#include <unpile/refine/perturb.hpp>

#include <numbers>

namespace unpile {
namespace {

// Three draws in a fixed order (z, y, x: GCC's order of the constructor arguments
// when the bundled noisy scenes were made), whatever the compiler evaluates first.
Vec3 gaussianVec3(Random& random, double sigma) {
  const double z = random.gaussian(sigma);
  const double y = random.gaussian(sigma);
  const double x = random.gaussian(sigma);
  return {x, y, z};
}

}  // namespace

Scene perturb(const Scene& scene, const PerturbOptions& options) {
  Scene noisy = scene;
  Random random(options.seed);
  const double sigma_t = options.sigma_translation;
  const double sigma_r = options.sigma_rotation_deg * std::numbers::pi / 180.0;
  for (SceneObject& o : noisy.objects) {
    if (o.is_static) continue;
    const Vec3 dt = gaussianVec3(random, sigma_t);
    // Noise on the roll, pitch and yaw of the pose: R' = Rz(y+dy) Ry(p+dp) Rx(r+dr).
    const Vec3 ypr = o.X_WO.linear().eulerAngles(2, 1, 0);
    const Vec3 noisy_ypr = ypr + gaussianVec3(random, sigma_r);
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
