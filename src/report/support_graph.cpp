#include <unpile/report/support_graph.hpp>

#include <algorithm>
#include <set>
#include <sstream>

namespace unpile {
namespace {

// The inside of a DOT string literal: quotes and backslashes escaped, line breaks as spaces.
std::string escaped(const std::string& s) {
  std::string e;
  for (char c : s) {
    if (c == '"' || c == '\\') e += '\\';
    e += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return e;
}

std::string quoted(const std::string& s) {
  std::string q(1, '"');  // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "\"" + s
  q += escaped(s);
  q += '"';
  return q;
}

const ObjectDecision* decisionOf(const SceneAnalysis& a, int object) {
  for (const ObjectDecision& o : a.decision.objects)
    if (o.object == object) return &o;
  return nullptr;
}

}  // namespace

std::string costColour(CostClass cls, int cost) {
  switch (cls) {
    case CostClass::kStatic: return "#d0d0d0";
    case CostClass::kCannotStand: return "#9467bd";
    case CostClass::kUndetermined: return "#8c8c8c";
    case CostClass::kDetermined: break;
  }
  static const char* const kByCost[] = {"#2ca02c", "#ffd92f", "#fd8d3c", "#d62728"};
  return kByCost[std::clamp(cost, 0, 3)];
}

CostClass costClass(const Scene& scene, const SceneAnalysis& a, int object) {
  if (scene.objects[object].is_static) return CostClass::kStatic;
  const std::vector<int>& unstable = a.support.unstable;
  if (std::find(unstable.begin(), unstable.end(), object) != unstable.end()) return CostClass::kCannotStand;
  const ObjectDecision* o = decisionOf(a, object);
  return o && o->determined ? CostClass::kDetermined : CostClass::kUndetermined;
}

std::string supportGraphDot(const Scene& scene, const SceneAnalysis& a) {
  std::ostringstream out;
  out << "digraph support {\n"
      << "  // SUPP solid (supporter -> supported, direct), ACT dashed (actor -> reactor)\n"
      << "  rankdir=BT;\n"
      << "  node [style=filled, fontname=\"Helvetica\"];\n";
  std::set<int> related;  // static objects that support or are pressed on: the rest (a ceiling) are left out
  for (const SupportRelation& s : a.support.support) related.insert(s.supporter);
  for (const Act& r : a.support.act) related.insert(r.reactor);
  for (int k = 0; k < static_cast<int>(scene.objects.size()); ++k) {
    const CostClass cls = costClass(scene, a, k);
    if (cls == CostClass::kStatic && !related.count(k)) continue;
    const ObjectDecision* o = decisionOf(a, k);
    std::string label = escaped(scene.objects[k].id);  // then DOT's \n line breaks
    if (cls == CostClass::kDetermined && o) label += "\\ncost " + std::to_string(o->cost);
    if (cls == CostClass::kCannotStand) label += "\\ncannot stand";
    if (cls == CostClass::kUndetermined) label += "\\nundetermined";
    out << "  " << quoted(scene.objects[k].id) << " [label=\"" << label << "\""
        << ", shape=" << (cls == CostClass::kStatic ? "box" : "ellipse") << ", fillcolor=\"" << costColour(cls, o ? o->cost : 0) << "\""
        << (cls == CostClass::kCannotStand || cls == CostClass::kUndetermined ? ", peripheries=2" : "") << "];\n";
  }
  for (const SupportRelation& s : a.support.support)
    if (s.direct) out << "  " << quoted(s.supporter_id) << " -> " << quoted(s.supported_id) << " [style=solid];\n";
  for (const Act& r : a.support.act)
    out << "  " << quoted(r.actor_id) << " -> " << quoted(r.reactor_id)
        << " [style=dashed, color=\"#1f77b4\", constraint=false];\n";
  out << "}\n";
  return out.str();
}

}  // namespace unpile
