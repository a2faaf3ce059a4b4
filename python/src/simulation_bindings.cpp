// generate and oracle: physics-settled piles and removal ground truth (Bullet),
// as the CLI commands of the same names.
#include "json_convert.hpp"
#include "bindings.hpp"

#include <unpile/simulation/generate.hpp>
#include <unpile/simulation/oracle.hpp>

#include <pybind11/stl.h>

namespace py = pybind11;

namespace unpile::python {
namespace {

// None: keep the default; a number: exactly that; (min, max): drawn uniformly.
void setInterval(Interval& target, py::handle value, const char* option) {
  if (value.is_none()) return;
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    target.min = target.max = value.cast<double>();
    return;
  }
  try {
    const auto bounds = value.cast<std::vector<double>>();
    if (bounds.size() == 2) {
      target = {bounds[0], bounds[1]};
      return;
    }
  } catch (const py::cast_error&) {
  }
  badOption("generate", option, "expected a number or (min, max)");
}

struct RemovalResult {
  std::string removed;
  std::vector<std::string> moved;
  double max_translation = 0.0, max_rotation_deg = 0.0;
};

struct OracleReport {
  std::shared_ptr<const SceneDocument> doc;
  OracleResult result;
  OracleOptions options;
};

}  // namespace

void bindSimulation(py::module_& m) {
  const GenerateOptions g;
  m.def("generate", [](const std::string& kind, int objects, std::uint64_t seed, const std::string& container,
                       bool upright, py::handle box_side, py::handle cylinder_radius, py::handle cylinder_height,
                       py::handle barrel_radius, py::handle barrel_bulge, py::handle barrel_height, py::handle mass,
                       py::handle friction, int segments, double base_friction, double settle_time) {
    GenerateOptions o;
    o.objects = objects;
    o.seed = seed;
    o.upright = upright;
    o.segments = segments;
    o.base_friction = base_friction;
    o.settle_time = settle_time;
    setInterval(o.box_side, box_side, "box_side");
    setInterval(o.cylinder_radius, cylinder_radius, "cylinder_radius");
    setInterval(o.cylinder_height, cylinder_height, "cylinder_height");
    setInterval(o.barrel_radius, barrel_radius, "barrel_radius");
    setInterval(o.barrel_bulge, barrel_bulge, "barrel_bulge");
    setInterval(o.barrel_height, barrel_height, "barrel_height");
    setInterval(o.mass, mass, "mass");
    setInterval(o.friction, friction, "friction");
    try {
      o.kind = pileKindFromString(kind);
      o.base = pileBaseFromString(container);
      validate(o);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("unpile.generate: ") + e.what());
    }
    GeneratedPile pile;
    {
      py::gil_scoped_release released;
      pile = generatePile(o);
    }
    return PyScene(parseScene(pile.json, "generate"));
  }, py::arg("kind") = "box", py::arg("objects") = g.objects, py::arg("seed") = g.seed,
     py::arg("container") = "iso20", py::arg("upright") = g.upright, py::arg("box_side") = py::none(),
     py::arg("cylinder_radius") = py::none(), py::arg("cylinder_height") = py::none(),
     py::arg("barrel_radius") = py::none(), py::arg("barrel_bulge") = py::none(),
     py::arg("barrel_height") = py::none(), py::arg("mass") = py::none(), py::arg("friction") = py::none(),
     py::arg("segments") = g.segments, py::arg("base_friction") = g.base_friction,
     py::arg("settle_time") = g.settle_time,
     "A random pile settled by physics (unpile generate): kind box, cylinder, barrel or mix; container iso20, "
     "floor or pallet. Dimension, mass and friction ranges are a number or (min, max). Same seed, same scene; "
     "its \"generation\" record says whether it settled.");

  py::class_<RemovalResult>(m, "Removal", "What moved when one object was taken out, in simulation.")
      .def_readonly("removed", &RemovalResult::removed)
      .def_readonly("moved", &RemovalResult::moved)
      .def_readonly("max_translation", &RemovalResult::max_translation, "m, against the control run")
      .def_readonly("max_rotation_deg", &RemovalResult::max_rotation_deg)
      .def("__repr__", [](const RemovalResult& r) {
        return "<unpile.Removal '" + r.removed + "' moved " + std::to_string(r.moved.size()) + ">";
      });
  py::class_<OracleReport>(m, "Oracle", "Removal ground truth by simulation (unpile oracle).")
      .def_property_readonly("removals", [](const OracleReport& r) {
        std::vector<RemovalResult> removals;
        for (const RemovalOutcome& o : r.result.removals)
          removals.push_back({o.removed_id, o.moved_ids, o.max_translation,
                              o.max_rotation_deg});
        return removals;
      })
      .def_property_readonly("control_moved", [](const OracleReport& r) {
        return r.result.control_moved_ids;
      }, "objects that moved with nothing removed (a pile not at rest)")
      .def("to_json", [](const OracleReport& r) { return toPython(oracleJson(r.doc->scene, r.result, r.options)); },
           "The report `unpile oracle` writes, as a dict.");

  const OracleOptions d;
  m.def("oracle", [](const PyScene& scene, double duration, double translation_threshold,
                     double rotation_threshold_deg, int runs, double perturbation, double sample_interval,
                     bool full_duration, double time_step, int solver_iterations, const std::string& contact_normal,
                     std::optional<std::vector<std::string>> removals, int threads) {
    OracleOptions o;
    auto positive = [](const char* option, double v) {
      if (!(v > 0.0)) badOption("oracle", option, "must be positive");
      return v;
    };
    o.duration = positive("duration", duration);
    o.translation_threshold = positive("translation_threshold", translation_threshold);
    o.rotation_threshold_deg = positive("rotation_threshold_deg", rotation_threshold_deg);
    o.sample_interval = positive("sample_interval", sample_interval);
    if (runs < 1 || runs > 99) badOption("oracle", "runs", "must be between 1 and 99");
    if (!(perturbation >= 0.0 && perturbation <= 0.01)) badOption("oracle", "perturbation", "must be in [0, 0.01]");
    if (!(time_step >= 1e-5 && time_step <= 0.1)) badOption("oracle", "time_step", "must be in [1e-5, 0.1]");
    if (solver_iterations <= 0) badOption("oracle", "solver_iterations", "must be positive");
    if (threads < 0) badOption("oracle", "threads", "must not be negative");
    o.runs = runs;
    o.perturbation = perturbation;
    o.early_exit = !full_duration;
    o.physics.time_step = time_step;
    o.physics.solver_iterations = solver_iterations;
    o.threads = threads;
    try {
      o.physics.contact_normal = contactNormalFromString(contact_normal);
    } catch (const std::invalid_argument& e) {
      badOption("oracle", "contact_normal", e.what());
    }
    const Scene& s = scene.doc().scene;
    for (const std::string& id : removals.value_or(std::vector<std::string>{})) {
      const int i = indexOf(s, id);
      if (s.objects[i].is_static) badOption("oracle", "removals", "'" + id + "' is static: it is never removed");
      o.removals.push_back(i);
    }
    OracleReport report{scene.shared(), {}, o};
    py::gil_scoped_release released;
    report.result = runOracle(report.doc->scene, o);
    return report;
  }, py::arg("scene"), py::arg("duration") = d.duration, py::arg("translation_threshold") = d.translation_threshold,
     py::arg("rotation_threshold_deg") = d.rotation_threshold_deg, py::arg("runs") = d.runs,
     py::arg("perturbation") = d.perturbation, py::arg("sample_interval") = d.sample_interval,
     py::arg("full_duration") = false, py::arg("time_step") = d.physics.time_step,
     py::arg("solver_iterations") = d.physics.solver_iterations, py::arg("contact_normal") = "sat",
     py::arg("removals") = py::none(), py::arg("threads") = d.threads,
     "Simulate the removal of every movable object (or of the ids in `removals`) and list what moved "
     "(unpile oracle).");
}

}  // namespace unpile::python
