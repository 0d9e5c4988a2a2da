// evoball.Config, load_config, trial_seed and the exception translation: InputError becomes
// evoball.InputError (a ValueError with file, line, key, message); RenderUnavailable becomes
// evoball.RenderUnavailable (a RuntimeError); any other C++ exception a RuntimeError.

#include <string>
#include <vector>

#include "core/error.h"
#include "python/bindings.h"
#include "render/factory.h"
#include "tasks/trial.h"

namespace evoball::python {
namespace {

PyObject* g_input_error = nullptr;

void RaiseInputError(const InputError& e) {
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object error = type(e.what());
  error.attr("file") = e.file();
  error.attr("line") = e.line();
  error.attr("key") = e.key();
  error.attr("message") = e.message();
  PyErr_SetObject(g_input_error, error.ptr());
}

// "key=value" for one overrides entry; values other than strings are written as JSON (YAML).
std::string Assignment(const py::handle& key, const py::handle& value) {
  std::string text;
  if (py::isinstance<py::str>(value))
    text = value.cast<std::string>();
  else
    text = py::module_::import("json").attr("dumps")(value).cast<std::string>();
  return py::str(key).cast<std::string>() + "=" + text;
}

}  // namespace

void BindConfig(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "evoball.InputError",
      "Bad input (config, file, argument): attributes file, line (1-based, 0 unknown), key, "
      "message.",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(g_input_error);
  static py::exception<render::RenderUnavailable> render_unavailable(m, "RenderUnavailable",
                                                                     PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      RaiseInputError(e);
    } catch (const render::RenderUnavailable& e) {
      render_unavailable(e.what());
    }
  });

  py::class_<Config>(m, "Config", "A loaded config (load_config): prints as its resolved YAML.")
      .def_property_readonly(
          "path", [](const Config& c) { return c.source.path; }, "The YAML file.")
      .def_property_readonly(
          "overrides", [](const Config& c) { return c.source.sets; },
          "The overrides as 'dotted.key=value' strings, in order.")
      .def_property_readonly(
          "yaml", [](const Config& c) { return c.text; }, "The resolved config as YAML text.")
      .def("__str__", [](const Config& c) { return c.text; })
      .def("__repr__", [](const Config& c) {
        return "<evoball.Config " + c.source.path + " (" + std::to_string(c.source.sets.size()) +
               " overrides)>";
      });

  m.def(
      "load_config",
      [](const std::string& path, py::object overrides) {
        Config c;
        c.source.path = path;
        if (!overrides.is_none()) {
          if (!py::isinstance<py::dict>(overrides))
            throw InputError("", 0, "overrides",
                             "must be a dict of 'dotted.key': value, e.g. {'trials.steps': 50}");
          for (const auto& [key, value] : overrides.cast<py::dict>())
            c.source.sets.push_back(Assignment(key, value));
        }
        c.text = ResolveAndCheck(c.source);
        return c;
      },
      py::arg("path"), py::arg("overrides") = py::none(),
      "Reads a config file (YAML) with overrides {'dotted.key': value} applied in order (values "
      "other than strings are written as JSON), and checks the whole config. Raises InputError "
      "naming file, line and key.");

  m.def(
      "trial_seed",
      [](std::uint64_t run_seed, std::uint64_t generation, std::uint64_t individual,
         std::uint64_t trial) { return tasks::TrialSeed(run_seed, generation, individual, trial); },
      py::arg("run_seed"), py::arg("generation"), py::arg("individual"), py::arg("trial"),
      "The trial seed the C++ evaluator uses: trial t of `evoball eval --seed S` has seed "
      "trial_seed(S, 0, 0, t).");
}

}  // namespace evoball::python
