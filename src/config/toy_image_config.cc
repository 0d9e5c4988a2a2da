// The toy-image task's `toy_image:` section.

#include "config/toy_image_config.h"

namespace evoball::config {

tasks::ToyImageParams ReadToyImageParams(ConfigReader& section) {
  tasks::ToyImageParams task;
  ReadSection(section, &task);
  return task;
}

}  // namespace evoball::config
