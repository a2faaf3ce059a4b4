#include <unpile/statics/equilibrium.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <cmath>
#include <numbers>

namespace unpile {
namespace {

constexpr double kResidualThreshold = 1e-6;  // N or N m: larger residuals mean the body cannot stand

bool isVertical(const Vec3& normal, const StaticsOptions& options) {
  return std::abs(normal.dot(kUp)) <= std::sin(options.vertical_plane_tolerance_deg * std::numbers::pi / 180.0);
}

}  // namespace

std::vector<Act> actRelations(const std::vector<Contact>& contacts, const StaticsOptions& options) {
  std::vector<Act> acts;
  for (const Contact& c : contacts) {
    if (isVertical(c.normal, options)) continue;
    // The normal points from b to a: if it points up, a lies on the upper side.
    if (c.normal.dot(kUp) > 0.0) acts.push_back({c.a, c.b});
    else acts.push_back({c.b, c.a});
  }
  return acts;
}

struct EquilibriumSolver::Lp {
  std::vector<int> rows, cols;
  std::vector<double> values, col_lo, col_hi, objective;
  int row_count = 0;
  int first_residual = -1;
  std::vector<int> free;

  int addColumn(double lo, double hi, double cost) {
    col_lo.push_back(lo);
    col_hi.push_back(hi);
    objective.push_back(cost);
    return static_cast<int>(col_lo.size()) - 1;
  }
  void add(int row, int col, double value) {
    if (value == 0.0) return;
    rows.push_back(row);
    cols.push_back(col);
    values.push_back(value);
  }
  // Returns the CLP status (0 optimal, 1 infeasible) and fills `solution`.
  int solve(std::vector<double>* solution) const {
    CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
    matrix.setDimensions(row_count, static_cast<int>(col_lo.size()));  // trailing rows may be empty
    std::vector<double> zero(row_count, 0.0);
    ClpSimplex lp;
    lp.setLogLevel(0);
    lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), zero.data(), zero.data());
    lp.dual();
    if (solution && lp.status() == 0)
      solution->assign(lp.primalColumnSolution(), lp.primalColumnSolution() + lp.numberColumns());
    return lp.status();
  }
};

EquilibriumSolver::EquilibriumSolver(const Scene& scene, const std::vector<Contact>& contacts,
                                     const StaticsOptions& options)
    : scene_(scene), contacts_(contacts), options_(options), contacts_of_(scene.objects.size()) {
  for (size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    contacts_of_[c.a].push_back(static_cast<int>(k));
    contacts_of_[c.b].push_back(static_cast<int>(k));
    const double mu = std::min(scene.objects[c.a].friction, scene.objects[c.b].friction);
    Vec3List g;
    if (mu == 0.0 || (!options_.side_friction && isVertical(c.normal, options_))) {
      g.push_back(c.normal);
    } else {
      const Vec3 helper = std::abs(c.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      const Vec3 u = c.normal.cross(helper).normalized(), v = c.normal.cross(u);
      for (int j = 0; j < options_.friction_cone_edges; ++j) {
        const double t = 2.0 * std::numbers::pi * j / options_.friction_cone_edges;
        g.push_back(c.normal + mu * (std::cos(t) * u + std::sin(t) * v));
      }
    }
    generators_.push_back(std::move(g));
  }
}

EquilibriumSolver::Lp EquilibriumSolver::build(const std::vector<int>& free, const std::vector<char>& removed,
                                               bool with_residuals) const {
  Lp lp;
  lp.free = free;
  std::vector<int> row_of(scene_.objects.size(), -1);  // first of the body's 6 balance rows
  for (size_t i = 0; i < free.size(); ++i) row_of[free[i]] = static_cast<int>(6 * i);
  lp.row_count = static_cast<int>(6 * free.size());

  for (size_t i = 0; i < free.size(); ++i) {  // weight -m g z at the centroid: no torque about it
    const SceneObject& body = scene_.objects[free[i]];
    const int m = lp.addColumn(body.mass_min, body.mass_max, 0.0);
    lp.add(row_of[free[i]] + 2, m, -options_.gravity);
  }
  std::vector<char> seen(contacts_.size(), 0);
  for (int body : free) {
    for (int k : contacts_of_[body]) {
      if (seen[k]) continue;
      seen[k] = 1;
      const Contact& c = contacts_[k];
      if (removed[c.a] || removed[c.b]) continue;
      const Vec3 com_a = scene_.objects[c.a].centreOfMass(), com_b = scene_.objects[c.b].centreOfMass();
      for (const Vec3& p : c.points) {
        for (const Vec3& g : generators_[k]) {  // force lambda * g on a, -lambda * g on b
          const int col = lp.addColumn(0.0, COIN_DBL_MAX, 0.0);
          if (row_of[c.a] >= 0) {
            const Vec3 torque = (p - com_a).cross(g);
            for (int r = 0; r < 3; ++r) {
              lp.add(row_of[c.a] + r, col, g[r]);
              lp.add(row_of[c.a] + 3 + r, col, torque[r]);
            }
          }
          if (row_of[c.b] >= 0) {
            const Vec3 torque = (p - com_b).cross(g);
            for (int r = 0; r < 3; ++r) {
              lp.add(row_of[c.b] + r, col, -g[r]);
              lp.add(row_of[c.b] + 3 + r, col, -torque[r]);
            }
          }
        }
      }
    }
  }
  if (with_residuals) {  // +/- slack on every balance row, cost 1 per N or N m
    lp.first_residual = static_cast<int>(lp.col_lo.size());
    for (int r = 0; r < lp.row_count; ++r)
      for (double sign : {1.0, -1.0}) lp.add(r, lp.addColumn(0.0, COIN_DBL_MAX, 1.0), sign);
  }
  return lp;
}

bool EquilibriumSolver::canStand(const std::vector<int>& free, const std::vector<char>& removed) const {
  if (free.empty()) return true;
  return build(free, removed, false).solve(nullptr) == 0;
}

std::vector<int> EquilibriumSolver::leastResidualFailures(const std::vector<int>& free,
                                                          const std::vector<char>& removed) const {
  const Lp lp = build(free, removed, true);
  std::vector<double> x;
  if (lp.solve(&x) != 0) return free;  // cannot happen with residuals; be conservative
  std::vector<int> failing;
  for (size_t i = 0; i < free.size(); ++i) {
    double residual = 0.0;
    for (int r = 0; r < 12; ++r) residual += x[lp.first_residual + 12 * i + r];
    if (residual > kResidualThreshold) failing.push_back(free[i]);
  }
  return failing;
}

}  // namespace unpile
