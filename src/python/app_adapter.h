#pragma once
/// @file The one place the Python module reaches the config and composition layers (reading a
/// config, building backends, experiments and cameras, writing run folders). Everything else in
/// src/python sees only tasks, world, render and gp types.

#include <cstdint>
#include <memory>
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
  bool stop_at_max_fitness = true;                ///< the config's stop_at_max_fitness
  int checkpoint_every = 1;                       ///< generations between checkpoints
  std::string text;                               ///< the resolved config (YAML)
  ConfigSource source;                            ///< where it came from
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

/// Writes a run folder as `evoball evolve` does: config, provenance, stats, best, checkpoints
/// and, when the run finishes, the experiment's best-of-run artifacts.
class RunFolderWriter {
 public:
  /// Creates the folder (force: overwrite run files in an existing one); "" = the default name.
  /// Its config.yaml is the setup's config with `seed` recorded (as `evoball evolve --seed`).
  RunFolderWriter(const std::string& path, bool force, const ExperimentSetup& setup,
                  std::uint64_t seed, int threads);
  ~RunFolderWriter();
  /// After every generation: stats, best.sexpr and (every checkpoint_every) the checkpoint.
  void AfterGeneration(const gp::Evolution& evolution);
  /// At the end: the final checkpoint, the best (selected unless interrupted), artifacts and the
  /// provenance status ("finished" or "interrupted"); returns the delivered best.
  gp::Individual Finish(const gp::Evolution& evolution, bool interrupted);
  /// Marks the run failed (after an exception), best effort.
  void Fail(const std::string& what) noexcept;
  /// The folder's path.
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evoball::python
