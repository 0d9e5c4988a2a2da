#pragma once
/// @file The camera's config: the `camera:` section (optics into world::RobotParams, sensor into
/// render::CameraParams) and the scene's appearance (assets/appearance.yaml). Keys and defaults
/// are listed in docs/camera.md. Errors are InputError with file, line and the dotted key.

#include <string>

#include "config/config_reader.h"
#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::config {

/// The appearance file shipped with evoball (relative to the source tree).
inline constexpr const char* kDefaultAppearancePath = "assets/appearance.yaml";

/// Reads a `camera:` mapping (the reader of that mapping) into the sensor parameters and the
/// robot's camera fields; absent keys keep their values. Checks ranges (field of view, pixel
/// counts, ...) and rejects unknown keys.
void ReadCameraConfig(ConfigReader& camera, render::CameraParams* params,
                      world::RobotParams* robot);

/// Reads an appearance mapping (reflectances as [r, g, b] lists in [0, 1]).
render::SceneAppearance ReadAppearance(ConfigReader& appearance);

/// Loads an appearance file (root mapping as in assets/appearance.yaml).
render::SceneAppearance LoadAppearance(const std::string& path);

}  // namespace evoball::config
