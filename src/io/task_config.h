#pragma once
/// @file Reads the task part of a robot-experiment config (docs/experiments.md): `trials:`
/// (starts, repeats, steps T, combination), `fitness:` (tau_m, sectors, ...), `children:`
/// (primitive files of a hierarchical experiment), and builds the experiment with its backend
/// (`backend: lut|bullet`, `world:`, `camera:`, `sensors:`, `lut:`, `bullet:`). Errors name file,
/// line and key.

#include <memory>
#include <optional>
#include <string>

#include "io/config_reader.h"
#include "tasks/experiment.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "tasks/trial.h"
#include "world/model.h"
#include "world/params.h"

namespace evoball::io {

/// Reads a `trials:` section over defaults; starts are checked against the pitch (inside it,
/// clear of the walls and of the ball). Calls section.Finish().
tasks::TrialSpec ReadTrialSpec(ConfigReader& section, const world::WorldParams& world, int* steps);

/// Reads a `fitness:` section over defaults (task fixed by the caller). Calls section.Finish().
tasks::FitnessParams ReadFitnessParams(ConfigReader& section, const tasks::FitnessParams& defaults);

/// Reads and checks a primitive file (tasks::ParsePrimitive); errors name the file and line.
tasks::Primitive LoadPrimitiveFile(const std::string& path,
                                   std::optional<tasks::Module> expected_module,
                                   int expected_trees = 0);

/// The backend part of a config: world geometry, the shared model and a backend factory.
struct BackendSetup {
  std::string name = "lut";                        ///< `backend:` value
  world::WorldParams world;                        ///< geometry the backend uses
  std::shared_ptr<const world::RobotModel> model;  ///< the shared read-only model
  tasks::BackendFactory factory;                   ///< one backend per call
};

/// Reads `backend:` (lut|bullet; backend_override wins when not empty), `world:`, `camera:`,
/// `sensors:` (tables or live rendered sensors, io/sensor_source_config.h), `lut:` and
/// `bullet:` and builds the factory.
BackendSetup ReadBackendSetup(ConfigReader& root, const std::string& backend_override = "");

/// Reads a whole robot-task config (task part, `gp:`, backend); the caller calls
/// root.Finish() afterwards. backend_override as in ReadBackendSetup.
tasks::RobotTaskConfig ReadRobotTaskConfig(ConfigReader& root, const tasks::RobotTaskKind& kind,
                                           BackendSetup* backend,
                                           const std::string& backend_override = "");

/// The experiment maker for the io/experiment_factory.cc table: reads `task:` to pick the kind.
std::unique_ptr<tasks::Experiment> MakeRobotExperiment(ConfigReader& root);

/// Like MakeRobotExperiment, with a backend override (`evoball eval --backend`).
std::unique_ptr<tasks::RobotExperiment> MakeRobotExperimentWith(
    ConfigReader& root, const std::string& backend_override);

}  // namespace evoball::io
