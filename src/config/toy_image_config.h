#pragma once
/// @file The toy-image task's `toy_image:` section (configs/bench/toy_image.yaml): one field list
/// (config/archive.h). Ranges are checked by tasks::ToyImageExperiment, whose errors the
/// experiment factory reports at the key's line.

#include <vector>

#include "config/archive.h"
#include "config/classifier_config.h"
#include "config/config_reader.h"
#include "tasks/toy_image.h"

namespace evoball::config {

/// The fields of `toy_image:`: the data set, the classifier switches and `constant_range: [lo,
/// hi]` (lo < hi; absent: the language's default range).
template <class Archive>
void Serialize(Archive* a, tasks::ToyImageParams* t) {
  a->Field("images", &t->images);
  a->Field("validation_images", &t->validation_images);
  a->Field("data_seed", &t->data_seed);
  a->Field("noise_sd", &t->noise_sd);
  gp::ClassifierOptions& lang = t->language;
  SerializeClassifierSwitches(a, &lang);
  std::vector<double> range;
  if constexpr (Archive::kWrites) {
    if (lang.constant_hi > lang.constant_lo) range = {lang.constant_lo, lang.constant_hi};
  }
  a->Field("constant_range", &range);
  if (!range.empty()) {
    a->Require(range.size() == 2 && range[0] < range[1], "constant_range",
               "expected [lo, hi] with lo < hi");
    lang.constant_lo = range[0];
    lang.constant_hi = range[1];
  }
}

/// Reads a `toy_image:` mapping over the defaults and rejects unknown keys.
tasks::ToyImageParams ReadToyImageParams(ConfigReader& section);

}  // namespace evoball::config
