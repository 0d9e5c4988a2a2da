// The `bullet:` config section.

#include "config/bullet_config.h"

#include "config/archive.h"

namespace evoball::config {

sim::BulletParams ReadBulletParams(ConfigReader& section) {
  sim::BulletParams p;
  ReadSection(section, &p);
  return p;
}

}  // namespace evoball::config
