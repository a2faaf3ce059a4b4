#include <unpile/report/reports.hpp>

#include <cstdio>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace unpile {
namespace {

nlohmann::json vecJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json idsJson(const Scene& scene, const std::vector<int>& objects) {
  nlohmann::json ids = nlohmann::json::array();
  for (int i : objects) ids.push_back(scene.objects[i].id);
  return ids;
}

std::string idList(const Scene& scene, const std::vector<int>& objects) {
  std::string s;
  for (int i : objects) s += (s.empty() ? "" : " ") + scene.objects[i].id;
  return s.empty() ? "-" : s;
}

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// Which model answered, and what cannot stand as given (tables and summaries).
std::string standingNotes(const Scene& scene, const SceneAnalysis& a) {
  std::string s;
  if (a.support.side_friction_automatic)
    s += "friction across vertical contacts allowed: the pile cannot stand as given without it\n";
  if (!a.support.equilibrium) {
    s += "pile cannot be at rest as given: " + idList(scene, a.support.unstable) + "\n";
    s += "undetermined (not at rest, or touching what is not): " + idList(scene, a.support.undetermined) + "\n";
  }
  return s;
}

// Why an object's removal answer is not evidence (SupportReport::undetermined).
std::string undeterminedReason(const Scene& scene, const SceneAnalysis& a, int object) {
  const std::vector<int>& unstable = a.support.unstable;
  auto isUnstable = [&](int i) { return std::binary_search(unstable.begin(), unstable.end(), i); };
  std::set<int> touched;
  bool touches_anything = false;
  for (const Contact& c : a.contacts) {
    touches_anything = touches_anything || c.a == object || c.b == object;
    if (c.a == object && isUnstable(c.b)) touched.insert(c.b);
    if (c.b == object && isUnstable(c.a)) touched.insert(c.a);
  }
  if (isUnstable(object))
    return touches_anything ? "cannot stand as given" : "cannot stand as given: touches nothing (floating)";
  return "touches " + idList(scene, {touched.begin(), touched.end()}) + ", which cannot stand as given";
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
          {"remaining_depth", r.remaining_depth}};
  if (r.settle_lps > 0) out["settle_lps"] = r.settle_lps;
  return out;
}

nlohmann::json analysisJson(const SceneDocument& doc, const SceneAnalysis& a) {
  const Scene& scene = doc.scene;
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : a.contacts) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& p : c.points) points.push_back(vecJson(toFileFrame(doc, p)));
    contacts.push_back({{"a", scene.objects[c.a].id},
                        {"b", scene.objects[c.b].id},
                        {"type", toString(c.type)},
                        {"points", points},
                        {"normal", vecJson(toFileFrame(doc, c.normal))},
                        {"gap", c.gap}});
  }
  nlohmann::json act = nlohmann::json::array();
  for (const Act& r : a.support.act)
    act.push_back({{"actor", scene.objects[r.actor].id}, {"reactor", scene.objects[r.reactor].id}});
  nlohmann::json support = nlohmann::json::array();
  for (const SupportRelation& s : a.support.support)
    support.push_back({{"supporter", scene.objects[s.supporter].id},
                       {"supported", scene.objects[s.supported].id},
                       {"direct", s.direct}});
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectDecision& o : a.decision.objects) {
    nlohmann::json object = {{"id", scene.objects[o.object].id},
                             {"supports", idsJson(scene, o.supports)},
                             {"cost", o.cost},
                             {"safe", o.safe()},
                             {"determined", o.determined}};
    if (!o.determined) object["undetermined_because"] = undeterminedReason(scene, a, o.object);
    if (o.verified_moved) object["verified_moved"] = idsJson(scene, *o.verified_moved);
    objects.push_back(object);
  }
  return {{"equilibrium", a.support.equilibrium},
          {"friction_model", a.support.side_friction ? "side_friction" : "thesis"},
          {"friction_model_automatic", a.support.side_friction_automatic},
          {"unstable", idsJson(scene, a.support.unstable)},
          {"undetermined", idsJson(scene, a.support.undetermined)},
          {"contacts", contacts},
          {"act", act},
          {"support", support},
          {"objects", objects},
          {"safest", idsJson(scene, a.decision.safest)}};
}

nlohmann::json planJson(const SceneDocument& doc, const Plan& plan) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PlanStep& s : plan.steps) {
    nlohmann::json step = {{"remove", doc.scene.objects[s.object].id}, {"cost", s.cost}};
    if (s.hold) step["hold"] = doc.scene.objects[*s.hold].id;
    if (!s.moved.empty()) step["moved"] = idsJson(doc.scene, s.moved);
    steps.push_back(step);
  }
  nlohmann::json out = {{"steps", steps}, {"complete", plan.complete}, {"outcome", toString(plan.outcome)}};
  if (!plan.note.empty()) out["note"] = plan.note;
  return out;
}

std::string costTable(const SceneDocument& doc, const SceneAnalysis& a) {
  std::map<int, std::vector<int>> by_cost;
  for (const ObjectDecision& o : a.decision.objects)
    if (o.determined) by_cost[o.cost].push_back(o.object);
  std::ostringstream out;
  out << "cost  objects\n";
  for (const auto& [cost, objects] : by_cost) out << format("%4d  ", cost) << idList(doc.scene, objects) << "\n";
  out << standingNotes(doc.scene, a);
  for (const ObjectDecision& o : a.decision.objects)
    if (o.verified_moved)
      out << "removal of " << doc.scene.objects[o.object].id << " simulated: "
          << (o.verified_moved->empty() ? "nothing moved" : "moved " + idList(doc.scene, *o.verified_moved)) << "\n";
  return out.str();
}

std::string planTable(const SceneDocument& doc, const Plan& plan) {
  const Scene& scene = doc.scene;
  int width = 6;  // "remove"
  for (const PlanStep& s : plan.steps) width = std::max(width, static_cast<int>(scene.objects[s.object].id.size()));
  std::ostringstream out;
  out << format("step  %-*s  cost  %-*s  moves\n", width, "remove", width, "hold");
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& s = plan.steps[k];
    const std::string held = s.hold ? scene.objects[*s.hold].id : "-";
    out << format("%4d  %-*s  %4d  %-*s  ", static_cast<int>(k + 1), width, scene.objects[s.object].id.c_str(), s.cost,
                  width, held.c_str())
        << idList(scene, s.moved) << "\n";
  }
  out << "outcome: " << toString(plan.outcome);
  if (plan.complete) out << format(", all %d movable objects removed", scene.movableCount());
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
  return s;
}

std::string runSummary(const SceneDocument& doc, const RefineResult& refined, const Scene& consistent,
                       const SceneAnalysis& a, const Plan& plan) {
  std::string s = refineSummary(doc, refined);
  std::map<ContactType, int> types;
  for (const Contact& c : a.contacts) ++types[c.type];
  s += format("contacts: %d (face-face %d, edge-face %d, vertex-face %d, edge-edge %d), %d ACT, %d SUPP\n",
              static_cast<int>(a.contacts.size()), types[ContactType::kFaceFace], types[ContactType::kEdgeFace],
              types[ContactType::kVertexFace], types[ContactType::kEdgeEdge], static_cast<int>(a.support.act.size()),
              static_cast<int>(a.support.support.size()));
  s += standingNotes(consistent, a);
  s += "safest to remove first: " +
       (a.decision.safest.empty() ? std::string("none can be shown safe") : idList(consistent, a.decision.safest)) +
       "\n";
  s += format("unloading plan (%d steps%s):", static_cast<int>(plan.steps.size()), plan.complete ? "" : ", incomplete");
  for (const PlanStep& step : plan.steps) {
    s += " " + consistent.objects[step.object].id;
    if (step.hold) s += "(hold " + consistent.objects[*step.hold].id + ")";
  }
  s += "\n";
  if (!plan.note.empty()) s += plan.note + "\n";
  return s;
}

}  // namespace unpile
