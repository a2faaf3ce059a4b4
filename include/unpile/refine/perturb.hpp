#pragma once
// Simulated detection noise (thesis §4.3.1) and the pose error measures (eqs. 4.3-4.5).
#include <unpile/scene/scene.hpp>

#include <cstdint>

namespace unpile {

struct PerturbOptions {
  double sigma_translation = 0.05;  // m, per translation component
  double sigma_rotation_deg = 5.0;  // degrees, per Euler angle (roll, pitch, yaw)
  std::uint64_t seed = 0;
};

// Gaussian noise on each translation component and Euler angle of every movable
// object; static objects are untouched. Same seed, same output on every platform.
Scene perturb(const Scene& scene, const PerturbOptions& options);

struct PoseError {
  double ipe = 0.0;  // initial pose error, sum |t_detected - t_truth| (m), eq. 4.4
  double rpe = 0.0;  // refined pose error, sum |t_refined - t_truth| (m), eq. 4.5
  double per = 0.0;  // pose error reduction (IPE - RPE) / IPE * 100 (%), eq. 4.3
};

// Objects are matched by id; those missing from `truth` or static are skipped.
PoseError poseError(const Scene& refined, const Scene& truth, const Scene& initial);

}  // namespace unpile
