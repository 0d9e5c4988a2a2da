#include "config/gp_config.h"

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "config/archive.h"
#include "core/error.h"

namespace evoball::config {

gp::GpParams ReadGpParams(ConfigReader& section, const gp::GpParams& defaults) {
  gp::GpParams p = defaults;
  ReadSection(section, &p);
  if (std::int64_t{p.islands.count} * p.population > kMaxPopulation)
    FailAtPath(section, "islands.count",
               fmt::format("count * population must be <= {} individuals in all, got {} * {}",
                           kMaxPopulation, p.islands.count, p.population));
  if (p.cellular.enabled && std::int64_t{p.cellular.width} * p.cellular.height > p.population)
    FailAtPath(section, "cellular.width",
               fmt::format("width * height must be <= population {}, got {} * {}", p.population,
                           p.cellular.width, p.cellular.height));
  try {
    p.Validate();
  } catch (const InputError& e) {
    FailAtPath(section, e.key(), e.message());  // at the offending key's line in the config
  }
  return p;
}

}  // namespace evoball::config
