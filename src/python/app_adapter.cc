#include "python/app_adapter.h"

#include <optional>
#include <utility>

#include "app/backend_setup.h"
#include "app/experiment_factory.h"
#include "config/config_reader.h"
#include "config/gp_config.h"
#include "config/render_config.h"
#include "config/run_config.h"
#include "config/sensor_source_config.h"
#include "config/task_config.h"
#include "config/world_config.h"
#include "core/error.h"
#include "io/best_file.h"
#include "io/checkpoint.h"
#include "io/files.h"
#include "io/primitive_file.h"
#include "io/run_folder.h"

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
  setup.stop_at_max_fitness = run.stop_at_max_fitness;
  setup.checkpoint_every = run.checkpoint_every;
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

struct RunFolderWriter::Impl {
  std::optional<io::RunFolder> folder;
  const ExperimentSetup* setup = nullptr;
  std::string text;  // config.yaml: the setup's config with the run seed
  io::Provenance provenance;
  std::uint64_t seed = 1;
  int last_checkpoint = -1;

  void Checkpoint(const gp::Evolution& evolution) {
    folder->Write(io::kCheckpointFile,
                  io::EncodeCheckpoint(evolution.generation(), text, evolution.SaveState()));
    last_checkpoint = evolution.generation();
  }
};

RunFolderWriter::RunFolderWriter(const std::string& path, bool force, const ExperimentSetup& setup,
                                 std::uint64_t seed, int threads)
    : impl_(std::make_unique<Impl>()) {
  impl_->setup = &setup;
  impl_->seed = seed;
  impl_->text = config::LoadResolvedConfig(setup.source.path, setup.source.sets, seed).Dump();
  const std::string name = setup.experiment->name();
  impl_->folder =
      io::RunFolder::Create(path.empty() ? io::DefaultRunFolder(name, seed) : path, force);
  impl_->folder->Write(io::kConfigFile, impl_->text);
  io::Provenance& p = impl_->provenance;
  p.version = EVOBALL_VERSION;
  p.commit = "python";
  p.task = name;
  p.seed = seed;
  p.threads = threads;
  p.host = io::HostName();
  p.command_line = {"python", "evoball.Experiment.evolve"};
  p.start_time = io::IsoUtcNow();
  p.status = "running";
  impl_->folder->Write(io::kProvenanceFile, io::ProvenanceJson(p));
}

RunFolderWriter::~RunFolderWriter() = default;

void RunFolderWriter::AfterGeneration(const gp::Evolution& evolution) {
  io::RunFolder& folder = *impl_->folder;
  folder.WriteStats(evolution.Stats());
  folder.Write(io::kBestFile,
               io::BestFileText(evolution.Best(), *impl_->setup->experiment->primitives(),
                                evolution.generation()),
               io::Durability::kRename);
  if (evolution.generation() % impl_->setup->checkpoint_every == 0 || evolution.Done())
    impl_->Checkpoint(evolution);
}

gp::Individual RunFolderWriter::Finish(const gp::Evolution& evolution, bool interrupted) {
  io::RunFolder& folder = *impl_->folder;
  tasks::Experiment& experiment = *impl_->setup->experiment;
  if (impl_->last_checkpoint != evolution.generation()) impl_->Checkpoint(evolution);
  folder.WriteStats(evolution.Stats());
  const gp::Individual best =
      interrupted ? evolution.Best() : experiment.SelectBestOfRun(evolution, impl_->seed);
  folder.Write(io::kBestFile,
               io::BestFileText(best, *experiment.primitives(), evolution.generation()));
  if (!interrupted)
    for (const auto& [name, content] : experiment.BestArtifacts(best, impl_->seed))
      folder.Write(name, content);
  impl_->provenance.status = interrupted ? "interrupted" : "finished";
  impl_->provenance.end_time = io::IsoUtcNow();
  folder.Write(io::kProvenanceFile, io::ProvenanceJson(impl_->provenance));
  return best;
}

void RunFolderWriter::Fail(const std::string& what) noexcept {
  try {
    impl_->provenance.status = "failed";
    impl_->provenance.end_time = io::IsoUtcNow();
    impl_->folder->AppendLog(io::IsoUtcNow() + " failed: " + what);
    impl_->folder->Write(io::kProvenanceFile, io::ProvenanceJson(impl_->provenance));
  } catch (const std::exception&) {
    // the original error is the one to report
  }
}

const std::string& RunFolderWriter::path() const { return impl_->folder->path(); }

}  // namespace evoball::python
