// The compiled part of the Python package `evoball` (src/python/evoball/__init__.py re-exports
// it). Thin bindings over the C++ layers; docs/python.md describes the API.

#include <pybind11/pybind11.h>

#include "python/bindings.h"

#ifndef EVOBALL_VERSION
#define EVOBALL_VERSION "unknown"
#endif

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "evoball: evolutionary robotics backends, camera and GP engine (compiled core)";
  m.attr("__version__") = EVOBALL_VERSION;
  evoball::python::BindConfig(m);
  evoball::python::BindBackends(m);
  evoball::python::BindCamera(m);
  py::module_ gp = m.def_submodule("gp", "The strongly typed GP engine with a Python fitness");
  evoball::python::BindGp(gp);
  evoball::python::BindTasks(m);
}
