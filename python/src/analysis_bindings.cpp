// analyze and plan: the CLI commands of the same names, with their options as
// keyword arguments and their JSON reports (unpile::report).
#include "json_convert.hpp"
#include "bindings.hpp"

#include <unpile/decision/decision.hpp>
#include <unpile/report/reports.hpp>
#include <unpile/simulation/verify.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace unpile::python {
namespace {

using DocPtr = std::shared_ptr<const SceneDocument>;

// The options of the CLI's addAnalysisOptions, checked the same way.
struct AnalysisArgs {
  std::string analysis, friction_model, failure_scope;
  double contact_tolerance = 0.0, vertical_tolerance_deg = 0.0;
  int friction_edges = 0, threads = 0;

  AnalysisOptions resolve(const std::string& command) const {
    requireOneOf(command, "analysis", analysis, {"cascade", "local"});
    requireOneOf(command, "friction_model", friction_model, {"auto", "thesis", "side"});
    requireOneOf(command, "failure_scope", failure_scope, {"nearest", "component"});
    if (!(contact_tolerance > 0.0)) badOption(command, "contact_tolerance", "must be positive");
    if (!(vertical_tolerance_deg >= 0.0 && vertical_tolerance_deg <= 45.0))
      badOption(command, "vertical_tolerance_deg", "must be between 0 and 45");
    if (friction_edges < 3 || friction_edges > 64) badOption(command, "friction_edges", "must be between 3 and 64");
    if (threads < 0) badOption(command, "threads", "must not be negative");
    AnalysisOptions o;
    o.contacts.tolerance = contact_tolerance;
    o.support.analysis = analysis == "local" ? SupportAnalysis::kLocal : SupportAnalysis::kCascade;
    o.support.statics.vertical_plane_tolerance_deg = vertical_tolerance_deg;
    o.support.statics.friction_cone_edges = friction_edges;
    o.support.statics.side_friction = friction_model == "side";
    o.support.side_friction_when_needed = friction_model == "auto";
    o.support.statics.failure_scope = failure_scope == "nearest" ? StaticsOptions::FailureScope::kNearest
                                                                 : StaticsOptions::FailureScope::kComponent;
    o.support.threads = threads;
    return o;
  }
};

// Keyword arguments with the CLI's (the library's) defaults.
auto analysisArgs() {
  const AnalysisOptions d;
  return std::make_tuple(py::arg("analysis") = "cascade", py::arg("friction_model") = "auto",
                         py::arg("failure_scope") = "nearest", py::arg("contact_tolerance") = d.contacts.tolerance,
                         py::arg("vertical_tolerance_deg") = d.support.statics.vertical_plane_tolerance_deg,
                         py::arg("friction_edges") = d.support.statics.friction_cone_edges,
                         py::arg("threads") = d.support.threads);
}

struct ObjectResult {
  std::string id;
  int cost = 0;
  std::vector<std::string> supports;  // movable objects that lose rest without this one
  bool safe = false, determined = true;
  std::optional<std::vector<std::string>> verified_moved;
};

struct ContactResult {
  std::string a, b, type;
  py::array_t<double> points;  // k x 3, file frame
  std::vector<double> normal;  // from b towards a
  double gap = 0.0;
};

struct SupportResult {
  std::string supporter, supported;
  bool direct = false;
};

struct AnalysisResult {
  DocPtr doc;
  SceneAnalysis analysis;

  const Scene& scene() const { return doc->scene; }
  ObjectResult object(const ObjectDecision& o) const {
    return {o.id, o.cost, o.supports_ids, o.safe(), o.determined, o.verified_moved_ids};
  }
};

ContactResult contactResult(const SceneDocument& doc, const Contact& c) {
  py::array_t<double> points({static_cast<py::ssize_t>(c.points.size()), py::ssize_t{3}});
  auto p = points.mutable_unchecked<2>();
  for (size_t k = 0; k < c.points.size(); ++k) {
    const Vec3 f = toFileFrame(doc, c.points[k]);
    for (int j = 0; j < 3; ++j) p(k, j) = f[j];
  }
  return {doc.scene.objects[c.a].id, doc.scene.objects[c.b].id, toString(c.type), points, fileFrameList(doc, c.normal),
          c.gap};
}

struct PlanStepResult {
  std::string remove;
  int cost = 0;
  std::optional<std::string> hold;  // a second arm holds this one during the step
  std::vector<std::string> moved;   // expected to move (the last step of a plan that stops)
};

struct PlanResult {
  DocPtr doc;
  Plan plan;
};

void bindAnalysisResult(py::module_& m) {
  py::class_<ObjectResult>(m, "ObjectResult", "What removing one movable object would do.")
      .def_readonly("id", &ObjectResult::id)
      .def_readonly("cost", &ObjectResult::cost, "len(supports)")
      .def_readonly("supports", &ObjectResult::supports, "ids of the movable objects that lose rest without it")
      .def_readonly("safe", &ObjectResult::safe)
      .def_readonly("determined", &ObjectResult::determined, "False: the pile cannot stand as given around it")
      .def_readonly("verified_moved", &ObjectResult::verified_moved, "ids that moved in the simulated removal")
      .def("__repr__", [](const ObjectResult& o) {
        return "<unpile.ObjectResult '" + o.id + "' cost " + std::to_string(o.cost) + (o.safe ? " safe>" : ">");
      });
  py::class_<ContactResult>(m, "Contact")
      .def_readonly("a", &ContactResult::a)
      .def_readonly("b", &ContactResult::b)
      .def_readonly("type", &ContactResult::type, "face-face, edge-face, vertex-face or edge-edge")
      .def_readonly("points", &ContactResult::points, "vertices of the contact region, k x 3")
      .def_readonly("normal", &ContactResult::normal, "unit normal from b towards a")
      .def_readonly("gap", &ContactResult::gap, "m; < 0: inter-penetrating");
  py::class_<SupportResult>(m, "Support")
      .def_readonly("supporter", &SupportResult::supporter)
      .def_readonly("supported", &SupportResult::supported)
      .def_readonly("direct", &SupportResult::direct);

  py::class_<AnalysisResult>(m, "Analysis", "The support analysis of a scene (unpile analyze).")
      .def_property_readonly("equilibrium", [](const AnalysisResult& a) { return a.analysis.support.equilibrium; })
      .def_property_readonly("friction_model", [](const AnalysisResult& a) {
        return frictionModelName(a.analysis.support);
      })
      .def_property_readonly(
          "friction_scale", [](const AnalysisResult& a) { return a.analysis.support.friction_scale; },
          "the factor on every friction coefficient of the model that answered")
      .def_property_readonly("unstable", [](const AnalysisResult& a) {
        return a.analysis.support.unstable_ids;
      })
      .def_property_readonly("undetermined", [](const AnalysisResult& a) {
        return a.analysis.support.undetermined_ids;
      })
      .def_property_readonly(
          "marginal", [](const AnalysisResult& a) { return a.analysis.support.marginal_ids; },
          "the objects held only by the contact band or the friction scale")
      .def_property_readonly("safest", [](const AnalysisResult& a) {
        return a.analysis.decision.safest_ids;
      }, "ids of the determined movable objects of least cost")
      .def_property_readonly("objects", [](const AnalysisResult& a) {
        std::vector<ObjectResult> objects;
        for (const ObjectDecision& o : a.analysis.decision.objects) objects.push_back(a.object(o));
        return objects;
      }, "one per movable object, in scene order")
      .def("object", [](const AnalysisResult& a, const std::string& id) {
        const int i = indexOf(a.scene(), id);
        for (const ObjectDecision& o : a.analysis.decision.objects)
          if (o.object == i) return a.object(o);
        throw py::key_error("'" + id + "' is static: it is never removed");
      }, py::arg("id"))
      .def_property_readonly("contacts", [](const AnalysisResult& a) {
        std::vector<ContactResult> contacts;
        for (const Contact& c : a.analysis.contacts) contacts.push_back(contactResult(*a.doc, c));
        return contacts;
      })
      .def_property_readonly("act", [](const AnalysisResult& a) {
        std::vector<std::pair<std::string, std::string>> act;
        for (const Act& r : a.analysis.support.act)
          act.emplace_back(a.scene().objects[r.actor].id, a.scene().objects[r.reactor].id);
        return act;
      }, "(actor, reactor) pairs")
      .def_property_readonly("support", [](const AnalysisResult& a) {
        std::vector<SupportResult> support;
        for (const SupportRelation& s : a.analysis.support.support)
          support.push_back({a.scene().objects[s.supporter].id, a.scene().objects[s.supported].id, s.direct});
        return support;
      })
      .def("to_json", [](const AnalysisResult& a) { return toPython(analysisJson(*a.doc, a.analysis)); },
           "The report `unpile analyze` writes, as a dict.")
      .def("table", [](const AnalysisResult& a) { return costTable(a.analysis); },
           "The objects grouped by cost (unpile analyze --format table).")
      .def("__repr__", [](const AnalysisResult& a) {
        std::string safest;
        for (const std::string& id : a.analysis.decision.safest_ids) safest += " " + id;
        return "<unpile.Analysis safest:" + (safest.empty() ? " none" : safest) + ">";
      });
}

void bindPlanResult(py::module_& m) {
  py::class_<PlanStepResult>(m, "PlanStep")
      .def_readonly("remove", &PlanStepResult::remove)
      .def_readonly("cost", &PlanStepResult::cost)
      .def_readonly("hold", &PlanStepResult::hold, "id a second arm holds during the step, or None")
      .def_readonly("moved", &PlanStepResult::moved)
      .def("__repr__", [](const PlanStepResult& s) {
        return "<unpile.PlanStep remove '" + s.remove + "' cost " + std::to_string(s.cost) + ">";
      });
  py::class_<PlanResult>(m, "Plan", "An unloading sequence (unpile plan).")
      .def_property_readonly("steps", [](const PlanResult& p) {
        std::vector<PlanStepResult> steps;
        for (const PlanStep& s : p.plan.steps) steps.push_back({s.id, s.cost, s.hold_id, s.moved_ids});
        return steps;
      })
      .def_property_readonly("complete", [](const PlanResult& p) { return p.plan.complete; })
      .def_property_readonly("outcome", [](const PlanResult& p) { return toString(p.plan.outcome); },
                             "complete, no_safe_removal or cannot_stand")
      .def_property_readonly("note", [](const PlanResult& p) { return p.plan.note; })
      .def("__len__", [](const PlanResult& p) { return p.plan.steps.size(); })
      .def("to_json", [](const PlanResult& p) { return toPython(planJson(p.plan)); },
           "The report `unpile plan` writes, as a dict.");
}

}  // namespace

void bindAnalysis(py::module_& m) {
  bindAnalysisResult(m);
  bindPlanResult(m);

  std::apply([&](const auto&... options) {
    m.def("analyze", [](const PyScene& scene, const std::string& analysis, const std::string& friction_model,
                        const std::string& failure_scope, double contact_tolerance, double vertical_tolerance_deg,
                        int friction_edges, int threads, int verify) {
      const AnalysisOptions options = AnalysisArgs{analysis, friction_model, failure_scope, contact_tolerance,
                                                   vertical_tolerance_deg, friction_edges, threads}
                                          .resolve("analyze");
      if (verify < 0) badOption("analyze", "verify", "must not be negative");
      AnalysisResult result{scene.shared(), {}};
      py::gil_scoped_release released;
      result.analysis = analyzeScene(result.doc->scene, options);
      if (verify > 0) {
        VerifyOptions v;
        v.candidates = verify;
        v.oracle.threads = threads;
        verifyRemovals(result.doc->scene, result.analysis, v);
      }
      return result;
    }, py::arg("scene"), options..., py::arg("verify") = 0,
       "Contacts, ACT and SUPP relations, the cost of removing each object, the safest objects "
       "(unpile analyze). verify=K also simulates the K best candidates' removals.");

    m.def("plan", [](const PyScene& scene, const std::string& analysis, const std::string& friction_model,
                     const std::string& failure_scope, double contact_tolerance, double vertical_tolerance_deg,
                     int friction_edges, int threads) {
      const AnalysisOptions options = AnalysisArgs{analysis, friction_model, failure_scope, contact_tolerance,
                                                   vertical_tolerance_deg, friction_edges, threads}
                                          .resolve("plan");
      PlanResult result{scene.shared(), {}};
      py::gil_scoped_release released;
      result.plan = planUnloading(result.doc->scene, options);
      return result;
    }, py::arg("scene"), options...,
       "A whole unloading sequence: remove the safest object, analyse again, repeat (unpile plan).");
  }, analysisArgs());
}

}  // namespace unpile::python
