// Pair features of thesis §5.3.2 (eq. 5.10-5.16).
#include <unpile/learning/features.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace unpile {

const std::array<std::string, kPairFeatureCount>& pairFeatureNames() {
  static const std::array<std::string, kPairFeatureCount> names = {
      "h_x", "h_y",
      "bb_xmin", "bb_ymin", "bb_zmin", "bb_xmax", "bb_ymax", "bb_zmax",
      "dbaf_x_xm", "dbaf_x_xp", "dbaf_x_ym", "dbaf_x_yp", "dbaf_x_zm", "dbaf_x_zp",
      "dbaf_y_xm", "dbaf_y_xp", "dbaf_y_ym", "dbaf_y_yp", "dbaf_y_zm", "dbaf_y_zp"};
  return names;
}

double dbaf(const Vec3& cp, const Vec3List& cloud_W, double sigma) {
  if (cloud_W.empty()) return 0.0;
  const double inv_two_var = 1.0 / (2.0 * sigma * sigma);
  // Beyond 10 sigma a term is below e^-50 of the nearest: skipping it changes no digit that matters.
  const double cutoff2 = 100.0 * sigma * sigma;
  double sum = 0.0;
  for (const Vec3& p : cloud_W) {
    const double r2 = (cp - p).squaredNorm();
    if (r2 < cutoff2) sum += std::exp(-r2 * inv_two_var);
  }
  const double norm = std::pow(2.0 * std::numbers::pi * sigma * sigma, 1.5);
  return sum / (norm * static_cast<double>(cloud_W.size()));
}

double floorHeight(const Scene& scene) {
  double floor_z = std::numeric_limits<double>::infinity();
  for (const SceneObject& o : scene.objects)
    if (o.is_static) floor_z = std::min(floor_z, o.aabb().max.z());
  if (std::isfinite(floor_z)) return floor_z;
  for (const SceneObject& o : scene.objects) floor_z = std::min(floor_z, o.aabb().min.z());
  return std::isfinite(floor_z) ? floor_z : 0.0;
}

ObjectFeatures objectFeatures(const SceneObject& object, double floor_z, const Vec3List& cloud_W,
                              const FeatureOptions& options) {
  ObjectFeatures f;
  const Vec3 c = object.centreOfMass();
  f.height = c.z() - floor_z;
  const Aabb box = object.aabb();
  for (int k = 0; k < 3; ++k) {
    f.box[k] = box.min[k];
    f.box[k + 3] = box.max[k];
  }
  // cp1..cp6 of eq. 5.11: -d, +d along x, then y, then z.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec3 cp = c;
      cp[axis] += side == 0 ? -options.d : options.d;
      f.dbaf[2 * axis + side] = dbaf(cp, cloud_W, options.sigma);
    }
  return f;
}

PairFeatures pairFeatures(const ObjectFeatures& x, const ObjectFeatures& y) {
  PairFeatures f{};
  f[0] = x.height;
  f[1] = y.height;
  for (int k = 0; k < 6; ++k) {
    f[2 + k] = x.box[k] - y.box[k];
    f[8 + k] = x.dbaf[k];
    f[14 + k] = y.dbaf[k];
  }
  return f;
}

std::vector<ObjectFeatures> detectedFeatures(const Scene& detected, const Vec3List& cloud_W,
                                             const FeatureOptions& options) {
  const double floor_z = floorHeight(detected);
  std::vector<ObjectFeatures> features;
  for (int i : detected.movableObjects())
    features.push_back(objectFeatures(detected.objects[i], floor_z, cloud_W, options));
  return features;
}

}  // namespace unpile
