#include "io/sensor_source_config.h"

#include <fmt/format.h>

#include <memory>

#include "core/error.h"
#include "io/files.h"
#include "io/sensor_file.h"
#include "vision/live_sensors.h"

namespace evoball::io {
namespace {

// A sensor named at `key`: "" = none; a missing file is an error at the key.
std::shared_ptr<const vision::Sensor> LoadNamedSensor(const ConfigReader& section, const char* key,
                                                      const std::string& name) {
  if (name.empty()) return nullptr;
  std::string path;
  try {
    path = ResolveSensorPath(name);
  } catch (const InputError& e) {
    section.Fail(key, fmt::format("'{}': {}", name, e.message()));
  }
  return std::make_shared<const vision::Sensor>(LoadSensor(path));
}

std::string ResolveAppearance(const ConfigReader& section, const std::string& path) {
  const std::string resolved = ResolveProjectPath(path);
  if (FileExists(resolved)) return resolved;
  section.Fail("appearance", fmt::format("no appearance file '{}'", path));
}

}  // namespace

SensorSourceConfig ReadSensorSourceConfig(ConfigReader& section) {
  SensorSourceConfig c;
  section.Read("source", &c.source);
  section.Require(c.source == "tables" || c.source == "live", "source",
                  fmt::format("unknown sensor source '{}' (known: tables, live)", c.source));
  section.Read("ball_detector", &c.ball_detector);
  section.Read("goal_detector", &c.goal_detector);
  section.Read("ball_position", &c.ball_position);
  section.Read("appearance", &c.appearance);
  section.Read("light_level", &c.light_level);
  section.Require(c.light_level > 0.0 && c.light_level <= 10.0, "light_level",
                  "must be in (0, 10] (1 = the room's normal lighting)");
  section.Finish();
  return c;
}

world::VirtualSensorFactory MakeLiveSensorFactoryFromConfig(const SensorSourceConfig& config,
                                                            const render::CameraParams& camera,
                                                            const world::WorldParams& world,
                                                            const ConfigReader& section) {
  auto set = std::make_shared<vision::LiveSensorSet>();
  set->ball_detector = LoadNamedSensor(section, "ball_detector", config.ball_detector);
  set->goal_detector = LoadNamedSensor(section, "goal_detector", config.goal_detector);
  set->ball_position = LoadNamedSensor(section, "ball_position", config.ball_position);
  const render::SceneAppearance appearance =
      LoadAppearance(ResolveAppearance(section, config.appearance));
  vision::LiveOptions options;
  options.motion_blur = camera.motion_blur;
  options.light_level = config.light_level;
  try {
    return vision::MakeLiveSensorFactory(set, camera, world, appearance, options);
  } catch (const InputError& e) {
    // the kind/pixel checks name the sensor key but no file: point at this section's line.
    if (!e.file().empty()) throw;
    section.Fail(e.key(), e.message());
  }
}

}  // namespace evoball::io
