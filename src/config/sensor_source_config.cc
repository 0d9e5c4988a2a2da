#include "config/sensor_source_config.h"

namespace evoball::config {

SensorSourceConfig ReadSensorSourceConfig(ConfigReader& section) {
  SensorSourceConfig c;
  ReadSection(section, &c);
  return c;
}

}  // namespace evoball::config
