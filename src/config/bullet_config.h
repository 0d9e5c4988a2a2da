#pragma once
/// @file Config for the bullet backend: the `bullet:` section (docs/bullet.md). Every key is
/// optional (defaults are sim::BulletParams's); out-of-range values and unknown keys are
/// InputError naming file, line and key. Masses and geometry come from the `world:` section.

#include "config/config_reader.h"
#include "sim/bullet/factory.h"

namespace evoball::config {

/// Reads a `bullet:` mapping over the defaults (mode: thesis|physics, substep_hz, friction,
/// restitution, rolling resistance, servo limits, ...); checks ranges; calls section.Finish().
sim::BulletParams ReadBulletParams(ConfigReader& section);

}  // namespace evoball::config
