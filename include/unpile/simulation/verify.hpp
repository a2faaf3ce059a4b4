#pragma once
// Removals checked by simulation (`--verify K`). The static analysis answers
// "can X stay at rest?"; it does not see an object roll into the gap a removal
// leaves, or be knocked over by what falls (docs/evaluation.md: `nudged`,
// `knocked_over`). Where a robot would rather pay for certainty, the K best
// candidates (determined, least cost, highest first) are removed in Bullet, as
// the oracle does, and an object is then called safe only if nothing moved.
#include <unpile/decision/decision.hpp>
#include <unpile/simulation/oracle.hpp>

namespace unpile {

struct VerifyOptions {
  int candidates = 3;   // K
  OracleOptions oracle;  // how each removal is simulated (the oracle's defaults)
};

// Simulates the removal of the K best candidates of `analysis`, records what
// moved in their decisions (ObjectDecision::verified_moved) and recomputes
// `safest`. Returns the objects simulated, best first.
std::vector<int> verifyRemovals(const Scene& scene, SceneAnalysis& analysis, const VerifyOptions& options);

}  // namespace unpile
