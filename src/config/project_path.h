#pragma once
/// @file Where the project's shipped files (tables, sensors, assets) are found, from any working
/// directory: the one rule for a project-relative path named in a config.

#include <string>

namespace evoball::config {

/// Where a project-relative file (a shipped table, sensor or asset: "data/ir_wall.txt") is: path
/// as given when it exists or is absolute, else under $EVOBALL_SOURCE_DIR, else under the source
/// tree evoball was built from; path unchanged when none exists (so errors name it as given).
std::string ResolveProjectPath(const std::string& path);

}  // namespace evoball::config
