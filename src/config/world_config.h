#pragma once
/// @file Parsing of the `world:` config section (pitch, robot and ball geometry) into
/// world::WorldParams. Keys carry their unit (`length_m`, `camera_fov_deg`); absent keys keep the
/// defaults of world/params.h (restated with their sources in assets/world.yaml); values out of
/// range and unknown keys are InputError naming file, line and key. Reference: docs/world.md.

#include <string>

#include "config/config_reader.h"
#include "world/params.h"

namespace evoball::config {

/// Reads a `world:` mapping with the optional children `pitch`, `robot` and `ball` over the
/// defaults, checks ranges and rejects unknown keys (in the section and its children).
world::WorldParams ReadWorldParams(ConfigReader& section);

/// Reads the `world:` section of a YAML file (such as assets/world.yaml); a missing section
/// gives the defaults. Other top-level keys are left to their own readers.
world::WorldParams LoadWorldParams(const std::string& path);

}  // namespace evoball::config
