#include <unpile/statics/support.hpp>

#include "core/parallel.hpp"

#include <algorithm>
#include <memory>
#include <mutex>
#include <set>

namespace unpile {
namespace {

// The movable, present, not-held objects in contact with `object`.
std::vector<int> neighbours(const EquilibriumSolver& solver, const Scene& scene, int object) {
  std::vector<int> result;
  for (int k : solver.contactsOf()[object]) {
    const Contact& c = solver.contacts()[k];
    const int other = c.a == object ? c.b : c.a;
    if (!scene.objects[other].is_static) result.push_back(other);
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

// The free bodies connected to any of `seeds` through contacts between free bodies:
// components not touched by a change keep the equilibrium they had.
std::vector<int> componentOf(const EquilibriumSolver& solver, const Scene& scene, const std::vector<int>& seeds,
                             const std::vector<char>& blocked) {
  std::vector<char> visited(scene.objects.size(), 0);
  std::vector<int> stack, component;
  for (int s : seeds)
    if (!blocked[s] && !visited[s]) { visited[s] = 1; stack.push_back(s); }
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    component.push_back(x);
    for (int y : neighbours(solver, scene, x))
      if (!blocked[y] && !visited[y]) { visited[y] = 1; stack.push_back(y); }
  }
  std::sort(component.begin(), component.end());
  return component;
}

// The cascade of fallingAfterRemoval; with `first_only`, it stops at the first
// object that falls.
std::vector<int> cascade(const EquilibriumSolver& solver, const Scene& scene, const std::vector<int>& removed_objects,
                         const std::vector<int>& held, bool first_only) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<char> removed(n, 0), blocked(n, 0);  // blocked: not free to move (static, held or gone)
  for (int i = 0; i < n; ++i) blocked[i] = scene.objects[i].is_static;
  for (int h : held) blocked[h] = 1;
  std::vector<int> fallen, frontier;
  for (int r : removed_objects) {
    removed[r] = blocked[r] = 1;
    for (int y : neighbours(solver, scene, r)) frontier.push_back(y);
  }
  auto fall = [&](int x) {
    removed[x] = blocked[x] = 1;
    fallen.push_back(x);
    for (int y : neighbours(solver, scene, x)) frontier.push_back(y);
  };
  while (!frontier.empty()) {
    // Local sweep: each touched object with its neighbours held (cheap LPs).
    while (!frontier.empty()) {
      const int x = frontier.back();
      frontier.pop_back();
      if (!blocked[x] && !solver.canStand({x}, removed)) {
        if (first_only) return {x};
        fall(x);
      }
    }
    // Joint check of what the removals touched; who must fall goes too.
    std::vector<int> seeds;
    for (int i = 0; i < n; ++i)
      if (removed[i])
        for (int y : neighbours(solver, scene, i)) seeds.push_back(y);
    const std::vector<int> component = componentOf(solver, scene, seeds, blocked);
    if (solver.canStand(component, removed)) break;
    const std::vector<int> failing = solver.leastResidualFailures(component, removed);
    if (failing.empty()) break;  // infeasible only within LP tolerance
    if (first_only) return {failing.front()};
    for (int x : failing) fall(x);
  }
  std::sort(fallen.begin(), fallen.end());
  return fallen;
}

}  // namespace

std::vector<int> fallingAfterRemoval(const EquilibriumSolver& solver, const Scene& scene,
                                     const std::vector<int>& removed, const std::vector<int>& held) {
  return cascade(solver, scene, removed, held, false);
}

std::optional<int> firstToMove(const EquilibriumSolver& solver, const Scene& scene, const std::vector<int>& removed,
                               const std::vector<int>& held) {
  const std::vector<int> first = cascade(solver, scene, removed, held, true);
  return first.empty() ? std::nullopt : std::optional<int>(first.front());
}

namespace {

// The pile as given cannot stand: who cannot (a cascade that starts from the
// least-residual failures of the whole pile), who is undetermined, and the
// solver's reference set to the pile less what cannot stand.
void findUnstable(EquilibriumSolver& solver, const Scene& scene, SupportReport& report) {
  const int n = static_cast<int>(scene.objects.size());
  const std::vector<int> movable = scene.movableObjects();
  auto rest = [&](const std::vector<char>& gone) {
    std::vector<int> left;
    for (int i : movable)
      if (!gone[i]) left.push_back(i);
    return left;
  };
  std::vector<int> falling = solver.leastResidualFailures(movable, std::vector<char>(n, 0));
  std::vector<char> removed(n, 0);
  for (int u : falling) removed[u] = 1;
  solver.setReference(rest(removed), removed);  // when it stands, the cascade below starts from it
  const std::vector<int> more = fallingAfterRemoval(solver, scene, falling);
  falling.insert(falling.end(), more.begin(), more.end());
  std::sort(falling.begin(), falling.end());
  report.unstable = falling;
  std::vector<char> undetermined(n, 0);
  for (int u : falling) removed[u] = undetermined[u] = 1;
  for (int u : falling)
    for (int x : neighbours(solver, scene, u)) undetermined[x] = 1;
  for (int i = 0; i < n; ++i)
    if (undetermined[i]) report.undetermined.push_back(i);
  if (!more.empty()) solver.setReference(rest(removed), removed);  // else it is the one set above
}

}  // namespace

std::string frictionModelName(const SupportReport& report) {
  if (report.contact_band) return "side_friction_contact_band";
  if (report.friction_scale > 1.0) return "side_friction_scaled";
  return report.side_friction ? "side_friction" : "thesis";
}

SupportReport analyzeSupport(const Scene& scene, const std::vector<Contact>& contacts, const SupportOptions& options) {
  const int n = static_cast<int>(scene.objects.size());
  SupportReport report;
  StaticsOptions statics = options.statics;
  auto solver = std::make_unique<EquilibriumSolver>(scene, contacts, statics);
  // Does the pile as given stand? Every movable object, jointly; its solution is
  // the reference of the regional certificates.
  const std::vector<char> nothing(n, 0);
  const std::vector<int> movable = scene.movableObjects();
  const bool may_add_side_friction = options.side_friction_when_needed && !statics.side_friction;
  if (may_add_side_friction || options.when_unstable == SupportOptions::WhenUnstable::kNothing) {
    // Where the pile may well not stand (another model is tried then, or this
    // is a probe): a body that cannot stand even with its neighbours held
    // shows at once that the pile cannot (a relaxation of the pile's LP), by
    // small LPs instead of a whole-pile one that has to prove infeasibility.
    report.equilibrium =
        std::all_of(movable.begin(), movable.end(), [&](int x) { return solver->canStand({x}, nothing); });
  }
  if (report.equilibrium) report.equilibrium = solver->setReference(movable, nothing);
  if (!report.equilibrium && may_add_side_friction) {
    statics.side_friction = true;
    solver = std::make_unique<EquilibriumSolver>(scene, contacts, statics);
    report.side_friction_automatic = true;
    report.equilibrium = solver->setReference(movable, nothing);
  }
  report.side_friction = statics.side_friction;
  if (!report.equilibrium && options.when_unstable == SupportOptions::WhenUnstable::kNothing) {
    report.lps = solver->lpCounts();
    return report;
  }
  if (!report.equilibrium) findUnstable(*solver, scene, report);
  report.act = actRelations(contacts, statics);
  if (!report.equilibrium && options.when_unstable == SupportOptions::WhenUnstable::kUnstableObjects) {
    report.unstable_ids = scene.idsOf(report.unstable);
    report.undetermined_ids = scene.idsOf(report.undetermined);
    report.lps = solver->lpCounts();
    return report;
  }

  // Which objects to test for removal: every object with a contact.
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i)
    if (!solver->contactsOf()[i].empty() && !std::binary_search(report.unstable.begin(), report.unstable.end(), i))
      candidates.push_back(i);

  std::vector<std::vector<int>> falls(n);      // per removed object
  std::vector<std::vector<int>> direct(n);     // neighbours that fail with it alone gone, others held
  std::mutex progress_mutex;
  int done = 0;
  parallelFor(static_cast<int>(candidates.size()), options.threads, [&](int k) {
    const int z = candidates[k];
    std::vector<char> removed(n, 0);
    removed[z] = 1;
    for (int u : report.unstable) removed[u] = 1;
    for (int x : neighbours(*solver, scene, z))
      if (!removed[x] && !solver->canStand({x}, removed)) {
        direct[z].push_back(x);
        if (options.first_mover_only) break;
      }
    if (options.analysis == SupportAnalysis::kCascade) {
      std::vector<int> gone = report.unstable;
      gone.push_back(z);
      if (!options.first_mover_only) falls[z] = fallingAfterRemoval(*solver, scene, gone);
      else if (!direct[z].empty()) falls[z] = direct[z];
      else falls[z] = cascade(*solver, scene, gone, {}, true);
    }
    if (options.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(++done, static_cast<int>(candidates.size()));
    }
  });

  if (options.analysis == SupportAnalysis::kLocal) {
    // Transitive closure of the direct relation over movable objects.
    for (int z : candidates) {
      std::set<int> reached(direct[z].begin(), direct[z].end());
      std::vector<int> stack(direct[z].begin(), direct[z].end());
      while (!stack.empty()) {
        const int x = stack.back();
        stack.pop_back();
        for (int y : direct[x])
          if (y != z && reached.insert(y).second) stack.push_back(y);
      }
      falls[z].assign(reached.begin(), reached.end());
    }
  }

  report.supports.assign(n, {});
  for (int z : candidates) {
    report.supports[z] = falls[z];
    for (int x : falls[z])
      report.support.push_back({z, x, scene.objects[z].id, scene.objects[x].id,
                                std::binary_search(direct[z].begin(), direct[z].end(), x)});
  }
  std::sort(report.support.begin(), report.support.end(), [](const SupportRelation& a, const SupportRelation& b) {
    return std::tie(a.supporter, a.supported) < std::tie(b.supporter, b.supported);
  });
  report.unstable_ids = scene.idsOf(report.unstable);
  report.undetermined_ids = scene.idsOf(report.undetermined);
  for (const std::vector<int>& supported : report.supports) report.supports_ids.push_back(scene.idsOf(supported));
  report.lps = solver->lpCounts();
  return report;
}

}  // namespace unpile
