#pragma once
// Support relations (thesis §5.2.3, Algorithm 5.2): SUPP(Z, X) when removing Z
// makes X lose its motionless state, directly or through others.
#include <unpile/statics/equilibrium.hpp>

#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace unpile {

enum class SupportAnalysis {
  // Algorithm 5.2: X with its other neighbours held fixed; SUPP(Z, X) when X
  // cannot stand once Z is gone; then the transitive closure.
  kLocal,
  // Remove Z; the objects that can no longer stand go too, repeatedly; then what
  // remains must stand jointly (masses within bounds), or who must fall goes.
  kCascade,
};

struct SupportOptions {
  SupportAnalysis analysis = SupportAnalysis::kCascade;
  StaticsOptions statics;
  // A pile that was seen at rest stands: when it cannot stand as given in the
  // thesis' model (no friction across vertical contacts, statics.side_friction
  // off), analyse it with side friction instead. The report says which model
  // answered. Off: the thesis' model as set, whatever the outcome.
  bool side_friction_when_needed = true;
  // The last step of that automatic model (analyzeScene, not analyzeSupport):
  // when the pile cannot stand even with side friction, the contacts of what
  // cannot stand are found again within this gap (m), as a simulator's persistent
  // contact manifolds keep near-touching points. Bullet keeps a point until it
  // separates by more than its breaking threshold, 0.02 x the shape's bounding
  // radius (about 5-10 mm for a carton). The answer changes only when the pile
  // then stands. Not above the contact tolerance: no band.
  double contact_band = 0.01;
  // The step after it (analyzeScene): when the pile still cannot stand, every
  // friction coefficient is scaled by the least of 1.1, 1.2, ... up to this that
  // lets it stand, with the contacts as found. A pile seen at rest has at least
  // the friction that holds it, and stated coefficients are estimates. The bound:
  // Bullet, which settles generated piles and is the oracle, limits the friction
  // along each of two tangent directions to mu N separately, up to sqrt(2) mu N
  // in all. 1: no scaling.
  double max_friction_scale = std::numbers::sqrt2;
  // What the report of a pile that cannot stand as given holds: kEverything,
  // its unstable and undetermined objects and the removal answers of the rest;
  // kUnstableObjects, those objects only; kNothing, only equilibrium = false (a
  // probe of a model, as analyzeScene's later steps are: a pile that stands
  // gets its whole analysis, from the solution that showed it stands).
  enum class WhenUnstable { kEverything, kUnstableObjects, kNothing };
  WhenUnstable when_unstable = WhenUnstable::kEverything;
  // For callers that only ask which removals are safe (plans): each removal's
  // cascade stops at the first object shown to move, and `supports` lists that
  // one alone. Safe removals are found exactly as in the whole cascade; an
  // unsafe one costs 1, not the number of objects that move.
  bool first_mover_only = false;
  int threads = 0;  // removals analysed in parallel; 0: all hardware threads
  // Called after each analysed removal, from any thread, serialised.
  std::function<void(int done, int total)> progress;
};

struct SupportRelation {
  int supporter = 0, supported = 0;
  std::string supporter_id, supported_id;
  bool direct = false;  // the two touch, and the supported object fails without the supporter alone
};

struct SupportReport {
  bool equilibrium = true;   // the scene as given can be at rest jointly
  std::vector<int> unstable; // when not: the objects that cannot
  std::vector<std::string> unstable_ids;
  // Objects whose removal answers cannot be trusted: the unstable ones and every
  // movable object touching one (it may be pushed or dragged when they move).
  // The other answers assume the unstable objects have fallen away.
  std::vector<int> undetermined;
  std::vector<std::string> undetermined_ids;
  // Objects held only in a later step of the automatic model (the contact band
  // or a friction scale): they could not stand with side friction, the stated
  // coefficients and the contacts as found. They rest, but barely, and a
  // disturbance may move them (docs/evaluation.md: in a 100-carton pile two such
  // cartons move after almost every removal in simulation).
  std::vector<int> marginal;
  std::vector<std::string> marginal_ids;
  bool side_friction = false;            // the model that answered allowed friction across vertical contacts
  bool side_friction_automatic = false;  // ... because the pile could not stand without it
  bool contact_band = false;             // ... and only with its contacts found within SupportOptions::contact_band
  double friction_scale = 1.0;           // ... or only with friction coefficients scaled by this (> 1)
  LpCounts lps;
  std::vector<Act> act;
  std::vector<SupportRelation> support;          // sorted by (supporter, supported)
  std::vector<std::vector<int>> supports;        // per object: movable objects that lose rest without it
  std::vector<std::vector<std::string>> supports_ids;
};

// The model that answered, as reports name it: "thesis", "side_friction",
// "side_friction_contact_band" or "side_friction_scaled".
std::string frictionModelName(const SupportReport& report);

SupportReport analyzeSupport(const Scene& scene, const std::vector<Contact>& contacts,
                             const SupportOptions& options = {});

// The movable objects that cannot stay at rest once `removed` are gone, with
// `held` objects kept in place (a second arm); `removed` themselves excluded.
std::vector<int> fallingAfterRemoval(const EquilibriumSolver& solver, const Scene& scene,
                                     const std::vector<int>& removed, const std::vector<int>& held = {});

// The first object shown to move once `removed` are gone (held as above), if
// any: the same cascade, stopped there. Nothing iff fallingAfterRemoval is empty.
std::optional<int> firstToMove(const EquilibriumSolver& solver, const Scene& scene, const std::vector<int>& removed,
                               const std::vector<int>& held = {});

}  // namespace unpile
