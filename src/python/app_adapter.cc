#include "python/app_adapter.h"

#include <optional>
#include <utility>

#include "app/backend_setup.h"
#include "app/experiment_factory.h"
#include "app/run_session.h"
#include "config/config_reader.h"
#include "config/gp_config.h"
#include "config/render_config.h"
#include "config/run_config.h"
#include "config/sensor_source_config.h"
#include "config/task_config.h"
#include "config/world_config.h"
#include "core/error.h"
#include "io/files.h"
#include "io/primitive_file.h"

#ifndef EVOBALL_VERSION
#define EVOBALL_VERSION "unknown"
#endif

namespace evoball::python {
namespace {

config::ConfigReader Load(const ConfigSource& source) {
  return config::LoadResolvedConfig(source.path, source.sets, std::nullopt);
}

bool IsRobotTask(const config::ConfigReader& root) {
  config::ConfigReader copy = root;  // reading marks keys; the caller reads `task` again
  std::string task;
  copy.Read("task", &task);
  return tasks::FindRobotTaskKind(task) != nullptr;
}

}  // namespace

std::string ResolveAndCheck(const ConfigSource& source) {
  config::ConfigReader root = Load(source);
  const std::string text = root.Dump();
  if (IsRobotTask(root))
    app::MakeRobotExperimentWith(root, "");
  else
    app::MakeExperiment(root);
  config::ReadRunConfig(root);
  root.Finish();
  return text;
}

RobotSetup ReadRobotSetup(const ConfigSource& source, const std::string& backend_override) {
  config::ConfigReader root = Load(source);
  std::string task;
  root.ReadRequired("task", &task);
  const tasks::RobotTaskKind* kind = tasks::FindRobotTaskKind(task);
  if (!kind) root.Fail("task", "'" + task + "' is not a robot task");
  RobotSetup setup;
  app::BackendSetup backend;
  setup.config = app::ReadRobotTaskConfig(root, *kind, &backend, backend_override);
  setup.factory = backend.factory;
  setup.seed = config::ReadRunConfig(root).seed;
  root.Finish();
  return setup;
}

ExperimentSetup MakeExperimentSetup(const ConfigSource& source,
                                    const std::string& backend_override) {
  config::ConfigReader root = Load(source);
  ExperimentSetup setup;
  setup.text = root.Dump();
  setup.source = source;
  setup.backend_override = backend_override;
  if (IsRobotTask(root)) {
    std::unique_ptr<tasks::RobotExperiment> robot =
        app::MakeRobotExperimentWith(root, backend_override);
    setup.robot = robot.get();
    setup.experiment = std::move(robot);
  } else {
    if (!backend_override.empty())
      throw InputError(source.path, 0, "backend", "only robot tasks have a backend");
    setup.experiment = app::MakeExperiment(root);
  }
  const config::RunConfig run = config::ReadRunConfig(root);
  root.Finish();
  setup.seed = run.seed;
  return setup;
}

CameraSetup ReadCameraSetup(const ConfigSource* source) {
  CameraSetup setup;
  config::ConfigReader root =
      source ? Load(*source) : config::ConfigReader::FromString("{}", "default camera");
  {
    config::ConfigReader w = root.Child("world");
    setup.world = config::ReadWorldParams(w);
  }
  {
    config::ConfigReader c = root.Child("camera");
    config::ReadCameraConfig(c, &setup.camera, &setup.world.robot);
  }
  config::ConfigReader s = root.Child("sensors");
  const config::SensorSourceConfig sensors = config::ReadSensorSourceConfig(s);
  const std::string appearance = config::ResolveProjectPath(sensors.appearance);
  if (!io::FileExists(appearance))
    s.Fail("appearance", "no appearance file '" + sensors.appearance + "'");
  setup.appearance = config::LoadAppearance(appearance);
  setup.light_level = sensors.light_level;
  return setup;
}

gp::GpParams ReadGpParamsText(const std::string& yaml, const std::string& name) {
  config::ConfigReader root = config::ConfigReader::FromString(yaml, name);
  return config::ReadGpParams(root);
}

tasks::Primitive LoadPrimitive(const std::string& path) {
  return io::LoadPrimitiveFile(path, std::nullopt, tasks::kMotorTrees);
}

EvolveOutcome Evolve(const ExperimentSetup& setup, std::optional<std::uint64_t> seed, int threads,
                     const std::string& out, bool force,
                     const std::function<void(const EvolveProgress&)>& progress,
                     const std::function<bool()>& stop) {
  app::RunOptions options;
  options.config = setup.source.path;
  options.sets = setup.source.sets;
  // the backend given to Experiment() goes into config.yaml, so that --resume runs the same.
  if (!setup.backend_override.empty()) options.sets.push_back("backend=" + setup.backend_override);
  options.seed = seed;
  options.out = out;
  options.force = force;
  options.command_line = {"python", "evoball.Experiment.evolve"};
  options.version = EVOBALL_VERSION;
  options.commit = "python";
  app::RunSession session(options, /*owner=*/true);
  if (progress) {
    app::RunReporter reporter;
    reporter.progress = [&progress](const app::GenerationProgress& g) {
      EvolveProgress p;
      p.generation = g.generation;
      p.generations = g.total;
      p.best = g.best;
      p.mean = g.mean;
      p.evaluations = g.evaluations;
      p.seconds = g.seconds;
      p.eta_seconds = g.eta_seconds;
      progress(p);
    };
    session.SetReporter(std::move(reporter));
  }
  app::LocalRun run = app::RunLocalEvolution(session, threads, stop);
  EvolveOutcome outcome;
  outcome.interrupted = run.interrupted;
  outcome.best = std::move(run.best);
  outcome.generation = run.generation;
  outcome.stats = std::move(run.stats);
  outcome.out = session.folder().path();
  outcome.lines = run.lines;
  outcome.held_out = session.held_out_check();
  return outcome;
}

}  // namespace evoball::python
