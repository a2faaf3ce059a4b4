#pragma once
// Static equilibrium under unknown masses and friction (thesis §5.2.3, eqs. 5.2-5.5)
// as a linear program (COIN-OR CLP).
//
// Contact forces act at the vertices of each contact region: any point of action
// in the region is a convex combination of them, so this is exact, not sampled.
// Each vertex force lies in an *inscribed* friction pyramid with generators
// n + mu (cos t_j u + sin t_j v), so "feasible" is physically feasible under
// Coulomb friction with the contact's mu (the smaller of the two objects'
// bounds; feasibility is monotone in mu, so mu_max is the only value to test).
// The normal part is compressive by construction. Force and torque balance hold
// for every free body about its centroid; masses are LP variables within their
// bounds, which couples bodies solved together.
#include <unpile/contacts/contacts.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace unpile {

struct StaticsOptions {
  int friction_cone_edges = 8;  // generators of the inscribed friction pyramid (>= 3)
  // Thesis §5.2.3, case 3: across a (near-)vertical separating plane the ACT
  // relation is unknown and only a normal force is modelled. Turning this on
  // lets side friction hold objects, which a real pile may not keep.
  bool side_friction = false;
  double vertical_plane_tolerance_deg = 1.0;  // planes this close to vertical give no ACT
  double gravity = 9.81;                      // m/s^2, along -z
  // Every contact's mu is the smaller of its two objects' bounds times this: the
  // last step of the automatic friction model (SupportOptions::max_friction_scale).
  double friction_scale = 1.0;
  // Decide large components on regions first (EquilibriumSolver): same answers,
  // far fewer and smaller LPs. Off: every component is one LP, whole.
  bool regional_certificates = true;
  // Who must fall when bodies cannot stand jointly (leastResidualFailures):
  // kComponent, the least-residual solution over their whole connected component
  // (the rule before regions); kNearest (default), over the smallest region around
  // what changed since the reference that cannot stand with the bodies beyond it
  // held (the region of the certificates), so the blame stays near the removal
  // and the LP stays small. Both agree with the oracle alike (docs/evaluation.md).
  enum class FailureScope { kComponent, kNearest };
  FailureScope failure_scope = FailureScope::kNearest;
  // LPs of at least this many rows (6 per free body) go to CLP's barrier first,
  // smaller ones to its dual simplex, whose pivots grow with the rows: from about
  // 40 cartons on the barrier is the faster (docs/benchmarks.md). Each takes
  // over when the other gives up. A feasibility verdict is the same either way;
  // the barrier's least-residual solution is an interior one, in which a body
  // needs a residual when it does in some least-residual solution, where a
  // vertex may show fewer (the optimum need not be unique).
  int barrier_rows = 240;
};

// ACT(actor, reactor), Proposition 5.1: across a plane that is not vertical, the
// object on the upper side acts on the one below.
struct Act {
  int actor = 0, reactor = 0;
  std::string actor_id, reactor_id;
};
std::vector<Act> actRelations(const std::vector<Contact>& contacts, const StaticsOptions& options = {});

// Process-wide allocator tuning for programs that solve many small LPs; the
// library never calls it itself. CLP's factorization allocates about 1 MB of work
// areas per solve, even for a 6-row LP, and frees them after it; glibc's default
// (dynamic) thresholds hand that memory back to the OS and page-fault it in again
// for the next LP, which made a small LP cost 5-6 times its solve. On glibc this
// raises the mmap and trim thresholds once (8 MB / 32 MB) so such blocks stay in
// the heap. Results are unaffected; only where memory comes from. Elsewhere, a
// no-op.
void retainLpWorkspace();

// LPs solved so far by one solver, for benchmarks and reports.
struct LpCounts {
  long plain = 0;     // a component's LP, whole
  long regional = 0;  // LPs over a region of a component (certificates, see canStand)
  long residual = 0;  // least-residual LPs
  long columns = 0;   // columns of all of them, summed
  // LPs CLP stopped on without an answer (numerical trouble, iteration limit):
  // each is taken as "cannot stand", the cautious answer, and reported.
  long failed = 0;
  LpCounts& operator+=(const LpCounts& other) {
    plain += other.plain;
    regional += other.regional;
    residual += other.residual;
    columns += other.columns;
    failed += other.failed;
    return *this;
  }
};

// Answers "can these bodies stand?" for one scene and its contacts. Thread-safe.
//
// How queries are answered (every answer is the exact answer of the one LP of
// the query; docs/benchmarks.md "Support analysis" measures the effect):
//  * A query's LP is block-diagonal over the connected components of the free
//    bodies (masses are per body; only a contact between two free bodies couples
//    them), so each component is solved on its own.
//  * A component's LP depends only on its bodies and on which of their contacts
//    are gone, so its answer is memoised on exactly that: the removal analysis
//    asks the same question many times.
//  * Regional certificates, once a reference solution is set (setReference):
//    a removal disturbs the balance of the bodies next to what is gone, so a
//    large component is first decided on a region R around them. If R can stand
//    with the forces on its boundary held at the reference solution, the whole
//    component stands (outside R the reference still balances every body). If R
//    cannot stand even with every body beyond it held in place (any boundary
//    force), the component cannot. Otherwise R grows by contact hops, up to the
//    whole component, where both LPs are the query's own.
//  * leastResidualFailures is solved from scratch, over the whole component or
//    (StaticsOptions::failure_scope) over the nearest region that cannot stand.
//  * Programs that solve many LPs should call retainLpWorkspace() once first.
class EquilibriumSolver {
 public:
  EquilibriumSolver(const Scene& scene, const std::vector<Contact>& contacts, const StaticsOptions& options = {});

  // Can the bodies in `free` be at rest together, masses within bounds, with the
  // bodies flagged in `removed` gone and every other body held where it is?
  bool canStand(const std::vector<int>& free, const std::vector<char>& removed) const;

  // When they cannot: the bodies that need a residual wrench in the solution of
  // least total residual (a small set that must move for the rest to stand),
  // over the scope of StaticsOptions::failure_scope.
  std::vector<int> leastResidualFailures(const std::vector<int>& free, const std::vector<char>& removed) const;

  // Solves the LP of `free` with `removed` gone and, when they stand, keeps its
  // solution as the reference of the regional certificates. Returns whether they
  // stand. Not thread-safe: call it before querying from several threads.
  bool setReference(const std::vector<int>& free, const std::vector<char>& removed);

  // The reference moved on to `free` with `removed` gone, where `removed` only
  // adds to the reference's and the rest is known to stand (a plan's step): the
  // forces of a region around what is gone, from the first region that stands
  // with its boundary at the reference forces, the reference's beyond it; the
  // whole LP only when no region does. Returns whether they stand.
  bool advanceReference(const std::vector<int>& free, const std::vector<char>& removed);

  // Contacts of each object (indices into the contact list).
  const std::vector<std::vector<int>>& contactsOf() const { return contacts_of_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  LpCounts lpCounts() const;

 private:
  struct Lp;
  struct Memo;
  struct Reference;
  class Region;
  // Contacts to `boundary_fixed` bodies carry the reference's forces as constants.
  Lp build(const std::vector<int>& free, const std::vector<char>& removed, bool with_residuals,
           const std::vector<char>* boundary_fixed = nullptr) const;
  bool componentCanStand(const std::vector<int>& bodies, const std::vector<char>& removed) const;
  std::optional<bool> regionalCanStand(const std::vector<int>& bodies, const std::vector<char>& removed) const;
  std::vector<int> solveLeastResidual(const std::vector<int>& free, const std::vector<char>& removed) const;
  std::optional<std::vector<int>> nearestFailures(const std::vector<int>& bodies,
                                                  const std::vector<char>& removed) const;
  int countedSolve(const Lp& lp, std::atomic<long>& counter, std::vector<double>* solution) const;
  void addContactWrenches(const Lp& lp, const std::vector<double>& x, Reference& reference) const;

  const Scene& scene_;
  std::vector<Contact> contacts_;
  StaticsOptions options_;
  std::vector<std::vector<int>> contacts_of_;
  std::vector<Vec3List> generators_;     // per contact, force directions on object a
  std::shared_ptr<Memo> memo_;  // shared by copies (nearest failures also depend on the reference: set it first)
  std::shared_ptr<const Reference> reference_;
};

}  // namespace unpile
