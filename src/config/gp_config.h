#pragma once
/// @file Reads the `gp:` section of a config into gp::GpParams (keys and defaults in
/// docs/gp.md), then validates it; errors name file, line and dotted key.

#include "config/config_reader.h"
#include "gp/params.h"

namespace evoball::config {

/// Reads a GP section (the mapping itself, e.g. root.Child("gp")) over `defaults`, checks it
/// with Validate() and calls section.Finish(). Throws InputError (file, line, key).
gp::GpParams ReadGpParams(ConfigReader& section, const gp::GpParams& defaults = {});

}  // namespace evoball::config
