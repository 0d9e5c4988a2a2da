#pragma once
/// @file The field lists of a trained virtual-sensor file's sections (docs/vision.md):
/// `language:`, `position:` and `provenance:` (config/archive.h); io/sensor_file.cc reads and
/// writes the file through them, and sensor training configs read `language:` the same way.

#include <fmt/core.h>

#include <cstddef>
#include <vector>

#include "config/archive.h"
#include "config/classifier_config.h"
#include "gp/languages.h"
#include "vision/sensor.h"

namespace evoball::config {

/// A sensor's `language:` section: the classifier switches and the constant range.
struct SensorLanguage {
  gp::ClassifierOptions* options;  ///< the language read or written
};

/// The fields of `language:`; pixels must be 16, 32 or 64.
template <class Archive>
void Serialize(Archive* a, SensorLanguage* l) {
  gp::ClassifierOptions* o = l->options;
  SerializeClassifierSwitches(a, o);
  a->Field("constant_lo", &o->constant_lo);
  a->Field("constant_hi", &o->constant_hi);
  a->Require(o->pixels == 16 || o->pixels == 32 || o->pixels == 64, "pixels",
             fmt::format("must be 16, 32 or 64, got {}", o->pixels));
}

/// A ball position sensor's `position:` calibration: bin edges and one value per bin.
struct SensorPosition {
  std::vector<double>* edges;   ///< increasing bin edges, in tree-output units
  std::vector<double>* values;  ///< one more than edges, each in [0, 1]
};

/// The fields of `position:` (both required).
template <class Archive>
void Serialize(Archive* a, SensorPosition* p) {
  a->RequiredField("edges", p->edges);
  a->RequiredField("values", p->values);
  a->Require(p->values->size() == p->edges->size() + 1 && !p->values->empty(), "values",
             "needs exactly one more value than edges");
  for (std::size_t i = 1; i < p->edges->size(); ++i)
    a->Require((*p->edges)[i] > (*p->edges)[i - 1], "edges", "must increase");
  for (double v : *p->values) a->Require(v >= 0.0 && v <= 1.0, "values", "must lie in [0, 1]");
}

/// The fields of a sensor file's `provenance:`.
template <class Archive>
void Serialize(Archive* a, vision::SensorProvenance* v) {
  a->Field("dataset", &v->dataset);
  a->Field("dataset_hash", &v->dataset_hash);
  a->Field("train_split", &v->train_split);
  a->Field("validation_split", &v->validation_split);
  a->Field("seed", &v->seed);
  a->Field("generation", &v->generation);
  a->Field("generations_run", &v->generations_run);
  a->Field("train_fitness", &v->train_fitness);
  a->Field("validation_fitness", &v->validation_fitness);
  a->Field("anomalous_removed", &v->anomalous_removed);
  a->Field("config", &v->config);
  a->Field("generator", &v->generator);
}

}  // namespace evoball::config
