#pragma once
/// @file Shared pieces of the pybind11 module evoball._core: the Config handle every binding
/// takes, and the Bind* functions of each file.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gp/primitives.h"
#include "gp/tree.h"
#include "python/app_adapter.h"
#include "world/backend.h"

namespace evoball::python {

namespace py = pybind11;

/// A loaded config (evoball.Config): its source and the resolved YAML text.
struct Config {
  ConfigSource source;  ///< file and overrides
  std::string text;     ///< resolved YAML (what print(config) shows)
};

/// A Python-side observation (evoball.Observation): the backend's, plus the task's reward and
/// end flags.
struct PyObservation {
  world::Observation obs;   ///< what the backend reports
  double reward = 0.0;      ///< fitness gained in the last step
  double fitness = 0.0;     ///< the trial's fitness so far
  bool terminated = false;  ///< the trial ended by the task
  bool truncated = false;   ///< the trial ran out of time
};

/// A finalised GP language (evoball.gp.Language), shared read-only.
struct PyLanguage {
  std::shared_ptr<const gp::PrimitiveSet> set;  ///< the primitive set
};

/// A GP individual with its language (evoball.gp.Individual), so it prints as an S-expression.
struct PyIndividual {
  gp::Individual individual;                         ///< trees and fitness
  std::shared_ptr<const gp::PrimitiveSet> language;  ///< its language
};

/// Config, load_config, errors, trial_seed.
void BindConfig(py::module_& m);
/// TrialStart, Observation, Backend, VectorBackend.
void BindBackends(py::module_& m);
/// Camera.
void BindCamera(py::module_& m);
/// Controller, Experiment.
void BindTasks(py::module_& m);
/// The gp submodule: Language, Individual, Evolution.
void BindGp(py::module_& gp);

/// A read-only numpy view of data (owned by base) with the given shape.
template <class T>
py::array ReadOnlyView(T* data, std::vector<py::ssize_t> shape, py::handle base) {
  py::array_t<T> a(shape, data, base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace evoball::python
