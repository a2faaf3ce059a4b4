// Settling after refinement: every movable object moves straight down until it
// rests on something. Refinement only removes overlaps, so a detection that put
// a carton a few centimetres above the one below leaves it floating, and a
// floating object cannot be at rest (§5.2.3). Same linear separating-axis
// constraints as the SLP refinement, with only the vertical translations free:
//     max  sum_i drop_i   s.t.  n_z (dz_a - dz_b) >= min(depth_n + clearance, 0),
// repeated with renewed axes until nothing moves. Only objects *grounded* may move:
// a static object lies below them within reach, directly or through a chain of
// objects each resting on the next. An object, or a cluster of objects on each
// other, with no static object below within reach stays where it is and is
// reported as unsupported: there is nothing to settle onto (a box past the door
// of a container, or detections without a floor), and it must not fall forever.
#include "searches.hpp"
#include "core/lp_input.hpp"

#include <unpile/geometry/broadphase.hpp>
#include <unpile/geometry/sat.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

namespace unpile::refine_detail {
namespace {

constexpr double kReach = kSettleReach / 2;  // m, largest drop per LP; pairs within 2 * kReach are seen
constexpr double kVerticalPlaneNz = 1e-6;    // |n_z| below this: vertical motion cannot close the gap
constexpr double kSettled = 1e-7;            // m, total drop that ends the loop

struct Drops {
  std::vector<double> dz;     // per object, <= 0
  std::vector<char> grounded;  // per object: static, or above a grounded object within reach
  bool failed = false;         // CLP did not solve the LP: nothing moves
};

// Marks the objects from which a chain of "rests above" links reaches a static object.
std::vector<char> groundedObjects(const Scene& scene, const std::vector<std::pair<int, int>>& above_below) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<char> grounded(n, 0);
  std::vector<std::vector<int>> above(n);
  std::vector<int> frontier;
  for (auto [upper, lower] : above_below) above[lower].push_back(upper);
  for (int i = 0; i < n; ++i)
    if (scene.objects[i].is_static) grounded[i] = 1, frontier.push_back(i);
  while (!frontier.empty()) {
    const int lower = frontier.back();
    frontier.pop_back();
    for (int upper : above[lower])
      if (!grounded[upper]) grounded[upper] = 1, frontier.push_back(upper);
  }
  return grounded;
}

// One LP: the largest drops within kReach of the grounded objects.
Drops largestDrops(const Scene& scene, const std::vector<Vec3>& t) {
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
  std::vector<std::pair<int, int>> above_below;  // (upper, lower) of each pair with a non-vertical axis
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
          }
        // A positive coefficient limits how far an object can go down: it is the upper one.
        above_below.push_back(p.normal.z() > 0.0 ? std::pair{a, b} : std::pair{b, a});
        row_lo.push_back(std::min(p.depth + kClearance, 0.0));  // the current point stays feasible
        row_hi.push_back(COIN_DBL_MAX);
      }
  }
  Drops drops{std::vector<double>(n, 0.0), groundedObjects(scene, above_below)};
  std::vector<double> col_lo(columns, 0.0), col_hi(columns, 0.0), objective(columns, 1.0);
  for (int i = 0; i < n; ++i)
    if (column[i] >= 0 && drops.grounded[i]) col_lo[column[i]] = -kReach;
  if (!lpNumbersUsable({&values, &row_lo, &row_hi, &col_lo, &col_hi})) {
    drops.failed = true;
    return drops;
  }
  CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
  matrix.setDimensions(static_cast<int>(row_lo.size()), columns);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  lp.setPrimalTolerance(1e-10);
  lp.dual();
  if (lp.status() != 0) {  // zero drops are always feasible; keep them if CLP says otherwise
    drops.failed = true;
    return drops;
  }
  for (int i = 0; i < n; ++i)
    if (column[i] >= 0) drops.dz[i] = std::min(0.0, lp.primalColumnSolution()[column[i]]);
  return drops;
}

}  // namespace

SettleOutcome settleDown(const Scene& scene, std::vector<Vec3>& translations) {
  SettleOutcome outcome;
  std::vector<char> grounded;
  while (outcome.lps < kSettleMaxLps && !outcome.complete) {
    const Drops drops = largestDrops(scene, translations);
    ++outcome.lps;
    outcome.lp_failures += drops.failed;
    double total = 0.0;
    for (size_t i = 0; i < drops.dz.size(); ++i) {
      translations[i].z() += drops.dz[i];
      total -= drops.dz[i];
    }
    outcome.complete = total < kSettled;
    grounded = drops.grounded;
  }
  for (size_t i = 0; i < grounded.size(); ++i)
    if (!grounded[i]) outcome.unsupported.push_back(static_cast<int>(i));
  return outcome;
}

}  // namespace unpile::refine_detail
