#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <climits>
#include <iterator>

namespace unpile {

Decision decide(const Scene& scene, const SupportReport& report) {
  Decision d;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (scene.objects[i].is_static) continue;
    const bool determined = !std::binary_search(report.undetermined.begin(), report.undetermined.end(), i);
    ObjectDecision& o = d.objects.emplace_back();
    o.object = i;
    o.id = scene.objects[i].id;
    o.supports = report.supports[i];
    o.supports_ids = scene.idsOf(report.supports[i]);
    o.cost = static_cast<int>(report.supports[i].size());
    o.determined = determined;
  }
  d.rankSafest();
  return d;
}

void Decision::rankSafest() {
  auto eligible = [](const ObjectDecision& o) {
    return o.determined && (!o.verified_moved || o.verified_moved->empty());
  };
  int least = INT_MAX;
  for (const ObjectDecision& o : objects)
    if (eligible(o)) least = std::min(least, o.cost);
  safest.clear();
  safest_ids.clear();
  for (const ObjectDecision& o : objects)
    if (eligible(o) && o.cost == least) {
      safest.push_back(o.object);
      safest_ids.push_back(o.id);
    }
}

namespace {

// The answer of a later step of the automatic model replaces the analysis, with
// the LPs of the steps before it counted in; where the pile stands in it, what
// could not stand with side friction alone is held only by this step.
void adopt(SupportReport report, SceneAnalysis& a) {
  report.side_friction_automatic = true;
  if (report.equilibrium) {
    report.marginal = a.support.unstable;
    report.marginal_ids = a.support.unstable_ids;
  }
  report.lps += a.support.lps;
  a.support = std::move(report);
}

// Side friction, fixed: the model of every later step of the automatic model,
// each a probe that answers in full only when the pile stands in it.
SupportOptions laterStep(const SupportOptions& options) {
  SupportOptions side = options;
  side.statics.side_friction = true;
  side.side_friction_when_needed = false;
  side.when_unstable = SupportOptions::WhenUnstable::kNothing;
  return side;
}

// Whether two contact lists give the same LP: the same pairs, normals and points.
bool samePointSets(const std::vector<Contact>& x, const std::vector<Contact>& y) {
  return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const Contact& p, const Contact& q) {
    return p.a == q.a && p.b == q.b && p.normal == q.normal && p.points == q.points;
  });
}

constexpr int kRelaxationHops = 3;  // beyond, the regions are no longer small

// Whether the objects that could not stand in a weaker model, with the movable
// objects within a few contact hops, still cannot stand with every other body
// held: a relaxation of the pile's LP, so "cannot" holds for the pile, shown by
// small LPs instead of a whole-pile one that must prove infeasibility.
bool cannotStandAround(const Scene& scene, const std::vector<Contact>& contacts, const StaticsOptions& statics,
                       const std::vector<int>& unstable, LpCounts& lps) {
  if (unstable.empty()) return false;
  const EquilibriumSolver solver(scene, contacts, statics);
  const std::vector<char> nothing(scene.objects.size(), 0);
  std::vector<char> in_region(scene.objects.size(), 0);
  for (int u : unstable) in_region[u] = 1;
  bool cannot = false;
  for (int hop = 0; hop < kRelaxationHops && !cannot; ++hop) {
    std::vector<char> next = in_region;
    for (const Contact& c : contacts) {
      if (in_region[c.a] && !scene.objects[c.b].is_static) next[c.b] = 1;
      if (in_region[c.b] && !scene.objects[c.a].is_static) next[c.a] = 1;
    }
    in_region = std::move(next);
    std::vector<int> region;
    for (int i = 0; i < static_cast<int>(in_region.size()); ++i)
      if (in_region[i]) region.push_back(i);
    cannot = !solver.canStand(region, nothing);
  }
  lps += solver.lpCounts();
  return cannot;
}

// The automatic model's step after side friction (SupportOptions::contact_band):
// the pile cannot stand even with side friction, so the contacts of every pair
// with an object that cannot stand are found again within the band: pairs that
// far apart touch, their faces still selected within the contact tolerance.
// Kept only when the pile then stands.
bool tryContactBand(const Scene& scene, const AnalysisOptions& options, SceneAnalysis& a) {
  std::vector<char> failing(scene.objects.size(), 0);
  for (int u : a.support.unstable) failing[u] = 1;
  std::vector<Contact> contacts, before;
  for (const Contact& c : a.contacts) (failing[c.a] || failing[c.b] ? before : contacts).push_back(c);
  ContactOptions band = options.contacts;
  band.band = options.support.contact_band;
  std::vector<Contact> found = findContactsOf(scene, failing, band);
  if (samePointSets(found, before)) return false;  // the LP that could not stand, again
  contacts.insert(contacts.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  const SupportOptions side = laterStep(options.support);
  if (cannotStandAround(scene, contacts, side.statics, a.support.unstable, a.support.lps)) return false;
  SupportReport banded = analyzeSupport(scene, contacts, side);
  if (!banded.equilibrium) {
    a.support.lps += banded.lps;
    return false;
  }
  banded.contact_band = true;
  adopt(std::move(banded), a);
  a.contacts = std::move(contacts);
  return true;
}

// The last step (SupportOptions::max_friction_scale): the least friction scale,
// in steps of 0.1, at which the pile as found stands.
bool tryFrictionScale(const Scene& scene, const AnalysisOptions& options, SceneAnalysis& a) {
  SupportOptions scaled = laterStep(options.support);
  const double max_scale = options.support.max_friction_scale;
  for (int step = 1; scaled.statics.friction_scale < max_scale; ++step) {
    scaled.statics.friction_scale = std::min((10 + step) / 10.0, max_scale);
    if (cannotStandAround(scene, a.contacts, scaled.statics, a.support.unstable, a.support.lps)) continue;
    SupportReport report = analyzeSupport(scene, a.contacts, scaled);
    if (!report.equilibrium) {
      a.support.lps += report.lps;
      continue;
    }
    report.friction_scale = scaled.statics.friction_scale;
    adopt(std::move(report), a);
    return true;
  }
  return false;
}

}  // namespace

SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options) {
  SceneAnalysis a;
  a.contacts = findContacts(scene, options.contacts);
  // The removals of a pile that cannot stand are analysed only once no later
  // step of the automatic model lets it stand.
  const bool automatic = options.support.side_friction_when_needed && !options.support.statics.side_friction;
  SupportOptions first = options.support;
  if (automatic) first.when_unstable = SupportOptions::WhenUnstable::kUnstableObjects;
  a.support = analyzeSupport(scene, a.contacts, first);
  if (!a.support.equilibrium && automatic) {
    const bool banded = options.support.contact_band > options.contacts.tolerance && tryContactBand(scene, options, a);
    if (!banded && !tryFrictionScale(scene, options, a)) {
      SupportOptions side = laterStep(options.support);
      side.when_unstable = options.support.when_unstable;
      adopt(analyzeSupport(scene, a.contacts, side), a);
    }
  }
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
