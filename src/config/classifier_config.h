#pragma once
/// @file The classifier language's switches (gp::ClassifierOptions) as a field list
/// (config/archive.h), shared by trained sensor files and sensor training configs (`language:`,
/// config/sensor_file_config.h) and the toy-image task (`toy_image:`,
/// config/toy_image_config.h).

#include "gp/languages.h"

namespace evoball::config {

/// The fields every classifier language section has: pixels, with_minmax, with_edge1,
/// with_edge2, minmax_index, pixel_terminals (ranges are checked by the section that uses them).
template <class Archive>
void SerializeClassifierSwitches(Archive* a, gp::ClassifierOptions* o) {
  a->Field("pixels", &o->pixels);
  a->Field("with_minmax", &o->with_minmax);
  a->Field("with_edge1", &o->with_edge1);
  a->Field("with_edge2", &o->with_edge2);
  a->Field("minmax_index", &o->minmax_index);
  a->Field("pixel_terminals", &o->pixel_terminals);
}

}  // namespace evoball::config
