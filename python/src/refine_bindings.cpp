// refine: inter-penetrations resolved by translations (unpile refine), with the
// CLI's options as keyword arguments and its output.
#include "bindings.hpp"
#include "json_convert.hpp"

#include <unpile/refine/refine.hpp>
#include <unpile/report/reports.hpp>

#include <pybind11/stl.h>

#include <map>

namespace py = pybind11;

namespace unpile::python {
namespace {

struct RefinementResult {
  std::shared_ptr<const SceneDocument> doc;  // the scene it started from
  RefineResult result;
  nlohmann::json refined;  // the CLI's output: the refined scene with "refinement"
};

void bindRefineResult(py::module_& m) {
  py::class_<RefinementResult>(m, "Refinement", "Inter-penetrations resolved by translations (unpile refine).")
      .def_property_readonly("scene", [](const RefinementResult& r) {
        return PyScene(parseScene(r.refined, r.doc->name));
      }, "the refined scene, with its \"refinement\" record")
      .def_property_readonly("success", [](const RefinementResult& r) { return r.result.success; })
      .def_property_readonly("method", [](const RefinementResult& r) { return toString(r.result.method); },
                             "the search that answered")
      .def_property_readonly("nodes", [](const RefinementResult& r) { return r.result.nodes; })
      .def_property_readonly("seconds", [](const RefinementResult& r) { return r.result.seconds; })
      .def_property_readonly("total_translation", [](const RefinementResult& r) { return r.result.total_translation; })
      .def_property_readonly("initial_overlaps", [](const RefinementResult& r) { return r.result.initial_overlaps; })
      .def_property_readonly("remaining_overlaps",
                             [](const RefinementResult& r) { return r.result.remaining_overlaps; })
      .def_property_readonly("translations", [](const RefinementResult& r) {
        std::map<std::string, std::vector<double>> moved;
        for (int i : r.doc->scene.movableObjects())
          moved[r.doc->scene.objects[i].id] = fileFrameList(*r.doc, r.result.translations[i]);
        return moved;
      }, "id -> translation [x, y, z] (m) of every movable object")
      .def("to_json", [](const RefinementResult& r) { return toPython(r.refined); },
           "What `unpile refine` writes: the refined scene with a \"refinement\" record.")
      .def("summary", [](const RefinementResult& r) { return refineSummary(*r.doc, r.result); });
}

}  // namespace

void bindRefine(py::module_& m) {
  bindRefineResult(m);

  const RefineOptions d;
  m.def("refine", [](const PyScene& scene, const std::string& method, bool settle, int max_nodes, int max_depth,
                     int max_iterations) {
    RefineOptions options;
    try {
      options.method = refineMethodFromString(method);
    } catch (const std::invalid_argument&) {
      requireOneOf("refine", "method", method, {"auto", "slp", "astar", "dls"});
    }
    if (max_nodes <= 0) badOption("refine", "max_nodes", "must be positive");
    if (max_depth <= 0) badOption("refine", "max_depth", "must be positive");
    if (max_iterations <= 0) badOption("refine", "max_iterations", "must be positive");
    options.settle = settle;
    options.max_nodes = max_nodes;
    options.max_depth = max_depth;
    options.max_iterations = max_iterations;
    RefinementResult r{scene.shared(), {}, {}};
    py::gil_scoped_release released;
    r.result = refine(r.doc->scene, options);
    r.refined = sceneJson(*r.doc, applyTranslations(r.doc->scene, r.result.translations));
    r.refined["refinement"] = refinementJson(r.result);
    return r;
  }, py::arg("scene"), py::arg("method") = "auto", py::arg("settle") = true, py::arg("max_nodes") = d.max_nodes,
     py::arg("max_depth") = d.max_depth, py::arg("max_iterations") = d.max_iterations,
     "Resolve inter-penetrations by the smallest translations, then (settle) lower floating objects onto their "
     "supports (unpile refine).");
}

}  // namespace unpile::python
