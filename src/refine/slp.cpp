// Sequential linear programming over all translations at once (unpile's default
// refinement; not in the thesis, whose searches move one object at a time).
//
// Along a fixed unit axis n the projections of two hulls only shift when they
// translate, so "no overlap along n" is a linear constraint:
//     n . (t_a - t_b) >= depth_n + clearance,
// where depth_n is the signed overlap along n now. An axis that separates a pair
// proves it does not inter-penetrate, so the constraints are sufficient, not an
// approximation. Each iteration takes every pair that could meet within the trust
// region, gives it its current best axis (SAT, all axes), and solves
//     min  sum_i |t_i|  (polyhedral norm)  +  W * sum of slacks
// plus two small tie-breaks (kTieBreakWeight, kUpwardWeight), with COIN-OR CLP.
// The current point stays feasible when the axes are renewed, so once a
// feasible point is found the displacement never grows; slacks keep the
// LP feasible when the axes are poor or the pile is wedged, and the trust region
// grows until they vanish.
#include "searches.hpp"
#include "core/lp_input.hpp"

#include <unpile/geometry/broadphase.hpp>
#include <unpile/scene/overlaps.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <cmath>

namespace unpile::refine_detail {
namespace {

constexpr double kSlackWeight = 1e3;          // cost of 1 m of unresolved overlap
constexpr double kInitialTrustRegion = 0.05;  // m, per axis
constexpr double kNormWeight = 1.0;           // per metre of polyhedral norm
constexpr double kTieBreakWeight = 0.25;      // per metre of L1 norm
// Per metre of upward translation (negative: a reward for moving down). Much
// smaller than the norm's weight, so it never makes an object move at all; it
// only chooses among translations of equal norm: resolving a stacked pair by
// raising the upper object or by lowering the lower one onto its own support
// costs the same, and objects in a pile rest on what is below them, so the
// lower of two such configurations is the likelier one.
constexpr double kUpwardWeight = 0.02;
constexpr double kMaxTrustRegion = 5.0;       // m, per axis
constexpr double kConvergence = 1e-7;         // m, change of objective that ends the loop

// max_d d . t over the 26 directions of the cube's faces, edges and corners is a
// norm within 12% of |t| in the worst direction and exact along the axes and
// diagonals, where the minimum translations of boxes in a container mostly lie.
// The set is symmetric under sign flips of each coordinate, so the norm equals
// max_d d . |t| over the 7 directions with non-negative coordinates returned
// here; the LP applies them to p + m = |t| (t split into its positive and
// negative parts), 7 rows per object instead of 26 with the same optimum.
const Vec3List& normDirections() {
  static const Vec3List directions = [] {
    Vec3List d;
    for (int x = 0; x <= 1; ++x)
      for (int y = 0; y <= 1; ++y)
        for (int z = 0; z <= 1; ++z)
          if (x || y || z) d.push_back(Vec3(x, y, z).normalized());
    return d;
  }();
  return directions;
}

struct Separation {
  int a, b;
  Vec3 normal;   // pushes a away from b
  double depth;  // signed overlap along normal now
};

// Every part pair of every object pair that could meet when each object moves
// at most `reach` per axis, with its current best separating axis.
std::vector<Separation> separations(const Scene& scene, const std::vector<Vec3>& t, double reach) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<Isometry3> poses(n);
  std::vector<Aabb> boxes(n);
  for (int i = 0; i < n; ++i) {
    poses[i] = scene.objects[i].X_WO;
    poses[i].pretranslate(t[i]);
    boxes[i] = scene.objects[i].shape.aabb(poses[i]);
  }
  std::vector<Separation> result;
  for (auto [a, b] : overlappingBoxPairs(boxes, reach)) {
    if (scene.objects[a].is_static && scene.objects[b].is_static) continue;
    for (const ShapePart& pa : scene.objects[a].shape.parts())
      for (const ShapePart& pb : scene.objects[b].shape.parts()) {
        const Penetration p = penetration(pa.hull, poses[a] * pa.X_OP, pb.hull, poses[b] * pb.X_OP, SatMode::kAllAxes);
        result.push_back({a, b, p.normal, p.depth});
      }
  }
  return result;
}

struct LpSolution {
  std::vector<Vec3> translations;
  double displacement = 0.0;  // the polyhedral norm sum
  double slack = 0.0;
  bool failed = false;  // CLP did not solve it (cannot happen with slacks, but counted if it does)
};

LpSolution solveLp(const Scene& scene, const std::vector<Vec3>& current, const std::vector<Separation>& pairs,
                   double reach) {
  const int n = static_cast<int>(scene.objects.size());
  // Per movable object 7 columns: t = p - m split into its positive and
  // negative parts p_k, m_k >= 0 (their cost makes one of each pair zero, so
  // p_k + m_k = |t_k|, whose small weight breaks the norm's ties: its flat
  // faces would otherwise let the simplex drift objects sideways at no cost),
  // and u >= the polyhedral norm of t.
  std::vector<int> column(n, -1);
  int columns = 0;
  for (int i = 0; i < n; ++i)
    if (!scene.objects[i].is_static) { column[i] = columns; columns += 7; }
  const int first_slack = columns;
  columns += static_cast<int>(pairs.size());

  std::vector<double> col_lo(columns), col_hi(columns), objective(columns, 0.0);
  for (int i = 0; i < n; ++i) {
    if (column[i] < 0) continue;
    for (int k = 0; k < 3; ++k) {  // the trust region current +- reach, exactly, as bounds of the parts
      const double lo = current[i][k] - reach, hi = current[i][k] + reach;
      col_lo[column[i] + k] = std::max(lo, 0.0);
      col_hi[column[i] + k] = std::max(hi, 0.0);
      col_lo[column[i] + 3 + k] = std::max(-hi, 0.0);
      col_hi[column[i] + 3 + k] = std::max(-lo, 0.0);
      objective[column[i] + k] = kTieBreakWeight;
      objective[column[i] + 3 + k] = kTieBreakWeight;
    }
    objective[column[i] + 2] += kUpwardWeight;  // t_z; z is up in unpile's frame
    objective[column[i] + 5] -= kUpwardWeight;
    col_lo[column[i] + 6] = 0.0;
    col_hi[column[i] + 6] = COIN_DBL_MAX;
    objective[column[i] + 6] = kNormWeight;
  }
  for (int s = first_slack; s < columns; ++s) {
    col_lo[s] = 0.0;
    col_hi[s] = COIN_DBL_MAX;
    objective[s] = kSlackWeight;
  }

  std::vector<int> rows, cols;
  std::vector<double> values, row_lo, row_hi;
  auto entry = [&](int col, double value) {
    rows.push_back(static_cast<int>(row_lo.size()));
    cols.push_back(col);
    values.push_back(value);
  };
  // t_k of object i in a row: p_k - m_k.
  auto translation = [&](int i, int k, double value) {
    entry(column[i] + k, value);
    entry(column[i] + 3 + k, -value);
  };
  for (int i = 0; i < n; ++i) {  // d . (p + m) - u <= 0 for every norm direction d
    if (column[i] < 0) continue;
    for (const Vec3& d : normDirections()) {
      for (int k = 0; k < 3; ++k)
        if (d[k] != 0.0) {
          entry(column[i] + k, d[k]);
          entry(column[i] + 3 + k, d[k]);
        }
      entry(column[i] + 6, -1.0);
      row_lo.push_back(-COIN_DBL_MAX);
      row_hi.push_back(0.0);
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p) {  // n . (t_a - t_b) + slack >= depth + n . (t_a - t_b)_now
    const Separation& s = pairs[p];
    // Overlapping pairs must part by a hair; touching or apart ones must not get
    // closer than they are, so objects that touch nothing deeply never move.
    const double allowed = s.depth > kOverlapTolerance ? s.depth + kClearance : std::min(s.depth, 0.0);
    const double bound = allowed + s.normal.dot(current[s.a] - current[s.b]);
    for (int k = 0; k < 3; ++k) {
      if (column[s.a] >= 0) translation(s.a, k, s.normal[k]);
      if (column[s.b] >= 0) translation(s.b, k, -s.normal[k]);
    }
    entry(first_slack + static_cast<int>(p), 1.0);
    row_lo.push_back(bound);
    row_hi.push_back(COIN_DBL_MAX);
  }

  LpSolution solution;
  solution.translations.assign(n, Vec3::Zero());
  if (!lpNumbersUsable({&values, &row_lo, &row_hi, &col_lo, &col_hi, &objective})) {
    solution.translations = current;
    solution.slack = std::numeric_limits<double>::infinity();
    solution.failed = true;
    return solution;
  }
  const CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  lp.setPrimalTolerance(1e-10);
  lp.setDualTolerance(1e-10);
  lp.scaling(0);  // the rows are unit normals and norm directions, the bounds metres: well scaled already
  lp.dual();

  if (lp.status() != 0) {  // cannot happen with slacks; keep the current point if it does
    solution.translations = current;
    solution.slack = std::numeric_limits<double>::infinity();
    solution.failed = true;
    return solution;
  }
  const double* x = lp.primalColumnSolution();
  for (int i = 0; i < n; ++i)
    if (column[i] >= 0) {
      const double* parts = x + column[i];
      solution.translations[i] = Vec3(parts[0] - parts[3], parts[1] - parts[4], parts[2] - parts[5]);
      solution.displacement += parts[6];
    }
  for (int s = first_slack; s < columns; ++s) solution.slack += x[s];
  return solution;
}

}  // namespace

SearchOutcome sequentialLinearProgramming(const Scene& scene, const RefineOptions& options) {
  std::vector<Vec3> t(scene.objects.size(), Vec3::Zero());
  if (findOverlaps(scene).empty()) return {t, 0, 0};

  double reach = kInitialTrustRegion;
  for (const PairOverlap& o : findOverlaps(scene)) reach = std::max(reach, 2.0 * o.penetration.depth);
  // The best point so far: least depth left, then least displacement.
  std::vector<Vec3> best = t;
  double best_depth = std::numeric_limits<double>::infinity(), best_displacement = best_depth;
  int solved = 0, failed = 0;
  while (solved < options.max_iterations) {
    const LpSolution lp = solveLp(scene, t, separations(scene, t, reach), reach);
    ++solved;
    failed += lp.failed;
    t = lp.translations;
    double depth = 0.0;
    for (const PairOverlap& o : findOverlaps(scene, t)) depth += o.penetration.depth;
    const bool improved = depth < best_depth || (depth == best_depth && lp.displacement < best_displacement);
    const bool converged = depth == 0.0 && best_depth == 0.0 && best_displacement - lp.displacement < kConvergence;
    if (improved) { best = t; best_depth = depth; best_displacement = lp.displacement; }
    if (depth > 0.0) reach = std::min(2.0 * reach, kMaxTrustRegion);  // wedged or poor axes: travel further
    else if (converged) break;
  }
  return {best, solved, failed};
}

}  // namespace unpile::refine_detail
