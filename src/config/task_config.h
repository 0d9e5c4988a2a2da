#pragma once
/// @file Reads the task part of a robot-experiment config (docs/experiments.md): `trials:`
/// (starts, repeats, steps T, combination) and `fitness:` (tau_m, sectors, ...). Errors name
/// file, line and key. The experiment is built from them in app/backend_setup.h.

#include <memory>
#include <optional>
#include <string>

#include "config/config_reader.h"
#include "tasks/experiment.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "tasks/trial.h"
#include "world/model.h"
#include "world/params.h"

namespace evoball::config {

/// Reads a `trials:` section over defaults; starts are checked against the pitch (inside it,
/// clear of the walls and of the ball). Calls section.Finish().
tasks::TrialSpec ReadTrialSpec(ConfigReader& section, const world::WorldParams& world, int* steps);

/// Reads a `fitness:` section over defaults (task fixed by the caller). Calls section.Finish().
tasks::FitnessParams ReadFitnessParams(ConfigReader& section, const tasks::FitnessParams& defaults);

}  // namespace evoball::config
