#include "config/sensor_source_config.h"

#include <fmt/format.h>

#include <memory>

#include "core/error.h"

namespace evoball::config {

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

}  // namespace evoball::config
