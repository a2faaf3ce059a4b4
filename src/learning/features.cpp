// Pair features of thesis §5.3.2 (eq. 5.10-5.16).
#include <unpile/learning/features.hpp>

#include "core/huge_pages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace unpile {

const std::array<std::string, kPairFeatureCount>& pairFeatureNames() {
  static const std::array<std::string, kPairFeatureCount> names = {
      "h_x", "h_y",
      "bb_xmin", "bb_ymin", "bb_zmin", "bb_xmax", "bb_ymax", "bb_zmax",
      "dbaf_x_xm", "dbaf_x_xp", "dbaf_x_ym", "dbaf_x_yp", "dbaf_x_zm", "dbaf_x_zp",
      "dbaf_y_xm", "dbaf_y_xp", "dbaf_y_ym", "dbaf_y_yp", "dbaf_y_zm", "dbaf_y_zp"};
  return names;
}

namespace {

// Terms farther than kCutoffSigmas sigma are left out: each is below e^-18 (1.5e-8) of
// the density's peak, so f(cp) loses less than 1.5e-8 of the peak 1/(2 pi sigma^2)^(3/2)
// whatever the cloud (f is a mean over the cloud's points).
constexpr double kCutoffSigmas = 6.0;
constexpr double kMaxExponent = 0.5 * kCutoffSigmas * kCutoffSigmas;
// Slabs along x of this many sigma (fewer when the cloud is very wide): an interest point
// visits only the slabs within the cut-off of it.
constexpr double kSlabSigmas = 1.0;
constexpr int kMaxSlabs = 4096;
// Padding: a point this far from any interest point adds exactly 0.
constexpr double kFarAway = 1e30;

// Four lanes of GCC/Clang vector extensions: plain IEEE operations lane by lane, so the
// bits do not depend on how the target splits them (SSE2, AVX) or on the clone chosen.
using Lanes = double __attribute__((vector_size(32)));
using LaneBits = std::int64_t __attribute__((vector_size(32)));

// e^-x lane by lane for 0 <= x <= kMaxExponent, relative error below 2e-15: x = n ln 2 - r
// with |r| <= ln 2 / 2, e^r by its Taylor series to r^13, 2^-n put into the exponent bits.
// In place: Lanes passed by value would cross the ABI that -Wpsabi warns about.
[[gnu::always_inline]] inline void expMinus(Lanes& x) {
  constexpr double kRoundShift = 0x1.8p52;  // t = y + this holds round(y) in its low mantissa bits
  constexpr double kLn2Hi = 0x1.62e42fefa3800p-1, kLn2Lo = 0x1.ef35793c76730p-45;
  const Lanes t = x * std::numbers::log2e + kRoundShift;
  const Lanes n = t - kRoundShift;
  const Lanes r = (n * kLn2Hi - x) + n * kLn2Lo;
  Lanes p = r * (1.0 / 6227020800.0) + 1.0 / 479001600.0;  // 1/13!, 1/12!
  for (const double c : {1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0,
                         1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0})
    p = p * r + c;
  const LaneBits one = {0x3FF0000000000000, 0x3FF0000000000000, 0x3FF0000000000000, 0x3FF0000000000000};
  x = p * reinterpret_cast<Lanes>(one - (reinterpret_cast<LaneBits>(t) << 52));
}

}  // namespace

DbafCloud::DbafCloud(const Vec3List& cloud_W, double sigma) : sigma_(sigma), size_(cloud_W.size()) {
  bin([&](std::size_t k) -> const Vec3& { return cloud_W[k]; }, [&](std::size_t k) { return cloud_W[k].x(); });
}

DbafCloud::DbafCloud(const std::vector<LabelledPoint>& cloud, const Mat3& R_W, double sigma)
    : sigma_(sigma), size_(cloud.size()) {
  bin([&](std::size_t k) { return rotatedPoint(R_W, cloud[k]); }, [&](std::size_t k) { return rotatedX(R_W, cloud[k]); });
}

template <class PointAt, class XAt>
void DbafCloud::bin(PointAt point, XAt x_of) {
  if (!(sigma_ > 0 && std::isfinite(sigma_))) throw std::invalid_argument("DBAF: sigma must be a positive distance");
  if (size_ == 0) return;
  double lo = x_of(0), hi = lo;
  for (std::size_t k = 0; k < size_; ++k) {
    const double x = x_of(k);
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("DBAF: the cloud has a point that is not finite");
  x0_ = lo;
  slab_width_ = std::max(kSlabSigmas * sigma_, (hi - lo) / (kMaxSlabs - 1));
  const int slabs = static_cast<int>((hi - lo) / slab_width_) + 1;
  // Computed twice rather than kept: a list of 300k slab numbers is 300 fresh pages.
  const auto slab_of = [&](double x) { return std::min(static_cast<int>((x - lo) / slab_width_), slabs - 1); };
  std::vector<std::size_t> count(slabs, 0);
  for (std::size_t k = 0; k < size_; ++k) ++count[slab_of(x_of(k))];
  // Each slab starts on a multiple of 4 and is padded with far points: whole lanes only.
  slab_start_.assign(slabs + 1, 0);
  for (int b = 0; b < slabs; ++b) slab_start_[b + 1] = slab_start_[b] + (count[b] + 3) / 4 * 4;
  for (std::vector<double>* coordinate : {&x_, &y_, &z_}) {
    reserveOnHugePages(*coordinate, slab_start_.back());
    coordinate->assign(slab_start_.back(), kFarAway);
  }
  std::vector<std::size_t> next(slab_start_.begin(), slab_start_.end() - 1);
  for (std::size_t k = 0; k < size_; ++k) {  // cloud order within a slab
    const Vec3 p = point(k);
    const std::size_t at = next[slab_of(x_of(k))]++;  // as counted, whatever the bits
    x_[at] = p.x();
    y_[at] = p.y();
    z_[at] = p.z();
  }
}

namespace {

// What DbafCloud::operator() sums over: the slabs within reach of one point.
struct SlabSum {
  double inv_two_var, reach, x0, slab_width;
  const std::vector<std::size_t>& slab_start;
  const double *x, *y, *z;

  // The sum of e^-(|cp - p|^2 / 2 sigma^2) over the points within reach, four lanes at a time.
  [[gnu::always_inline]] inline double operator()(const Vec3& cp) const {
    const int last = static_cast<int>(slab_start.size()) - 2;
    const auto slab = [&](double at) {
      return std::clamp(static_cast<int>(std::floor((at - x0) / slab_width)), 0, last);
    };
    Lanes sum = {0, 0, 0, 0};
    if (cp.x() + reach >= x0 && cp.x() - reach <= x0 + slab_width * (last + 1)) {
      const Lanes cut = {kMaxExponent, kMaxExponent, kMaxExponent, kMaxExponent};
      for (std::size_t k = slab_start[slab(cp.x() - reach)], end = slab_start[slab(cp.x() + reach) + 1]; k < end;
           k += 4) {
        Lanes px, py, pz;
        std::memcpy(&px, x + k, sizeof px);
        std::memcpy(&py, y + k, sizeof py);
        std::memcpy(&pz, z + k, sizeof pz);
        const Lanes dx = cp.x() - px, dy = cp.y() - py, dz = cp.z() - pz;
        const Lanes e = (dx * dx + dy * dy + dz * dz) * inv_two_var;
        const LaneBits inside = e < cut;
        Lanes term = reinterpret_cast<Lanes>((reinterpret_cast<LaneBits>(e) & inside) |
                                             (reinterpret_cast<LaneBits>(cut) & ~inside));
        expMinus(term);
        sum += reinterpret_cast<Lanes>(reinterpret_cast<LaneBits>(term) & inside);
      }
    }
    return (sum[0] + sum[1]) + (sum[2] + sum[3]);
  }
};

// Compiled twice: for AVX2 (the same IEEE operations on wider registers, no FMA:
// the same bits) and for any x86-64, chosen at run time. Dispatched by hand, not
// by target_clones, which Clang emits under a name that callers in other files
// do not see.
__attribute__((target("avx2"))) double slabSumAvx2(const SlabSum& sum, const Vec3& cp) { return sum(cp); }
double slabSumAnyCpu(const SlabSum& sum, const Vec3& cp) { return sum(cp); }

}  // namespace

double DbafCloud::operator()(const Vec3& cp) const {
  if (size_ == 0) return 0.0;
  static const bool avx2 = __builtin_cpu_supports("avx2");
  const SlabSum sum{1.0 / (2.0 * sigma_ * sigma_), kCutoffSigmas * sigma_, x0_, slab_width_, slab_start_,
                    x_.data(), y_.data(), z_.data()};
  const double total = avx2 ? slabSumAvx2(sum, cp) : slabSumAnyCpu(sum, cp);
  const double norm = std::pow(2.0 * std::numbers::pi * sigma_ * sigma_, 1.5);
  return total / (norm * static_cast<double>(size_));
}

double dbaf(const Vec3& cp, const Vec3List& cloud_W, double sigma) { return DbafCloud(cloud_W, sigma)(cp); }

double floorHeight(const Scene& scene) {
  double floor_z = std::numeric_limits<double>::infinity();
  for (const SceneObject& o : scene.objects)
    if (o.is_static) floor_z = std::min(floor_z, o.aabb().max.z());
  if (std::isfinite(floor_z)) return floor_z;
  for (const SceneObject& o : scene.objects) floor_z = std::min(floor_z, o.aabb().min.z());
  return std::isfinite(floor_z) ? floor_z : 0.0;
}

ObjectFeatures objectFeatures(const SceneObject& object, double floor_z, const DbafCloud& cloud,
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
      f.dbaf[2 * axis + side] = cloud(cp);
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
  return detectedFeatures(detected, DbafCloud(cloud_W, options.sigma), options);
}

std::vector<ObjectFeatures> detectedFeatures(const Scene& detected, const DbafCloud& cloud,
                                             const FeatureOptions& options) {
  const double floor_z = floorHeight(detected);
  std::vector<ObjectFeatures> features;
  for (int i : detected.movableObjects())
    features.push_back(objectFeatures(detected.objects[i], floor_z, cloud, options));
  return features;
}

}  // namespace unpile
