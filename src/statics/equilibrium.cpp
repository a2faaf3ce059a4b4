#include <unpile/statics/equilibrium.hpp>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <unordered_map>

namespace unpile {
namespace {

constexpr double kResidualThreshold = 1e-6;  // N or N m: larger residuals mean the body cannot stand

// A fresh, silent CLP model. Building ClpSimplex's message tables dominates the
// cost of constructing one for a small LP; copying a prototype copies them as
// one block, and the copy starts from exactly the state of a new model.
ClpSimplex freshModel() {
  thread_local const ClpSimplex prototype = [] {  // per thread: copies never share a source
    ClpSimplex lp;
    lp.setLogLevel(0);
    return lp;
  }();
  return ClpSimplex(prototype);
}

struct KeyHash {
  size_t operator()(const std::vector<int>& key) const {
    size_t h = key.size();
    for (int v : key) h ^= static_cast<size_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};

bool isVertical(const Vec3& normal, const StaticsOptions& options) {
  return std::abs(normal.dot(kUp)) <= std::sin(options.vertical_plane_tolerance_deg * std::numbers::pi / 180.0);
}

}  // namespace

void retainLpWorkspace() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 8 << 20);
    mallopt(M_TRIM_THRESHOLD, 32 << 20);
  });
#endif
}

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
  std::vector<int> first_column;  // per contact of the scene: its first force column, -1 when not in the LP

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
  void load(ClpSimplex& lp) const {
    CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
    matrix.setDimensions(row_count, static_cast<int>(col_lo.size()));  // trailing rows may be empty
    std::vector<double> zero(row_count, 0.0);
    lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), zero.data(), zero.data());
  }
  // Returns the CLP status (0 optimal, 1 infeasible) and fills `solution`.
  int solve(std::vector<double>* solution) const {
    ClpSimplex lp = freshModel();
    load(lp);
    lp.dual();
    if (solution && lp.status() == 0)
      solution->assign(lp.primalColumnSolution(), lp.primalColumnSolution() + lp.numberColumns());
    return lp.status();
  }
};

// Answers of componentCanStand, keyed by the component's bodies (in order) and the
// contacts of theirs that are gone: together they fix the LP exactly.
struct EquilibriumSolver::Memo {
  std::mutex mutex;
  std::unordered_map<std::vector<int>, bool, KeyHash> answers;                // componentCanStand
  std::unordered_map<std::vector<int>, std::vector<int>, KeyHash> failures;  // leastResidualFailures
  // The LP of every movable body with every contact, solved once: large components
  // start from its basis (see componentCanStand).
  std::once_flag base_once;
  std::unique_ptr<ClpSimplex> base;
  std::vector<int> base_row;      // per object: its first balance row in `base`, -1 for static objects
  std::vector<int> base_column;   // per contact: its first force column in `base`
  std::mutex base_mutex;          // copies of `base` are taken one at a time
};

// The bodies (in order), then the contacts of theirs that are gone: the LP of
// build(bodies, removed, ...) is a function of exactly this.
std::vector<int> lpKey(const std::vector<int>& bodies, const std::vector<char>& removed,
                       const std::vector<std::vector<int>>& contacts_of, const std::vector<Contact>& contacts) {
  std::vector<int> key = bodies;
  key.push_back(-1);
  for (int body : bodies)
    for (int k : contacts_of[body])
      if (removed[contacts[k].a] || removed[contacts[k].b]) key.push_back(k);
  return key;
}

EquilibriumSolver::EquilibriumSolver(const Scene& scene, const std::vector<Contact>& contacts,
                                     const StaticsOptions& options)
    : scene_(scene), contacts_(contacts), options_(options), contacts_of_(scene.objects.size()),
      memo_(std::make_shared<Memo>()) {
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
  lp.first_column.assign(contacts_.size(), -1);
  for (int body : free) {
    for (int k : contacts_of_[body]) {
      if (seen[k]) continue;
      seen[k] = 1;
      const Contact& c = contacts_[k];
      if (removed[c.a] || removed[c.b]) continue;
      lp.first_column[k] = static_cast<int>(lp.col_lo.size());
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

// A component of at least this many bodies is solved from the basis of the whole
// pile's LP: the removal analysis asks about the pile less a few bodies, and a
// warm start needs a handful of pivots where a cold one needs hundreds. Smaller
// components are cheaper to build on their own.
constexpr size_t kWarmStartBodies = 8;

bool EquilibriumSolver::warmCanStand(const std::vector<int>& bodies, const std::vector<char>& removed) const {
  Memo& memo = *memo_;
  std::call_once(memo.base_once, [&] {
    std::vector<int> movable;
    for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i)
      if (!scene_.objects[i].is_static) movable.push_back(i);
    const Lp all = build(movable, std::vector<char>(scene_.objects.size(), 0), false);
    memo.base = std::make_unique<ClpSimplex>(freshModel());
    all.load(*memo.base);
    memo.base->dual();
    memo.base_row.assign(scene_.objects.size(), -1);
    for (size_t i = 0; i < movable.size(); ++i) memo.base_row[movable[i]] = static_cast<int>(6 * i);
    memo.base_column = all.first_column;
  });
  // The same LP as build(bodies, removed): the balance rows of every other body are
  // left free (it is held, or gone) and the forces of contacts with a removed body are 0.
  std::unique_lock<std::mutex> copying(memo.base_mutex);
  ClpSimplex lp(*memo.base);
  copying.unlock();
  std::vector<char> in_component(scene_.objects.size(), 0);
  for (int body : bodies) in_component[body] = 1;
  for (size_t i = 0; i < scene_.objects.size(); ++i)
    if (memo.base_row[i] >= 0 && !in_component[i])
      for (int r = memo.base_row[i]; r < memo.base_row[i] + 6; ++r) {
        lp.setRowLower(r, -COIN_DBL_MAX);
        lp.setRowUpper(r, COIN_DBL_MAX);
      }
  for (size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if ((!removed[c.a] && !removed[c.b]) || memo.base_column[k] < 0) continue;
    const int columns = static_cast<int>(c.points.size() * generators_[k].size());
    for (int j = memo.base_column[k]; j < memo.base_column[k] + columns; ++j) lp.setColumnUpper(j, 0.0);
  }
  lp.dual();
  return lp.status() == 0;
}

bool EquilibriumSolver::componentCanStand(const std::vector<int>& bodies, const std::vector<char>& removed) const {
  std::vector<int> key = lpKey(bodies, removed, contacts_of_, contacts_);
  {
    const std::lock_guard<std::mutex> lock(memo_->mutex);
    const auto it = memo_->answers.find(key);
    if (it != memo_->answers.end()) return it->second;
  }
  const bool all_movable = std::none_of(bodies.begin(), bodies.end(), [&](int b) { return scene_.objects[b].is_static; });
  const bool stands = bodies.size() >= kWarmStartBodies && all_movable
                          ? warmCanStand(bodies, removed)
                          : build(bodies, removed, false).solve(nullptr) == 0;
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  memo_->answers.emplace(std::move(key), stands);
  return stands;
}

bool EquilibriumSolver::canStand(const std::vector<int>& free, const std::vector<char>& removed) const {
  if (free.empty()) return true;
  // Connected components of the free bodies over the contacts still there (union-find
  // on positions in `free`); each keeps the order its bodies have in `free`.
  std::vector<int> slot(scene_.objects.size(), -1), parent(free.size());
  for (size_t i = 0; i < free.size(); ++i) {
    slot[free[i]] = static_cast<int>(i);
    parent[i] = static_cast<int>(i);
  }
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < free.size(); ++i)
    for (int k : contacts_of_[free[i]]) {
      const Contact& c = contacts_[k];
      if (removed[c.a] || removed[c.b]) continue;
      const int j = slot[c.a == free[i] ? c.b : c.a];
      if (j >= 0) parent[root(static_cast<int>(i))] = root(j);
    }
  std::vector<std::vector<int>> components;
  std::vector<int> component_of(free.size(), -1);
  for (size_t i = 0; i < free.size(); ++i) {
    int& index = component_of[root(static_cast<int>(i))];
    if (index < 0) {
      index = static_cast<int>(components.size());
      components.emplace_back();
    }
    components[index].push_back(free[i]);
  }
  for (const std::vector<int>& bodies : components)
    if (!componentCanStand(bodies, removed)) return false;
  return true;
}

std::vector<int> EquilibriumSolver::leastResidualFailures(const std::vector<int>& free,
                                                          const std::vector<char>& removed) const {
  // Always solved cold, as built: its optimum need not be unique, and the failing
  // set must not depend on where the simplex started. Memoised like canStand.
  std::vector<int> key = lpKey(free, removed, contacts_of_, contacts_);
  {
    const std::lock_guard<std::mutex> lock(memo_->mutex);
    const auto it = memo_->failures.find(key);
    if (it != memo_->failures.end()) return it->second;
  }
  const std::vector<int> failing = solveLeastResidual(free, removed);
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  memo_->failures.emplace(std::move(key), failing);
  return failing;
}

std::vector<int> EquilibriumSolver::solveLeastResidual(const std::vector<int>& free,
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
