// The extension module unpile._unpile; the package unpile re-exports it.
#include "bindings.hpp"

#include <unpile/core/error.hpp>
#include <unpile/statics/equilibrium.hpp>

namespace py = pybind11;

PYBIND11_MODULE(_unpile, m) {
  m.doc() = "unpile: which object a robot can take out of a pile without moving the others";
  m.attr("__version__") = UNPILE_VERSION;
  // analyze and plan solve thousands of small LPs; the CLI tunes the allocator the same way.
  unpile::retainLpWorkspace();
  // Bad input names file, object and field, as on the CLI's stderr.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const unpile::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  unpile::python::bindScene(m);
  unpile::python::bindAnalysis(m);
  unpile::python::bindRefine(m);
  unpile::python::bindSimulation(m);
  unpile::python::bindScan(m);
}
