#include <unpile/statics/equilibrium.hpp>

#include "core/lp_input.hpp"

#include <ClpSimplex.hpp>
#include <ClpSolve.hpp>
#include <CoinPackedMatrix.hpp>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <unordered_map>

namespace unpile {
namespace {

constexpr double kResidualThreshold = 1e-6;  // N or N m: larger residuals mean the body cannot stand
constexpr int kUnusableInput = 4;              // CLP's "stopped on errors": the LP was not given to it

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
    if (c.normal.dot(kUp) > 0.0) acts.push_back({c.a, c.b, c.a_id, c.b_id});
    else acts.push_back({c.b, c.a, c.b_id, c.a_id});
  }
  return acts;
}

struct EquilibriumSolver::Lp {
  std::vector<int> rows, cols;
  std::vector<double> values, col_lo, col_hi, objective;
  std::vector<double> rhs;  // per balance row: minus the constant wrench on the body (usually 0)
  int row_count = 0;
  int first_residual = -1;
  int barrier_rows = 0;  // StaticsOptions::barrier_rows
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
    lp.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), rhs.data(), rhs.data());
  }
  // With residuals: the bodies that need one in a solution.
  std::vector<int> failing(const std::vector<double>& x) const {
    std::vector<int> bodies;
    for (size_t i = 0; i < free.size(); ++i) {
      double residual = 0.0;
      for (int r = 0; r < 12; ++r) residual += x[first_residual + 12 * i + r];
      if (residual > kResidualThreshold) bodies.push_back(free[i]);
    }
    return bodies;
  }
  // +/- slack on every balance row, cost 1 per N or N m.
  void addResiduals() {
    first_residual = static_cast<int>(col_lo.size());
    for (int r = 0; r < row_count; ++r)
      for (double sign : {1.0, -1.0}) add(r, addColumn(0.0, COIN_DBL_MAX, 1.0), sign);
  }
  // Returns the CLP status (0 optimal, 1 infeasible) and fills `solution`.
  // Large LPs go to the barrier first, small ones to the dual simplex, and each
  // to the other when it gives up (numerical trouble).
  int solve(std::vector<double>* solution) const {
    if (!lpNumbersUsable({&values, &col_lo, &col_hi, &objective, &rhs})) return kUnusableInput;
    const bool large = row_count >= barrier_rows;
    if (large)
      if (const std::optional<int> status = solveByBarrier(solution)) return *status;
    ClpSimplex lp = freshModel();
    load(lp);
    lp.dual();
    if (lp.status() != 0 && lp.status() != 1 && !large)
      if (const std::optional<int> status = solveByBarrier(solution)) return *status;
    if (solution && lp.status() == 0)
      solution->assign(lp.primalColumnSolution(), lp.primalColumnSolution() + lp.numberColumns());
    return lp.status();
  }
  // CLP's barrier, without crossover: a few dozen iterations where the dual
  // simplex takes about two pivots per row. A feasibility LP is solved as its
  // least-residual LP and stands when no body needs a residual; a least-residual
  // LP ends at an interior optimum (StaticsOptions::barrier_rows). Nothing when
  // the barrier does not end optimal.
  std::optional<int> solveByBarrier(std::vector<double>* solution) const {
    const bool feasibility = first_residual < 0;
    std::optional<Lp> relaxed;
    if (feasibility) relaxed.emplace(*this).addResiduals();
    const Lp& solved = relaxed ? *relaxed : *this;
    ClpSimplex lp = freshModel();
    solved.load(lp);
    ClpSolve barrier;
    barrier.setSolveType(ClpSolve::useBarrierNoCross);
    barrier.setPresolveType(ClpSolve::presolveOff);
    barrier.setSpecialOption(2, 1);  // no SIGINT handler: it would be process-wide state shared by threads
    lp.initialSolve(barrier);
    if (lp.status() != 0) return std::nullopt;
    const double* x = lp.primalColumnSolution();
    if (feasibility && !solved.failing(std::vector<double>(x, x + lp.numberColumns())).empty()) return 1;
    if (solution) solution->assign(x, x + col_lo.size());
    return 0;
  }
};

// Answers of componentCanStand, keyed by the component's bodies (in order) and the
// contacts of theirs that are gone: together they fix the LP exactly.
struct EquilibriumSolver::Memo {
  std::mutex mutex;
  std::unordered_map<std::vector<int>, bool, KeyHash> answers;                // componentCanStand
  std::unordered_map<std::vector<int>, std::vector<int>, KeyHash> failures;  // leastResidualFailures
  std::atomic<long> plain{0}, regional{0}, residual{0}, columns{0}, failed{0};
};

// A solution of the LP of every free body (setReference): the wrench each contact
// puts on its two objects, about their centres of mass.
struct EquilibriumSolver::Reference {
  using Wrench = Eigen::Matrix<double, 6, 1>;
  std::vector<char> free, removed;  // per object, as in the reference LP
  std::vector<Wrench> on_a, on_b;   // per contact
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
    const double mu = options_.friction_scale * std::min(scene.objects[c.a].friction, scene.objects[c.b].friction);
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
                                               bool with_residuals, const std::vector<char>* boundary_fixed) const {
  Lp lp;
  lp.free = free;
  lp.barrier_rows = options_.barrier_rows;
  std::vector<int> row_of(scene_.objects.size(), -1);  // first of the body's 6 balance rows
  for (size_t i = 0; i < free.size(); ++i) row_of[free[i]] = static_cast<int>(6 * i);
  lp.row_count = static_cast<int>(6 * free.size());
  lp.rhs.assign(lp.row_count, 0.0);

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
      const int other = c.a == body ? c.b : c.a;
      if (boundary_fixed && (*boundary_fixed)[other]) {  // the reference's wrench, as a constant
        const Reference::Wrench& w = c.a == body ? reference_->on_a[k] : reference_->on_b[k];
        for (int r = 0; r < 6; ++r) lp.rhs[row_of[body] + r] -= w[r];
        continue;
      }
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
  if (with_residuals) lp.addResiduals();
  return lp;
}

int EquilibriumSolver::countedSolve(const Lp& lp, std::atomic<long>& counter, std::vector<double>* solution) const {
  ++counter;
  memo_->columns += static_cast<long>(lp.col_lo.size());
  const int status = lp.solve(solution);
  if (status != 0 && status != 1) ++memo_->failed;  // neither optimal nor proven infeasible
  return status;
}

bool EquilibriumSolver::setReference(const std::vector<int>& free, const std::vector<char>& removed) {
  const Lp lp = build(free, removed, false);
  std::vector<double> x;
  if (countedSolve(lp, memo_->plain, &x) != 0) return false;
  auto reference = std::make_shared<Reference>();
  reference->free.assign(scene_.objects.size(), 0);
  for (int body : free) reference->free[body] = 1;
  reference->removed = removed;
  reference->on_a.assign(contacts_.size(), Reference::Wrench::Zero());
  reference->on_b.assign(contacts_.size(), Reference::Wrench::Zero());
  addContactWrenches(lp, x, *reference);
  reference_ = std::move(reference);
  return true;
}

// Adds the wrench that each contact of `lp` puts on its two objects in solution x.
void EquilibriumSolver::addContactWrenches(const Lp& lp, const std::vector<double>& x, Reference& reference) const {
  for (size_t k = 0; k < contacts_.size(); ++k) {
    if (lp.first_column[k] < 0) continue;
    const Contact& c = contacts_[k];
    const Vec3 com_a = scene_.objects[c.a].centreOfMass(), com_b = scene_.objects[c.b].centreOfMass();
    int col = lp.first_column[k];
    for (const Vec3& p : c.points)
      for (const Vec3& g : generators_[k]) {
        const Vec3 f = x[col++] * g;
        reference.on_a[k].head<3>() += f;
        reference.on_a[k].tail<3>() += (p - com_a).cross(f);
        reference.on_b[k].head<3>() -= f;
        reference.on_b[k].tail<3>() -= (p - com_b).cross(f);
      }
  }
}

// Components smaller than this are solved whole: a region's two LPs would cost more.
constexpr size_t kRegionalBodies = 8;

// Regions of a component around the bodies whose reference balance no longer
// holds (see EquilibriumSolver): grown by contact hops, one, then two, then four
// more at a time, up to the whole component.
class EquilibriumSolver::Region {
 public:
  Region(const EquilibriumSolver& solver, const std::vector<int>& bodies, const std::vector<char>& removed)
      : solver_(solver), bodies_(bodies), removed_(removed), in_component_(solver.scene_.objects.size(), 0),
        in_region_(solver.scene_.objects.size(), 0) {
    const Reference& ref = *solver.reference_;
    for (int body : bodies) in_component_[body] = 1;
    for (int body : bodies) {
      bool disturbed = !ref.free[body] || ref.removed[body];  // not balanced in the reference
      for (int k : solver.contacts_of_[body]) {  // ... or touching something gone since
        const Contact& c = solver.contacts_[k];
        const int other = c.a == body ? c.b : c.a;
        if (removed[other] && !ref.removed[other]) disturbed = true;
      }
      if (disturbed) add(body);
    }
    frontier_ = members_;
  }
  bool empty() const { return members_.empty(); }
  bool whole() const { return members_.size() == bodies_.size(); }
  std::vector<int> members() const {
    std::vector<int> sorted = members_;
    std::sort(sorted.begin(), sorted.end());
    return sorted;
  }
  // The bodies of the component beyond the region: their forces on it are the reference's.
  std::vector<char> boundary() const {
    std::vector<char> fixed(in_component_.size(), 0);
    for (int body : bodies_)
      if (!in_region_[body]) fixed[body] = 1;
    return fixed;
  }
  void grow() {
    for (int h = 0; h < hops_ && !frontier_.empty(); ++h) {
      std::vector<int> next;
      for (int body : frontier_)
        for (int k : solver_.contacts_of_[body]) {
          const Contact& c = solver_.contacts_[k];
          const int other = c.a == body ? c.b : c.a;
          if (in_component_[other] && !in_region_[other] && !removed_[other]) {
            add(other);
            next.push_back(other);
          }
        }
      frontier_ = std::move(next);
    }
    hops_ *= 2;
  }

 private:
  void add(int body) {
    in_region_[body] = 1;
    members_.push_back(body);
  }
  const EquilibriumSolver& solver_;
  const std::vector<int>& bodies_;
  const std::vector<char>& removed_;
  std::vector<char> in_component_, in_region_;
  std::vector<int> members_, frontier_;
  int hops_ = 1;
};

std::optional<bool> EquilibriumSolver::regionalCanStand(const std::vector<int>& bodies,
                                                        const std::vector<char>& removed) const {
  Region region(*this, bodies, removed);
  if (region.empty()) return true;  // the reference itself balances every body
  for (; !region.whole(); region.grow()) {
    const std::vector<int> members = region.members();
    const std::vector<char> boundary = region.boundary();
    // Stands with its boundary at the reference forces: the component stands.
    if (countedSolve(build(members, removed, false, &boundary), memo_->regional, nullptr) == 0) return true;
    // Cannot stand even with every body beyond it held: the component cannot.
    if (countedSolve(build(members, removed, false), memo_->regional, nullptr) != 0) return false;
  }
  return std::nullopt;  // the whole component: the query's own LP
}

bool EquilibriumSolver::advanceReference(const std::vector<int>& free, const std::vector<char>& removed) {
  if (!reference_ || !options_.regional_certificates) return setReference(free, removed);
  {
    const std::lock_guard<std::mutex> lock(memo_->mutex);
    memo_->failures.clear();  // the nearest failures depend on the reference
  }
  Region region(*this, free, removed);
  std::optional<Lp> lp;  // none when nothing is disturbed: the reference balances every body still
  std::vector<double> x;
  for (; !region.empty() && !region.whole(); region.grow()) {
    const std::vector<char> boundary = region.boundary();
    Lp candidate = build(region.members(), removed, false, &boundary);
    if (countedSolve(candidate, memo_->regional, &x) == 0) {
      lp = std::move(candidate);
      break;
    }
  }
  if (!lp && !region.empty()) return setReference(free, removed);
  auto reference = std::make_shared<Reference>(*reference_);
  reference->free.assign(scene_.objects.size(), 0);
  for (int body : free) reference->free[body] = 1;
  reference->removed = removed;
  for (size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if (removed[c.a] || removed[c.b] || (lp && lp->first_column[k] >= 0)) {
      reference->on_a[k].setZero();
      reference->on_b[k].setZero();
    }
  }
  if (lp) addContactWrenches(*lp, x, *reference);
  reference_ = std::move(reference);
  return true;
}

// The least-residual failures of the first region (in the certificates' order of
// growth) that cannot stand with every body beyond it held; nullopt when only the
// whole component cannot.
std::optional<std::vector<int>> EquilibriumSolver::nearestFailures(const std::vector<int>& bodies,
                                                                   const std::vector<char>& removed) const {
  Region region(*this, bodies, removed);
  for (; !region.empty() && !region.whole(); region.grow()) {
    const Lp held = build(region.members(), removed, true);
    std::vector<double> x;
    if (countedSolve(held, memo_->residual, &x) != 0) continue;
    std::vector<int> failing = held.failing(x);
    if (!failing.empty()) return failing;
  }
  return std::nullopt;
}

bool EquilibriumSolver::componentCanStand(const std::vector<int>& bodies, const std::vector<char>& removed) const {
  std::vector<int> key = lpKey(bodies, removed, contacts_of_, contacts_);
  {
    const std::lock_guard<std::mutex> lock(memo_->mutex);
    const auto it = memo_->answers.find(key);
    if (it != memo_->answers.end()) return it->second;
  }
  std::optional<bool> stands;
  if (reference_ && options_.regional_certificates && bodies.size() >= kRegionalBodies)
    stands = regionalCanStand(bodies, removed);
  if (!stands) stands = countedSolve(build(bodies, removed, false), memo_->plain, nullptr) == 0;
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  memo_->answers.emplace(std::move(key), *stands);
  return *stands;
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
  // Always solved from scratch: its optimum need not be unique, and the failing
  // set must not depend on where the simplex started (a warm start or a barrier
  // can end at another optimum). Memoised like canStand.
  std::vector<int> key = lpKey(free, removed, contacts_of_, contacts_);
  {
    const std::lock_guard<std::mutex> lock(memo_->mutex);
    const auto it = memo_->failures.find(key);
    if (it != memo_->failures.end()) return it->second;
  }
  std::optional<std::vector<int>> failing;
  if (reference_ && options_.failure_scope == StaticsOptions::FailureScope::kNearest &&
      free.size() >= kRegionalBodies)
    failing = nearestFailures(free, removed);
  if (!failing) failing = solveLeastResidual(free, removed);
  const std::lock_guard<std::mutex> lock(memo_->mutex);
  memo_->failures.emplace(std::move(key), *failing);
  return *failing;
}

std::vector<int> EquilibriumSolver::solveLeastResidual(const std::vector<int>& free,
                                                       const std::vector<char>& removed) const {
  const Lp lp = build(free, removed, true);
  std::vector<double> x;
  if (countedSolve(lp, memo_->residual, &x) != 0) return free;  // cannot happen with residuals; be conservative
  return lp.failing(x);
}

LpCounts EquilibriumSolver::lpCounts() const {
  return {memo_->plain.load(), memo_->regional.load(), memo_->residual.load(), memo_->columns.load(),
          memo_->failed.load()};
}

}  // namespace unpile
