// The `bullet:` config section.

#include "config/bullet_config.h"

#include "config/archive.h"

namespace evoball::config {

sim::BulletParams ReadBulletParams(ConfigReader& section) {
  sim::BulletParams p;
  ReadArchive a(&section);
  Serialize(&a, &p);
  const sim::BulletParamsError err = sim::ValidateBulletParams(p);
  if (!err.key.empty()) section.Fail(err.key, err.message);
  section.Finish();
  return p;
}

}  // namespace evoball::config
