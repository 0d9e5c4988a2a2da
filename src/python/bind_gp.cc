// evoball.gp: languages, individuals and gp::Evolution with a Python fitness (one individual at
// a time, or a whole batch per call), plus the fast evaluators a fitness needs (controller bits,
// classifier outputs over image batches).

#include <pybind11/functional.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "gp/evolution.h"
#include "gp/languages.h"
#include "gp/sexpr.h"
#include "python/bindings.h"
#include "tasks/controller.h"
#include "tasks/module.h"

namespace evoball::python {
namespace {

struct PyEvolution {
  PyEvolution(gp::GpParams params, PyLanguage lang, py::object fitness_fn, bool batch_mode,
              std::uint64_t seed)
      : language(std::move(lang)), fitness(std::move(fitness_fn)), batch(batch_mode) {
    if (!PyCallable_Check(fitness.ptr())) throw InputError("", 0, "fitness", "must be callable");
    gp::FitnessFn single = [this](const gp::Individual& ind, const gp::EvalContext&) {
      return fitness(PyIndividual{ind, language.set}).cast<double>();
    };
    evolution = std::make_unique<gp::Evolution>(params, language.set, single, nullptr, seed);
    if (batch) {
      evolution->SetBatchFitness([this](const std::vector<const gp::Individual*>& individuals,
                                        const std::vector<gp::EvalContext>&,
                                        std::vector<double>* out) {
        py::list l;
        for (const gp::Individual* ind : individuals) l.append(PyIndividual{*ind, language.set});
        const auto values = fitness(l).cast<std::vector<double>>();
        if (values.size() != individuals.size())
          throw InputError("", 0, "fitness",
                           "the batch fitness returned " + std::to_string(values.size()) +
                               " values for " + std::to_string(individuals.size()) +
                               " individuals");
        *out = values;
      });
    }
  }
  void Step() {
    if (broken)
      throw InputError("", 0, "fitness",
                       "an earlier fitness call raised; this Evolution cannot continue");
    try {
      if (evolution->generation() < 0)
        evolution->Initialise();
      else
        evolution->RunGeneration();
    } catch (...) {
      broken = true;
      throw;
    }
  }
  PyLanguage language;
  py::object fitness;
  bool batch;
  bool broken = false;
  std::unique_ptr<gp::Evolution> evolution;
};

gp::GpParams ParamsArgument(const py::object& params) {
  if (params.is_none()) return gp::GpParams{};
  if (!py::isinstance<py::dict>(params))
    throw InputError("", 0, "params",
                     "must be a dict of gp: keys (docs/gp.md), e.g. {'population': 50}");
  const std::string yaml = py::module_::import("json").attr("dumps")(params).cast<std::string>();
  return ReadGpParamsText(yaml, "gp params");
}

}  // namespace

void BindGp(py::module_& m) {
  py::class_<PyLanguage>(m, "Language", "A finalised GP language (primitive set).")
      .def_property_readonly(
          "num_trees", [](const PyLanguage& l) { return l.set->num_trees(); },
          "Trees per individual.")
      .def_property_readonly(
          "primitives",
          [](const PyLanguage& l) {
            std::vector<std::string> v;
            for (int i = 0; i < l.set->size(); ++i)
              if (l.set->primitive(static_cast<gp::Opcode>(i)).enabled)
                v.push_back(l.set->primitive(static_cast<gp::Opcode>(i)).name);
            return v;
          },
          "Names of the enabled primitives.")
      .def(
          "parse",
          [](const PyLanguage& l, const std::string& text) {
            return PyIndividual{gp::ParseSexpr(text, *l.set, "sexpr"), l.set};
          },
          py::arg("text"), "Parses a '(ROOT ...)' S-expression into an Individual.");

  m.def(
      "controller_language",
      [](std::vector<std::string> sensors, int trees) {
        if (sensors.empty()) throw InputError("", 0, "sensors", "needs at least one sensor name");
        if (trees < 1 || trees > 32) throw InputError("", 0, "trees", "must be in [1, 32]");
        return PyLanguage{gp::MakeControllerLanguage(std::move(sensors), trees)};
      },
      py::arg("sensors"), py::arg("trees") = 6,
      "Lee's controller language: trees boolean trees (AND, OR, NOT, XOR of GE comparisons) over "
      "the named real sensors in [0, 1].");
  m.def(
      "module_language",
      [](const std::string& module, int trees) {
        const auto mod = tasks::ParseModule(module);
        if (!mod) throw InputError("", 0, "module", "unknown module '" + module + "'");
        return PyLanguage{tasks::MakeModuleLanguage(*mod, trees)};
      },
      py::arg("module"), py::arg("trees") = 6,
      "The controller language of a robot module (homing: ball, ir0..ir7; ...).");
  m.def(
      "classifier_language",
      [](int pixels, bool with_minmax, bool with_edge1, bool with_edge2) {
        if (pixels < 2 || pixels > 4096) throw InputError("", 0, "pixels", "must be in [2, 4096]");
        gp::ClassifierOptions o;
        o.pixels = pixels;
        o.with_minmax = with_minmax;
        o.with_edge1 = with_edge1;
        o.with_edge2 = with_edge2;
        return PyLanguage{gp::MakeClassifierLanguage(o)};
      },
      py::arg("pixels") = 32, py::arg("with_minmax") = true, py::arg("with_edge1") = true,
      py::arg("with_edge2") = false,
      "The image classifier language (+, -, *, %, IFLTE, PIXEL, EDGE1/2, MAX, MIN) over line "
      "images of pixels intensities in [0, 1].");

  py::class_<PyIndividual>(m, "Individual", "A GP individual: trees and fitness.")
      .def_property_readonly(
          "fitness", [](const PyIndividual& i) { return i.individual.fitness; }, "Raw fitness.")
      .def_property_readonly(
          "evaluated", [](const PyIndividual& i) { return i.individual.evaluated; },
          "Whether fitness is valid.")
      .def_property_readonly(
          "size", [](const PyIndividual& i) { return i.individual.Size(); },
          "Nodes over all trees.")
      .def_property_readonly(
          "depth", [](const PyIndividual& i) { return i.individual.Depth(); },
          "Deepest tree, levels.")
      .def_property_readonly(
          "num_trees",
          [](const PyIndividual& i) { return static_cast<int>(i.individual.trees.size()); },
          "Number of trees.")
      .def_property_readonly(
          "sexpr", [](const PyIndividual& i) { return gp::ToSexpr(i.individual, *i.language); },
          "The '(ROOT ...)' S-expression.")
      .def("__str__", [](const PyIndividual& i) { return gp::ToSexpr(i.individual, *i.language); })
      .def(
          "controller_bits",
          [](const PyIndividual& i,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& sensors) {
            if (i.language->num_trees() > 32 || i.individual.trees.empty() ||
                i.individual.trees.front().RootType() != gp::kControllerBool)
              throw InputError("", 0, "individual", "not a controller-language individual");
            const int width = i.language->size() - gp::kCtlSensor0;
            if (sensors.ndim() != 2 || sensors.shape(1) != width)
              throw InputError(
                  "", 0, "sensors",
                  "must have shape (m, " + std::to_string(width) + ") (one column per sensor)");
            const py::ssize_t count = sensors.shape(0);
            py::array_t<std::uint32_t> out(count);
            const double* s = sensors.data();
            std::uint32_t* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t k = 0; k < count; ++k)
                o[k] = gp::EvaluateControllerBits(i.individual, s + k * width);
            }
            return out;
          },
          py::arg("sensors"),
          "Controller outputs for m sensor vectors (m, sensors) float64: uint32 (m,), bit t = "
          "tree t. For a 6-tree motor controller, left level = bits 0-2, right = bits 3-5 (bit "
          "0 most significant).")
      .def(
          "classify",
          [](const PyIndividual& i,
             const py::array_t<float, py::array::c_style | py::array::forcecast>& images) {
            if (i.individual.trees.size() != 1 ||
                i.individual.trees.front().RootType() != gp::kClassifierReal ||
                i.language->num_trees() != 1)
              throw InputError("", 0, "individual", "not a classifier-language individual");
            if (images.ndim() != 2 || images.shape(1) < 2)
              throw InputError("", 0, "images", "must have shape (m, pixels)");
            const int pixels = static_cast<int>(images.shape(1));
            const py::ssize_t count = images.shape(0);
            py::array_t<float> out(count);
            const float* img = images.data();
            float* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              gp::ImageBatch batch;
              batch.Resize(pixels, static_cast<int>(count));
              for (py::ssize_t k = 0; k < count; ++k)
                batch.Set(static_cast<int>(k), img + k * pixels);
              gp::ClassifierWorkspace workspace;
              gp::EvaluateClassifierBatch(i.individual.trees.front(), batch, o, workspace);
            }
            return out;
          },
          py::arg("images"), "Classifier outputs for m images (m, pixels) float32: float32 (m,).");

  py::class_<PyEvolution>(
      m, "Evolution",
      "A GP run with a Python fitness. fitness(individual) -> float, or with batch=True "
      "fitness(list of individuals) -> sequence of floats (every offspring of a generation or "
      "steady-state batch in one call: ask and tell). Higher is better; the run is "
      "deterministic for a seed when the fitness is.")
      .def(py::init([](const py::object& params, PyLanguage language, py::object fitness,
                       bool batch, std::uint64_t seed) {
             return std::make_unique<PyEvolution>(ParamsArgument(params), std::move(language),
                                                  std::move(fitness), batch, seed);
           }),
           py::arg("params"), py::arg("language"), py::arg("fitness"), py::arg("batch") = false,
           py::arg("seed") = 1,
           "params: a dict of gp: config keys (docs/gp.md; None: the defaults), language: a "
           "gp.Language, fitness: the callable, seed: the run seed.")
      .def("step", &PyEvolution::Step,
           "Runs one generation (the first call creates and evaluates the initial population).")
      .def(
          "run",
          [](PyEvolution& e) {
            while (e.evolution->generation() < 0 || !e.evolution->Done()) {
              e.Step();
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
          },
          "Steps until done (params' generations, or the target fitness); Ctrl-C interrupts "
          "between generations.")
      .def(
          "set_target_fitness", [](PyEvolution& e, double f) { e.evolution->SetTargetFitness(f); },
          py::arg("fitness"), "Stops (done) once some individual reaches this fitness.")
      .def_property_readonly(
          "done",
          [](const PyEvolution& e) {
            return e.evolution->generation() >= 0 && e.evolution->Done();
          },
          "True when the run is over.")
      .def_property_readonly(
          "generation", [](const PyEvolution& e) { return e.evolution->generation(); },
          "The last completed generation (-1 before the first step).")
      .def_property_readonly(
          "best",
          [](const PyEvolution& e) -> py::object {
            if (e.evolution->generation() < 0) return py::none();
            return py::cast(PyIndividual{e.evolution->Best(), e.language.set});
          },
          "The best individual so far (None before the first step).")
      .def_property_readonly(
          "population",
          [](const PyEvolution& e) {
            std::vector<PyIndividual> v;
            if (e.evolution->generation() < 0) return v;
            for (int isl = 0; isl < e.evolution->num_islands(); ++isl)
              for (const gp::Individual& ind : e.evolution->Population(isl))
                v.push_back(PyIndividual{ind, e.language.set});
            return v;
          },
          "The current members, every island in order.")
      .def_property_readonly(
          "evaluations", [](const PyEvolution& e) { return e.evolution->evaluations(); },
          "Fitness evaluations so far.")
      .def_property_readonly(
          "stats",
          [](const PyEvolution& e) {
            py::list l;
            for (const gp::GenerationStats& s : e.evolution->Stats()) {
              py::dict d;
              d["generation"] = s.generation;
              d["best"] = s.best;
              d["mean"] = s.mean;
              d["median"] = s.median;
              d["worst"] = s.worst;
              d["mean_size"] = s.mean_size;
              d["evaluations"] = s.evaluations;
              l.append(d);
            }
            return l;
          },
          "Per-generation statistics (list of dicts).")
      .def(
          "save_state", [](const PyEvolution& e) { return e.evolution->SaveState(); },
          "The whole run state as text (docs/gp.md).")
      .def(
          "load_state",
          [](PyEvolution& e, const std::string& text) { e.evolution->LoadState(text, "state"); },
          py::arg("text"), "Restores a save_state() text of the same params, language and seed.");
}

}  // namespace evoball::python
