#pragma once
/// @file The `sensors:` section of a robot-experiment config (docs/transfer.md, docs/formats.md):
/// where a backend's virtual-sensor readings come from. `tables` draws them from the
/// characterisation tables (`sensor_tables:`, as the thesis's simulator did); `live` renders each
/// step's frame with the line camera (the `camera:` section, io/render_config.h), motion-blurred
/// over the backend's substeps, and runs the trained sensors on it (vision/live_sensors.h).

#include <string>

#include "io/config_reader.h"
#include "io/render_config.h"
#include "render/line_camera.h"
#include "world/backend.h"
#include "world/params.h"

namespace evoball::io {

/// The `sensors:` section, with its defaults.
struct SensorSourceConfig {
  std::string source = "tables";  ///< "tables" or "live"
  /// Trained sensor files (a path, or a name in data/sensors/trained/); "" = no such sensor
  /// (its reading is then 0 for a detector, 0.5 for the position).
  std::string ball_detector = "ball_detector";
  std::string goal_detector = "goal_detector";  ///< as ball_detector
  std::string ball_position = "ball_position";  ///< as ball_detector
  /// The scene's reflectances (assets/appearance.yaml format); a relative path is found by
  /// io::ResolveProjectPath.
  std::string appearance = kDefaultAppearancePath;
  double light_level = 1.0;  ///< global light of the room, 1 = the normal lighting, (0, 10]
  /// True for `source: live`.
  bool live() const { return source == "live"; }
};

/// Reads a `sensors:` mapping over the defaults; unknown keys and values are InputError with
/// file, line and key. Calls section.Finish().
SensorSourceConfig ReadSensorSourceConfig(ConfigReader& section);

/// The live virtual-sensor factory of a `sensors: {source: live}` config: loads the trained
/// sensors and the appearance, checks them against the camera (kind, pixel count) and returns
/// a factory making one rendered camera plus sensors per backend. camera.motion_blur also
/// decides whether the frame is integrated over the substeps (false: a still at the step's end).
/// Errors are InputError at the section's key (section is the `sensors:` reader).
world::VirtualSensorFactory MakeLiveSensorFactoryFromConfig(const SensorSourceConfig& config,
                                                            const render::CameraParams& camera,
                                                            const world::WorldParams& world,
                                                            const ConfigReader& section);

}  // namespace evoball::io
