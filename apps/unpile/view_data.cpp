#include "view_data.hpp"
#include "viewer_page.hpp"

#include <io/json_fields.hpp>
#include <unpile/report/support_graph.hpp>

#include <cmath>
#include <filesystem>
#include <map>

namespace unpile::cli {
namespace {

using nlohmann::json;

json vecJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The shape type each object was given in the file ("box" for container walls).
std::vector<std::string> shapeTypes(const SceneDocument& doc) {
  std::vector<std::string> types(doc.scene.objects.size(), "box");
  for (std::size_t k = 0; k < doc.object_of_entry.size(); ++k)
    types[doc.object_of_entry[k]] = doc.json["objects"][k]["shape"]["type"].get<std::string>();
  return types;
}

// The convex parts of an object posed in the world, with their faces.
json partsJson(const SceneObject& object) {
  json parts = json::array();
  for (const ShapePart& part : object.shape.parts()) {
    const Isometry3 X_WP = object.X_WO * part.X_OP;
    json vertices = json::array(), faces = json::array();
    for (const Vec3& p : part.hull.vertices()) vertices.push_back(vecJson(X_WP * p));
    for (const Face& f : part.hull.faces()) faces.push_back(f.vertices);
    parts.push_back({{"vertices", vertices}, {"faces", faces}});
  }
  return parts;
}

// What an analysis report says of each object, checked against the scene.
struct ReportedObject {
  CostClass cls = CostClass::kDetermined;
  int cost = 0;
  std::vector<std::string> supports, supported_by;
};

struct ReadAnalysis {
  std::map<std::string, ReportedObject> objects;
  json contacts = json::array();  // {a, b, points}: regions in the internal frame
  json support = json::array();   // direct relations {supporter, supported}
};

std::string knownId(const SceneDocument& doc, const io::FieldContext& ctx, const json& value,
                    const std::string& field) {
  const std::string id = ctx.string(value, field);
  if (!doc.scene.find(id)) ctx.fail(field, "'" + id + "' is not an object of " + doc.name);
  return id;
}

std::vector<std::string> idList(const SceneDocument& doc, const io::FieldContext& ctx, const json& value,
                                const std::string& field) {
  std::vector<std::string> ids;
  const json& list = ctx.array(value, field);
  for (std::size_t k = 0; k < list.size(); ++k)
    ids.push_back(knownId(doc, ctx, list[k], field + "[" + std::to_string(k) + "]"));
  return ids;
}

ReadAnalysis readAnalysis(const SceneDocument& doc, const NamedJson& report) {
  const io::FieldContext ctx(report.name, "");
  const json& top = ctx.object(report.json, "");
  ReadAnalysis out;
  const json& objects = ctx.array(ctx.required(top, "objects"), "objects");
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const std::string field = "objects[" + std::to_string(k) + "]";
    const io::FieldContext entry = ctx.nested(field);
    ctx.object(objects[k], field);
    ReportedObject o;
    const std::string id = knownId(doc, entry, entry.required(objects[k], "id"), "id");
    o.cost = entry.integer(entry.required(objects[k], "cost"), "cost");
    o.supports = idList(doc, entry, entry.required(objects[k], "supports"), "supports");
    if (const json* determined = entry.optional(objects[k], "determined"))
      if (!entry.boolean(*determined, "determined")) o.cls = CostClass::kUndetermined;
    out.objects[id] = o;
  }
  if (const json* unstable = ctx.optional(top, "unstable"))
    for (const std::string& id : idList(doc, ctx, *unstable, "unstable")) out.objects[id].cls = CostClass::kCannotStand;
  const json& contacts = ctx.array(ctx.required(top, "contacts"), "contacts");
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const std::string field = "contacts[" + std::to_string(k) + "]";
    const io::FieldContext entry = ctx.nested(field);
    ctx.object(contacts[k], field);
    const json& points = entry.array(entry.required(contacts[k], "points"), "points");
    json region = json::array();
    for (std::size_t i = 0; i < points.size(); ++i)
      region.push_back(vecJson(doc.q_IS * entry.point(points[i], "points[" + std::to_string(i) + "]")));
    out.contacts.push_back({{"a", knownId(doc, entry, entry.required(contacts[k], "a"), "a")},
                            {"b", knownId(doc, entry, entry.required(contacts[k], "b"), "b")},
                            {"points", region}});
  }
  const json& support = ctx.array(ctx.required(top, "support"), "support");
  for (std::size_t k = 0; k < support.size(); ++k) {
    const std::string field = "support[" + std::to_string(k) + "]";
    const io::FieldContext entry = ctx.nested(field);
    ctx.object(support[k], field);
    const std::string supporter = knownId(doc, entry, entry.required(support[k], "supporter"), "supporter");
    const std::string supported = knownId(doc, entry, entry.required(support[k], "supported"), "supported");
    out.objects[supported].supported_by.push_back(supporter);
    if (entry.boolean(entry.required(support[k], "direct"), "direct"))
      out.support.push_back({{"supporter", supporter}, {"supported", supported}});
  }
  return out;
}

json readPlan(const SceneDocument& doc, const NamedJson& plan) {
  const io::FieldContext ctx(plan.name, "");
  const json& steps = ctx.array(ctx.required(ctx.object(plan.json, ""), "steps"), "steps");
  json out = json::array();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string field = "steps[" + std::to_string(k) + "]";
    const io::FieldContext entry = ctx.nested(field);
    ctx.object(steps[k], field);
    json step = {{"remove", knownId(doc, entry, entry.required(steps[k], "remove"), "remove")}};
    if (const json* hold = entry.optional(steps[k], "hold")) step["hold"] = knownId(doc, entry, *hold, "hold");
    out.push_back(step);
  }
  return out;
}

const char* className(CostClass cls) {
  switch (cls) {
    case CostClass::kStatic: return "static";
    case CostClass::kCannotStand: return "cannot_stand";
    case CostClass::kUndetermined: return "undetermined";
    case CostClass::kDetermined: break;
  }
  return "determined";
}

json legend(bool with_report) {
  json entries = json::array();
  if (!with_report) return entries;
  for (int cost = 0; cost <= 3; ++cost)
    entries.push_back({{"colour", costColour(CostClass::kDetermined, cost)},
                       {"text", cost < 3 ? "cost " + std::to_string(cost) : "cost 3+"}});
  entries.push_back({{"colour", costColour(CostClass::kCannotStand, 0)}, {"text", "cannot stand"}});
  entries.push_back({{"colour", costColour(CostClass::kUndetermined, 0)}, {"text", "undetermined"}});
  return entries;
}

}  // namespace

// Objects without a report are drawn in one neutral colour.
constexpr const char* kUnanalysedColour = "#8fa8c8";

json viewData(const SceneDocument& doc, const std::optional<NamedJson>& analysis, const std::optional<NamedJson>& plan,
              const Vec3List& cloud_points) {
  const ReadAnalysis read = analysis ? readAnalysis(doc, *analysis) : ReadAnalysis{};
  const std::vector<std::string> types = shapeTypes(doc);
  json objects = json::array();
  for (std::size_t k = 0; k < doc.scene.objects.size(); ++k) {
    const SceneObject& object = doc.scene.objects[k];
    json entry = {{"id", object.id},
                  {"shape", types[k]},
                  {"static", object.is_static},
                  {"container", object.from_container},
                  {"centre", vecJson(object.centreOfMass())},
                  {"parts", partsJson(object)},
                  {"supports", json::array()},
                  {"supported_by", json::array()},
                  {"cost", nullptr}};
    auto reported = read.objects.find(object.id);
    if (object.is_static) {
      entry["class"] = className(CostClass::kStatic);
      entry["colour"] = costColour(CostClass::kStatic, 0);
    } else if (reported != read.objects.end()) {
      entry["class"] = className(reported->second.cls);
      entry["colour"] = costColour(reported->second.cls, reported->second.cost);
      entry["cost"] = reported->second.cost;
      entry["supports"] = reported->second.supports;
    } else {
      entry["class"] = "unknown";
      entry["colour"] = kUnanalysedColour;
    }
    if (reported != read.objects.end()) entry["supported_by"] = reported->second.supported_by;
    objects.push_back(entry);
  }
  json cloud = json::array();  // to the millimetre: the page stays small, the picture the same
  for (const Vec3& p : cloud_points)
    for (int i = 0; i < 3; ++i) cloud.push_back(std::round(p[i] * 1000.0) / 1000.0);
  return {{"title", std::filesystem::path(doc.name).filename().string()},
          {"objects", objects},
          {"contacts", read.contacts},
          {"support", read.support},
          {"plan", plan ? readPlan(doc, *plan) : json::array()},
          {"cloud", cloud},
          {"legend", legend(analysis.has_value())}};
}

std::string viewerHtml(const json& data) {
  std::string text;
  for (char c : data.dump()) text += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::string page(viewerPage());
  const std::string placeholder = "/*UNPILE_DATA*/";
  page.replace(page.find(placeholder), placeholder.size(), text);
  return page;
}

}  // namespace unpile::cli
