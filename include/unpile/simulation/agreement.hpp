#pragma once
// Agreement between the support analysis (`analyze`, both analyses) and the
// simulated removal ground truth (`oracle`) on the same piles: per removal
// (safe vs unsafe) and per ordered pair (SUPP(Z, X) vs "X moved when Z was
// removed"), as confusion matrices, with the disagreeing removals listed.
// Positive means "unsafe" / "supports" / "moved"; the analysis is the
// prediction and the oracle the truth. A removal is "unsafe" per the analysis
// when the object is not reported safe: it supports something, or it is
// undetermined (the pile cannot stand as given and it is, or touches, what cannot).
#include <unpile/decision/decision.hpp>
#include <unpile/simulation/oracle.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile {

struct Confusion {
  long tp = 0;  // analysis positive, oracle positive
  long fp = 0;  // analysis positive, oracle negative
  long fn = 0;  // analysis negative, oracle positive
  long tn = 0;  // both negative
  void add(bool analysis, bool oracle);
  Confusion& operator+=(const Confusion& c);
  long total() const { return tp + fp + fn + tn; }
  // Rates; none where they are 0/0 (nothing counted, nothing predicted positive,
  // nothing to find): undefined, not perfect.
  std::optional<double> accuracy() const;   // (tp + tn) / total
  std::optional<double> precision() const;  // tp / (tp + fp)
  std::optional<double> recall() const;     // tp / (tp + fn)
};

// Why an ordered pair (Z, X) disagrees: a first sorting of each case from what
// the analysis and the oracle saw, so that the disagreements can be counted by
// kind (docs/evaluation.md).
enum class DisagreementCause {
  // Missed: X moved when Z was removed, the analysis has it staying.
  kUnstableAsGiven,  // the analysis finds X cannot rest even before the removal, so discounts it
  kNudged,           // X moved less than twice a threshold: pushed rather than fallen
  kKnockedOver,      // X touches neither Z nor anything the analysis has falling
  kHeldByAnalysis,   // X touches Z or a predicted faller: the LP finds forces that the simulation did not
  // False alarm: the analysis has X falling, it stayed.
  kCrept,            // X moved more than half a threshold, but less than one
  kStayed,           // X hardly moved
};
std::string toString(DisagreementCause cause);

struct PairDisagreement {
  std::string id;  // X
  DisagreementCause cause = DisagreementCause::kStayed;
  double translation = 0.0;   // oracle: X's largest deviation from the control run, m
  double rotation_deg = 0.0;  // ... and deg
};

// A removal on which the analysis and the oracle differ.
struct Disagreement {
  std::string removed;
  std::vector<std::string> analysis;  // what the analysis says loses rest
  std::vector<std::string> oracle;    // what moved in simulation
  double max_translation = 0.0;       // oracle: largest deviation from the control run (m, deg)
  double max_rotation_deg = 0.0;
  std::vector<PairDisagreement> pairs;  // the objects in one list and not the other
};

struct AnalysisAgreement {
  bool equilibrium = true;            // the analysis found the pile able to stand as given
  std::vector<std::string> unstable;  // when not: the objects it finds cannot
  Confusion removal, pair;
  std::vector<Disagreement> disagreements;
};

struct PileAgreement {
  std::string scene;           // file name
  std::string kind;            // generation.kind, or "-" for scenes not generated
  int objects = 0;             // movable objects
  std::vector<std::string> control_moved;  // objects that moved with nothing removed
  AnalysisAgreement local, cascade;
};

// Compares both analyses with the oracle for one pile; `kind` labels it. The
// oracle's thresholds sort the disagreements (DisagreementCause).
PileAgreement comparePile(const std::string& scene_name, const std::string& kind, const Scene& scene,
                          const SceneAnalysis& local, const SceneAnalysis& cascade, const OracleResult& oracle,
                          const OracleOptions& oracle_options = {});

// Report: per-pile records, totals, and totals by kind and by size (rates that
// are 0/0 are null). Totals are always recomputed from the per-pile records, so
// reports merge by concatenating their "piles" (agreementFromJson).
nlohmann::json agreementJson(const std::vector<PileAgreement>& piles);
std::vector<PileAgreement> agreementFromJson(const nlohmann::json& report);  // throws std::invalid_argument
// Confusion matrices and rates per analysis, a summary by kind and size, and the
// disagreements (at most `max_listed`).
std::string agreementTable(const std::vector<PileAgreement>& piles, int max_listed = 200);

}  // namespace unpile
