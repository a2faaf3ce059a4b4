// Settling after refinement: every movable object moves straight down until it
// rests on something. Refinement only removes overlaps, so a detection that put
// a carton a few centimetres above the one below leaves it floating, and a
// floating object cannot be at rest (§5.2.3). Same linear separating-axis
// constraints as the SLP refinement, with only the vertical translations free:
//     max  sum_i drop_i   s.t.  n_z (dz_a - dz_b) >= min(depth_n + clearance, 0),
// repeated with renewed axes until nothing moves. An object with nothing below it
// within reach stays where it is: there is nothing to settle onto (a box past the
// door of a container, or a scene without a floor), and it must not fall forever.
#include "searches.hpp"

#include <unpile/geometry/broadphase.hpp>
#include <unpile/geometry/sat.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

namespace unpile::refine_detail {
namespace {

constexpr double kReach = 0.25;              // m, largest drop per LP
constexpr double kClearance = 1e-8;          // m
constexpr double kVerticalPlaneNz = 1e-6;    // |n_z| below this: vertical motion cannot close the gap
constexpr double kSettled = 1e-7;            // m, total drop that ends the loop
constexpr int kMaxRounds = 40;

// One LP: the largest drops within kReach. Returns the drops (<= 0).
std::vector<double> largestDrops(const Scene& scene, const std::vector<Vec3>& t) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<Isometry3> poses(n);
  std::vector<Aabb> boxes(n);
  std::vector<int> column(n, -1);
  int columns = 0;
  for (int i = 0; i < n; ++i) {
    poses[i] = scene.objects[i].X_WO;
    poses[i].pretranslate(t[i]);
    boxes[i] = scene.objects[i].shape.aabb(poses[i]);
    if (!scene.objects[i].is_static) column[i] = columns++;
  }
  std::vector<int> rows, cols;
  std::vector<double> values, row_lo, row_hi;
  std::vector<char> has_support_below(n, 0);
  for (auto [a, b] : overlappingBoxPairs(boxes, kReach)) {
    if (column[a] < 0 && column[b] < 0) continue;
    for (const ShapePart& pa : scene.objects[a].shape.parts())
      for (const ShapePart& pb : scene.objects[b].shape.parts()) {
        const Penetration p = penetration(pa.hull, poses[a] * pa.X_OP, pb.hull, poses[b] * pb.X_OP, SatMode::kAllAxes);
        if (std::abs(p.normal.z()) < kVerticalPlaneNz) continue;
        const int row = static_cast<int>(row_lo.size());
        for (auto [object, sign] : {std::pair{a, 1.0}, std::pair{b, -1.0}})
          if (column[object] >= 0) {
            rows.push_back(row);
            cols.push_back(column[object]);
            values.push_back(sign * p.normal.z());
            // A positive coefficient limits how far this object can go down: it is the upper one.
            if (sign * p.normal.z() > 0.0) has_support_below[object] = 1;
          }
        row_lo.push_back(std::min(p.depth + kClearance, 0.0));  // the current point stays feasible
        row_hi.push_back(COIN_DBL_MAX);
      }
  }
  std::vector<double> col_lo(columns, 0.0), col_hi(columns, 0.0), objective(columns, 1.0);
  for (int i = 0; i < n; ++i)
    if (column[i] >= 0 && has_support_below[i]) col_lo[column[i]] = -kReach;
  CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
  matrix.setDimensions(static_cast<int>(row_lo.size()), columns);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  lp.setPrimalTolerance(1e-10);
  lp.dual();
  std::vector<double> drops(n, 0.0);
  if (lp.status() != 0) return drops;  // zero drops are always feasible; keep them if CLP says otherwise
  for (int i = 0; i < n; ++i)
    if (column[i] >= 0) drops[i] = std::min(0.0, lp.primalColumnSolution()[column[i]]);
  return drops;
}

}  // namespace

int settleDown(const Scene& scene, std::vector<Vec3>& translations) {
  int rounds = 0;
  while (rounds < kMaxRounds) {
    const std::vector<double> drops = largestDrops(scene, translations);
    ++rounds;
    double total = 0.0;
    for (size_t i = 0; i < drops.size(); ++i) {
      translations[i].z() += drops[i];
      total -= drops[i];
    }
    if (total < kSettled) break;
  }
  return rounds;
}

}  // namespace unpile::refine_detail
