#include <unpile/decision/decision.hpp>

#include <algorithm>
#include <climits>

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
// the LPs of the steps before it counted in.
void adopt(SupportReport report, SceneAnalysis& a) {
  report.side_friction_automatic = true;
  report.lps += a.support.lps;
  a.support = std::move(report);
}

// Side friction, fixed: the model of every later step of the automatic model.
SupportOptions withSideFriction(const SupportOptions& options) {
  SupportOptions side = options;
  side.statics.side_friction = true;
  side.side_friction_when_needed = false;
  return side;
}

// The automatic model's step after side friction (SupportOptions::contact_band):
// the pile cannot stand even with side friction, so the contacts of every pair
// with an object that cannot stand are found again within the band: pairs that
// far apart touch, their faces still selected within the contact tolerance.
// Kept only when the pile then stands.
bool tryContactBand(const Scene& scene, const AnalysisOptions& options, SceneAnalysis& a) {
  std::vector<char> failing(scene.objects.size(), 0);
  for (int u : a.support.unstable) failing[u] = 1;
  std::vector<Contact> contacts;
  for (const Contact& c : a.contacts)
    if (!failing[c.a] && !failing[c.b]) contacts.push_back(c);
  ContactOptions band = options.contacts;
  band.band = options.support.contact_band;
  for (Contact& c : findContactsOf(scene, failing, band)) contacts.push_back(std::move(c));
  const SupportOptions side = withSideFriction(options.support);
  if (!pileStands(scene, contacts, side.statics, a.support.lps)) return false;
  SupportReport banded = analyzeSupport(scene, contacts, side);
  banded.contact_band = true;
  adopt(std::move(banded), a);
  a.contacts = std::move(contacts);
  return true;
}

// The last step (SupportOptions::max_friction_scale): the least friction scale,
// in steps of 0.1, at which the pile as found stands.
bool tryFrictionScale(const Scene& scene, const AnalysisOptions& options, SceneAnalysis& a) {
  SupportOptions scaled = withSideFriction(options.support);
  const double max_scale = options.support.max_friction_scale;
  for (int step = 1; scaled.statics.friction_scale < max_scale; ++step) {
    scaled.statics.friction_scale = std::min((10 + step) / 10.0, max_scale);
    if (!pileStands(scene, a.contacts, scaled.statics, a.support.lps)) continue;
    SupportReport report = analyzeSupport(scene, a.contacts, scaled);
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
  first.removals_when_unstable = options.support.removals_when_unstable && !automatic;
  a.support = analyzeSupport(scene, a.contacts, first);
  if (!a.support.equilibrium && automatic) {
    const bool banded = options.support.contact_band > options.contacts.tolerance && tryContactBand(scene, options, a);
    if (!banded && !tryFrictionScale(scene, options, a))
      adopt(analyzeSupport(scene, a.contacts, withSideFriction(options.support)), a);
  }
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
