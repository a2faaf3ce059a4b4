#pragma once
// The pair features of thesis §5.3.2 (eq. 5.10-5.16) for detected objects X, Y
// and the point cloud of the scene:
//   F(X, Y) = [FH(X, Y), FBB(X, Y), FDBAF(X), FDBAF(Y)]   (5.16), 20 values:
//   FH  = [h(X), h(Y)], heights of the centroids above the floor (5.15), m;
//   FBB = BB(X) - BB(Y), BB = [xmin, ymin, zmin, xmax, ymax, zmax] (5.13-5.14), m;
//   FDBAF(X) = [f(cp1) ... f(cp6)] (5.10-5.12), cp = centroid -/+ d along x, y, z.
// The thesis is y up; here z is up, so FBB's third and sixth entries are heights.
#include <unpile/scene/scene.hpp>
#include <unpile/sensing/cloud_io.hpp>
#include <unpile/sensing/scene_cloud.hpp>

#include <array>
#include <string>
#include <vector>

namespace unpile {

struct FeatureOptions {
  double sigma = 0.1;  // m, width of the DBAF Gaussians (eq. 5.10)
  double d = 0.25;     // m, offset of the six interest points from the centroid (eq. 5.11)
};

inline constexpr int kPairFeatureCount = 20;
using PairFeatures = std::array<double, kPairFeatureCount>;
// Column names of PairFeatures, in order (the dataset CSV's feature columns).
const std::array<std::string, kPairFeatureCount>& pairFeatureNames();

// f(cp) of eq. 5.10: the mean over the cloud of the 3-D normal density N(cp; p_k, sigma^2 I),
// in m^-3. (The thesis prints the normaliser as sqrt((2 pi sigma)^3); the density's is
// (2 pi sigma^2)^(3/2). A constant factor either way.) An empty cloud gives 0.
// Points farther than 6 sigma are left out and e^-x is evaluated to 2e-15, so
// the value is the plain sum's within 1e-12 of it plus e^-18 of the peak density
// (features.cpp; tests/learning/features_test.cpp checks both).
double dbaf(const Vec3& cp, const Vec3List& cloud_W, double sigma);

// The same f(cp) for many interest points of one cloud: the points binned once into
// slabs along x (each interest point visits only the slabs within 6 sigma of it) and
// laid out for four-lane arithmetic. Same cloud, same bits on every machine.
class DbafCloud {
 public:
  DbafCloud(const Vec3List& cloud_W, double sigma);
  // The points of a cloud file (finite ones) rotated into W as they are binned,
  // rotatedPoint by rotatedPoint: the same bits as from the rotated list, without it.
  DbafCloud(const std::vector<LabelledPoint>& cloud, const Mat3& R_W, double sigma);
  double operator()(const Vec3& cp) const;

 private:
  // point(k) is the k-th of size_ points in W and x_of(k) its x, the same bits:
  // the passes that find the range and count the slabs need only x.
  template <class PointAt, class XAt>
  void bin(PointAt point, XAt x_of);
  double sigma_;
  std::size_t size_;  // points of the cloud
  double x0_ = 0.0, slab_width_ = 1.0;
  std::vector<std::size_t> slab_start_;  // slab b holds [slab_start_[b], slab_start_[b + 1])
  std::vector<double> x_, y_, z_;        // the points slab by slab, padded with far ones
};

// The height of the floor the pile stands on: the lowest top face among the
// static objects (the container floor), or without static objects the lowest
// point of any object.
double floorHeight(const Scene& scene);

// Features of one detected object, computed once and combined per pair.
struct ObjectFeatures {
  double height = 0.0;               // centroid above the floor (eq. 5.15)
  std::array<double, 6> box{};       // BB (eq. 5.13)
  std::array<double, 6> dbaf{};      // FDBAF (eq. 5.12)
};

ObjectFeatures objectFeatures(const SceneObject& object, double floor_z, const DbafCloud& cloud,
                              const FeatureOptions& options);
PairFeatures pairFeatures(const ObjectFeatures& x, const ObjectFeatures& y);

// Features of every object of `detected` (scene order, movable objects only).
std::vector<ObjectFeatures> detectedFeatures(const Scene& detected, const Vec3List& cloud_W,
                                             const FeatureOptions& options);
// The same from a binned cloud (made with options.sigma).
std::vector<ObjectFeatures> detectedFeatures(const Scene& detected, const DbafCloud& cloud,
                                             const FeatureOptions& options);

}  // namespace unpile
