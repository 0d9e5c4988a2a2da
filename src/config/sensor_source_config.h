#pragma once
/// @file The `sensors:` section of a robot-experiment config (docs/transfer.md, docs/formats.md):
/// where a backend's virtual-sensor readings come from. `tables` draws them from the
/// characterisation tables (`sensor_tables:`, as the thesis's simulator did); `live` renders each
/// step's frame with the line camera (the `camera:` section, io/render_config.h), motion-blurred
/// over the backend's substeps, and runs the trained sensors on it (vision/live_sensors.h).

#include <string>

#include "config/archive.h"
#include "config/config_reader.h"
#include "config/project_path.h"
#include "config/render_config.h"
#include "render/line_camera.h"
#include "world/backend.h"
#include "world/params.h"

namespace evoball::config {

/// The `sensors:` section, with its defaults.
struct SensorSourceConfig {
  std::string source = "tables";  ///< "tables" or "live"
  /// Trained sensor files (a path, or a name in data/sensors/trained/); "" = no such sensor
  /// (its reading is then 0 for a detector, 0.5 for the position).
  std::string ball_detector = "ball_detector";
  std::string goal_detector = "goal_detector";  ///< as ball_detector
  std::string ball_position = "ball_position";  ///< as ball_detector
  /// The scene's reflectances (assets/appearance.yaml format); a relative path is found by
  /// config::ResolveProjectPath.
  std::string appearance = kDefaultAppearancePath;
  double light_level = 1.0;  ///< global light of the room, 1 = the normal lighting, (0, 10]
  /// True for `source: live`.
  bool live() const { return source == "live"; }
};

/// The fields of `sensors:` (config/archive.h).
template <class Archive>
void Serialize(Archive* a, SensorSourceConfig* c) {
  a->Field("source", &c->source);
  a->Require(c->source == "tables" || c->source == "live", "source",
             "unknown value '" + c->source + "' (expected one of: tables, live)");
  a->Field("ball_detector", &c->ball_detector);
  a->Field("goal_detector", &c->goal_detector);
  a->Field("ball_position", &c->ball_position);
  a->Field("appearance", &c->appearance);
  a->Field("light_level", &c->light_level,
           Check::LeftOpen(0.0, 10.0).With("(1 = the room's normal lighting)"));
}

/// Reads a `sensors:` mapping over the defaults; unknown keys and values are InputError with
/// file, line and key. Calls section.Finish().
SensorSourceConfig ReadSensorSourceConfig(ConfigReader& section);

}  // namespace evoball::config
