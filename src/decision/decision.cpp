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

// The automatic model's last step (SupportOptions::contact_band): the pile cannot
// stand even with side friction, so the contacts of every pair with an object
// that cannot stand are found again within the band: pairs that far apart touch,
// their faces still selected within the contact tolerance. Kept only when the
// pile then stands.
void tryContactBand(const Scene& scene, const AnalysisOptions& options, SceneAnalysis& a) {
  std::vector<char> failing(scene.objects.size(), 0);
  for (int u : a.support.unstable) failing[u] = 1;
  std::vector<Contact> contacts;
  for (const Contact& c : a.contacts)
    if (!failing[c.a] && !failing[c.b]) contacts.push_back(c);
  ContactOptions band = options.contacts;
  band.band = options.support.contact_band;
  for (Contact& c : findContactsOf(scene, failing, band)) contacts.push_back(std::move(c));
  SupportOptions side = options.support;
  side.statics.side_friction = true;
  side.side_friction_when_needed = false;
  SupportReport banded = analyzeSupport(scene, contacts, side);
  if (!banded.equilibrium) return;
  banded.side_friction_automatic = banded.contact_band = true;
  const LpCounts& before = a.support.lps;
  banded.lps.plain += before.plain;
  banded.lps.regional += before.regional;
  banded.lps.residual += before.residual;
  banded.lps.columns += before.columns;
  banded.lps.failed += before.failed;
  a.contacts = std::move(contacts);
  a.support = std::move(banded);
}

}  // namespace

SceneAnalysis analyzeScene(const Scene& scene, const AnalysisOptions& options) {
  SceneAnalysis a;
  a.contacts = findContacts(scene, options.contacts);
  a.support = analyzeSupport(scene, a.contacts, options.support);
  if (!a.support.equilibrium && a.support.side_friction_automatic &&
      options.support.contact_band > options.contacts.tolerance)
    tryContactBand(scene, options, a);
  a.decision = decide(scene, a.support);
  return a;
}

}  // namespace unpile
