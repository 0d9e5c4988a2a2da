#pragma once
/// @file The one place the Python module reaches the config and composition layers (reading a
/// config, building backends, experiments and cameras, writing run folders). Everything else in
/// src/python sees only tasks, world, render and gp types.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gp/evolution.h"
#include "gp/params.h"
#include "render/line_camera.h"
#include "tasks/experiment.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "world/params.h"

namespace evoball::python {

/// A config file with its --set style overrides ("dotted.key=value"), as load_config made it.
struct ConfigSource {
  std::string path;               ///< the YAML file
  std::vector<std::string> sets;  ///< overrides, applied in order
};

/// The resolved config text (overrides applied, the seed recorded) after checking that the whole
/// config reads (an experiment is built from it). Throws InputError naming file, line and key.
std::string ResolveAndCheck(const ConfigSource& source);

/// A robot task's config and backend factory.
struct RobotSetup {
  tasks::RobotTaskConfig config;  ///< task, trials, fitness, world as the backend uses it
  tasks::BackendFactory factory;  ///< one backend per call
  std::uint64_t seed = 1;         ///< the config's run seed
};

/// Reads a robot-task config; backend_override ("" = the config's) is "lut" or "bullet".
RobotSetup ReadRobotSetup(const ConfigSource& source, const std::string& backend_override);

/// An experiment built from a config, with its run-level keys.
struct ExperimentSetup {
  std::unique_ptr<tasks::Experiment> experiment;  ///< any task of the factory table
  tasks::RobotExperiment* robot = nullptr;        ///< the same object when a robot task, else null
  std::uint64_t seed = 1;                         ///< the config's run seed
  std::string text;                               ///< the resolved config (YAML)
  ConfigSource source;                            ///< where it came from
  std::string backend_override;                   ///< "" or the backend given to Experiment()
};

/// Builds the experiment a config names (robot tasks honour backend_override).
ExperimentSetup MakeExperimentSetup(const ConfigSource& source,
                                    const std::string& backend_override);

/// What a camera needs from a config: optics in world.robot, the sensor, the scene.
struct CameraSetup {
  world::WorldParams world;            ///< geometry, with the camera optics in world.robot
  render::CameraParams camera;         ///< sensor parameters
  render::SceneAppearance appearance;  ///< reflectances
  double light_level = 1.0;            ///< the config's sensors.light_level
};

/// Reads `world:`, `camera:` and `sensors:` (appearance, light) of a config; source null = the
/// defaults (assets/appearance.yaml).
CameraSetup ReadCameraSetup(const ConfigSource* source);

/// Reads GP parameters from a YAML mapping text (the keys of a config's `gp:` section); name is
/// used in messages.
gp::GpParams ReadGpParamsText(const std::string& yaml, const std::string& name);

/// Reads a primitive file (a controller of one module with its language).
tasks::Primitive LoadPrimitive(const std::string& path);

/// One generation's progress of Experiment.evolve.
struct EvolveProgress {
  int generation = 0;         ///< last completed generation
  int generations = 0;        ///< last generation of the run
  double best = 0.0;          ///< best fitness of the run so far
  double mean = 0.0;          ///< mean fitness of the population
  long long evaluations = 0;  ///< fitness evaluations of this generation
  double seconds = 0.0;       ///< wall time of this generation [s]
  double eta_seconds = -1.0;  ///< estimated time to the end [s]; negative when unknown
};

/// What Experiment.evolve delivered.
struct EvolveOutcome {
  bool interrupted = false;                ///< stopped after a generation (Ctrl-C)
  gp::Individual best;                     ///< the selected best of run (best so far if stopped)
  int generation = 0;                      ///< last completed generation
  std::vector<gp::GenerationStats> stats;  ///< every generation's statistics
  std::string out;                         ///< the run folder
  std::string lines;                       ///< the labelled lines `evoball evolve` prints
  std::string held_out;                    ///< the finished run's held-out check ("" if stopped)
};

/// Evolves the experiment of setup into a run folder through the run session of `evoball
/// evolve` (app/run_session.h), so the same files come out: out "" = the default folder, seed
/// none = the config's; progress (may be empty) after every generation; stop (may be empty)
/// after every generation, true to stop with a checkpoint (resumable with `evoball evolve
/// --resume`). Bad input: InputError before anything is written.
EvolveOutcome Evolve(const ExperimentSetup& setup, std::optional<std::uint64_t> seed, int threads,
                     const std::string& out, bool force,
                     const std::function<void(const EvolveProgress&)>& progress,
                     const std::function<bool()>& stop);

}  // namespace evoball::python
