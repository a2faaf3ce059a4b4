#include <unpile/report/reports.hpp>

#include <cstdio>
#include <algorithm>
#include <map>
#include <sstream>

namespace unpile {
namespace {

nlohmann::json vecJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::string idList(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : " ") + id;
  return s.empty() ? "-" : s;
}

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// Which model answered, and what cannot stand as given (tables and summaries).
std::string standingNotes(const SceneAnalysis& a) {
  std::string s;
  if (a.support.side_friction_automatic)
    s += "friction across vertical contacts allowed: the pile cannot stand as given without it\n";
  if (a.support.contact_band)
    s += "contacts of what could not stand found within the contact band: the pile cannot stand without them\n";
  if (a.support.friction_scale > 1.0)
    s += format("friction coefficients scaled by %g: the pile cannot stand as given with those stated\n",
                a.support.friction_scale);
  if (!a.support.marginal.empty())
    s += "held only so, barely (a disturbance may move them): " + idList(a.support.marginal_ids) + "\n";
  if (!a.support.equilibrium) {
    s += "pile cannot be at rest as given: " + idList(a.support.unstable_ids) + "\n";
    s += "undetermined (not at rest, or touching what is not): " + idList(a.support.undetermined_ids) + "\n";
  }
  return s;
}

// Why an object's removal answer is not evidence (SupportReport::undetermined).
std::string undeterminedReason(const SceneAnalysis& a, int object) {
  const std::vector<int>& unstable = a.support.unstable;
  auto isUnstable = [&](int i) { return std::binary_search(unstable.begin(), unstable.end(), i); };
  std::map<int, std::string> touched;  // by index: listed in scene order
  bool touches_anything = false;
  for (const Contact& c : a.contacts) {
    touches_anything = touches_anything || c.a == object || c.b == object;
    if (c.a == object && isUnstable(c.b)) touched[c.b] = c.b_id;
    if (c.b == object && isUnstable(c.a)) touched[c.a] = c.a_id;
  }
  if (isUnstable(object))
    return touches_anything ? "cannot stand as given" : "cannot stand as given: touches nothing (floating)";
  std::vector<std::string> ids;
  for (const auto& [index, id] : touched) ids.push_back(id);
  return "touches " + idList(ids) + ", which cannot stand as given";
}

}  // namespace

nlohmann::json refinementJson(const RefineResult& r) {
  nlohmann::json out = {{"success", r.success},
          {"method", toString(r.method)},
          {"nodes", r.nodes},
          {"seconds", r.seconds},
          {"total_translation", r.total_translation},
          {"initial_overlaps", r.initial_overlaps},
          {"remaining_overlaps", r.remaining_overlaps},
          {"remaining_depth", r.remaining_depth},
          {"lp_failures", r.lp_failures}};
  if (r.settle_lps > 0) {
    out["settle_lps"] = r.settle_lps;
    out["settle_complete"] = r.settle_complete;
    out["settle_reach"] = kSettleReach;
    out["unsupported"] = r.unsupported_ids;
  }
  return out;
}

nlohmann::json analysisJson(const SceneDocument& doc, const SceneAnalysis& a) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : a.contacts) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& p : c.points) points.push_back(vecJson(toFileFrame(doc, p)));
    contacts.push_back({{"a", c.a_id},
                        {"b", c.b_id},
                        {"type", toString(c.type)},
                        {"points", points},
                        {"normal", vecJson(toFileFrame(doc, c.normal))},
                        {"gap", c.gap}});
  }
  nlohmann::json act = nlohmann::json::array();
  for (const Act& r : a.support.act)
    act.push_back({{"actor", r.actor_id}, {"reactor", r.reactor_id}});
  nlohmann::json support = nlohmann::json::array();
  for (const SupportRelation& s : a.support.support)
    support.push_back({{"supporter", s.supporter_id}, {"supported", s.supported_id}, {"direct", s.direct}});
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectDecision& o : a.decision.objects) {
    nlohmann::json object = {{"id", o.id},
                             {"supports", o.supports_ids},
                             {"cost", o.cost},
                             {"safe", o.safe()},
                             {"determined", o.determined}};
    if (!o.determined) object["undetermined_because"] = undeterminedReason(a, o.object);
    if (o.verified_moved_ids) object["verified_moved"] = *o.verified_moved_ids;
    objects.push_back(object);
  }
  return {{"equilibrium", a.support.equilibrium},
          {"friction_model", frictionModelName(a.support)},
          {"friction_model_automatic", a.support.side_friction_automatic},
          {"friction_scale", a.support.friction_scale},
          {"unstable", a.support.unstable_ids},
          {"undetermined", a.support.undetermined_ids},
          {"marginal", a.support.marginal_ids},
          {"contacts", contacts},
          {"act", act},
          {"support", support},
          {"objects", objects},
          {"safest", a.decision.safest_ids},
          {"lp_failures", a.support.lps.failed}};
}

nlohmann::json planJson(const Plan& plan) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PlanStep& s : plan.steps) {
    nlohmann::json step = {{"remove", s.id}, {"cost", s.cost}};
    if (s.hold_id) step["hold"] = *s.hold_id;
    if (!s.moved_ids.empty()) step["moved"] = s.moved_ids;
    steps.push_back(step);
  }
  nlohmann::json out = {{"steps", steps}, {"complete", plan.complete}, {"outcome", toString(plan.outcome)}};
  if (!plan.note.empty()) out["note"] = plan.note;
  return out;
}

std::string costTable(const SceneAnalysis& a) {
  std::map<int, std::vector<std::string>> by_cost;
  for (const ObjectDecision& o : a.decision.objects)
    if (o.determined) by_cost[o.cost].push_back(o.id);
  std::ostringstream out;
  out << "cost  objects\n";
  for (const auto& [cost, ids] : by_cost) out << format("%4d  ", cost) << idList(ids) << "\n";
  out << standingNotes(a);
  for (const ObjectDecision& o : a.decision.objects)
    if (o.verified_moved_ids)
      out << "removal of " << o.id << " simulated: "
          << (o.verified_moved_ids->empty() ? "nothing moved" : "moved " + idList(*o.verified_moved_ids)) << "\n";
  return out.str();
}

std::string planTable(const Plan& plan) {
  int width = 6;  // "remove"
  for (const PlanStep& s : plan.steps) width = std::max(width, static_cast<int>(s.id.size()));
  std::ostringstream out;
  out << format("step  %-*s  cost  %-*s  moves\n", width, "remove", width, "hold");
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& s = plan.steps[k];
    out << format("%4d  %-*s  %4d  %-*s  ", static_cast<int>(k + 1), width, s.id.c_str(), s.cost, width,
                  s.hold_id.value_or("-").c_str())
        << idList(s.moved_ids) << "\n";
  }
  out << "outcome: " << toString(plan.outcome);
  // A complete plan removes every movable object, one a step.
  if (plan.complete) out << format(", all %d movable objects removed", static_cast<int>(plan.steps.size()));
  if (!plan.note.empty()) out << ": " << plan.note;
  out << "\n";
  return out.str();
}

std::string refineSummary(const SceneDocument& doc, const RefineResult& r) {
  std::string s = format("%s: %d objects (%d movable), %d inter-penetrating pairs\n", doc.name.c_str(),
                         static_cast<int>(doc.scene.objects.size()), doc.scene.movableCount(), r.initial_overlaps);
  s += format("refine (%s): %s in %.1f ms, %d %s, total translation %.4f m\n", toString(r.method).c_str(),
              r.success ? "inter-penetration free" : "NOT resolved", r.seconds * 1e3, r.nodes,
              r.method == RefineMethod::kSlp ? "LPs" : "nodes", r.total_translation);
  if (!r.success) s += format("  %d pairs still overlap, total depth %.4f m\n", r.remaining_overlaps, r.remaining_depth);
  if (!r.unsupported_ids.empty())
    s += format("  not settled, no static object within %.2f m below: %s\n", kSettleReach,
                idList(r.unsupported_ids).c_str());
  if (r.settle_lps > 0 && !r.settle_complete)
    s += format("  settling stopped at its limit of %d LPs with objects still moving\n", kSettleMaxLps);
  return s;
}

std::string runSummary(const SceneDocument& doc, const RefineResult& refined, const SceneAnalysis& a,
                       const Plan& plan) {
  std::string s = refineSummary(doc, refined);
  std::map<ContactType, int> types;
  for (const Contact& c : a.contacts) ++types[c.type];
  s += format("contacts: %d (face-face %d, edge-face %d, vertex-face %d, edge-edge %d), %d ACT, %d SUPP\n",
              static_cast<int>(a.contacts.size()), types[ContactType::kFaceFace], types[ContactType::kEdgeFace],
              types[ContactType::kVertexFace], types[ContactType::kEdgeEdge], static_cast<int>(a.support.act.size()),
              static_cast<int>(a.support.support.size()));
  s += standingNotes(a);
  s += "safest to remove first: " +
       (a.decision.safest_ids.empty() ? std::string("none can be shown safe") : idList(a.decision.safest_ids)) + "\n";
  s += format("unloading plan (%d steps%s):", static_cast<int>(plan.steps.size()), plan.complete ? "" : ", incomplete");
  for (const PlanStep& step : plan.steps) {
    s += " " + step.id;
    if (step.hold_id) s += "(hold " + *step.hold_id + ")";
  }
  s += "\n";
  if (!plan.note.empty()) s += plan.note + "\n";
  return s;
}

}  // namespace unpile
