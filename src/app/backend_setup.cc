// The composition root of a robot experiment: a config's backend, world, camera, sensors and
// tables become a shared model and a backend factory; the task part becomes an experiment.

#include "app/backend_setup.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <tuple>
#include <utility>

#include "app/randomised_backend.h"
#include "config/bullet_config.h"
#include "config/gp_config.h"
#include "config/lut_config.h"
#include "config/project_path.h"
#include "config/randomise_config.h"
#include "config/render_config.h"
#include "config/sensor_source_config.h"
#include "config/task_config.h"
#include "config/world_config.h"
#include "core/error.h"
#include "io/files.h"
#include "io/primitive_file.h"
#include "io/sensor_file.h"
#include "io/sensor_tables.h"
#include "io/tables.h"
#include "io/trajectory.h"
#include "sim/bullet/factory.h"
#include "sim/lut/factory.h"
#include "tasks/hierarchy.h"
#include "vision/live_sensors.h"
#include "world/sensor_characterisation.h"

namespace evoball::app {

using config::ConfigReader;
namespace {

// A sensor named at `key`: "" = none; a missing file is an error at the key.
std::shared_ptr<const vision::Sensor> LoadNamedSensor(const ConfigReader& section, const char* key,
                                                      const std::string& name) {
  if (name.empty()) return nullptr;
  std::string path;
  try {
    path = io::ResolveSensorPath(name);
  } catch (const InputError& e) {
    section.Fail(key, fmt::format("'{}': {}", name, e.message()));
  }
  return std::make_shared<const vision::Sensor>(io::LoadSensor(path));
}

std::string ResolveAppearance(const ConfigReader& section, const std::string& path) {
  const std::string resolved = config::ResolveProjectPath(path);
  if (io::FileExists(resolved)) return resolved;
  section.Fail("appearance", fmt::format("no appearance file '{}'", path));
}

}  // namespace

std::shared_ptr<const world::RobotModel> MakeRobotModel(const world::WorldParams& world,
                                                        const config::TablePaths& paths,
                                                        world::VirtualSensorFactory sensors) {
  auto model = std::make_shared<world::RobotModel>();
  model->params = world;
  model->ir = std::make_shared<const world::IrTables>(io::ReadIrTables(paths));
  model->odometry =
      std::make_shared<const world::OdometryTable>(io::ReadForKey("tables.odometry", [&] {
        return io::ReadOdometryTable(config::ResolveProjectPath(paths.odometry),
                                     world.robot.control_step_s);
      }));
  model->sensors = std::move(sensors);
  return model;
}

std::shared_ptr<const world::IrTables> LoadIrSamples(const world::IrTables& base,
                                                     const std::string& dir,
                                                     std::vector<InputFile>* inputs) {
  auto tables = std::make_shared<world::IrTables>(base);
  for (const auto& [file, table, role] :
       {std::tuple{kWallSampleFile, &tables->wall, "bullet.ir_samples.wall"},
        std::tuple{kBallSampleFile, &tables->ball, "bullet.ir_samples.ball"}}) {
    const std::string path =
        config::ResolveProjectPath((std::filesystem::path(dir) / file).string());
    if (!io::FileExists(path))
      throw InputError(fmt::format(
          "the raw Khepera IR samples are absent: no '{}' (bullet.ir_source: samples reads "
          "{} and {} from '{}'; the project expects them in ../shared/data/khepera-ir beside "
          "its root, or set bullet.ir_samples_dir)",
          path, kWallSampleFile, kBallSampleFile, dir));
    *table = io::ParseNolfiSample(io::ReadFile(path), path);
    if (inputs) inputs->push_back({role, path});
  }
  return tables;
}

world::VirtualSensorFactory MakeLiveSensorFactoryFromConfig(
    const config::SensorSourceConfig& config, const render::CameraParams& camera,
    const world::WorldParams& world, const ConfigReader& section) {
  auto set = std::make_shared<vision::LiveSensorSet>();
  set->ball_detector = LoadNamedSensor(section, "ball_detector", config.ball_detector);
  set->goal_detector = LoadNamedSensor(section, "goal_detector", config.goal_detector);
  set->ball_position = LoadNamedSensor(section, "ball_position", config.ball_position);
  const render::SceneAppearance appearance =
      config::LoadAppearance(ResolveAppearance(section, config.appearance));
  vision::LiveOptions options;
  options.motion_blur = camera.motion_blur;
  options.light_level = config.light_level;
  try {
    return vision::MakeLiveSensorFactory(set, camera, world, appearance, options);
  } catch (const InputError& e) {
    // the kind/pixel checks name the sensor key but no file: point at this section's line.
    if (!e.file().empty()) throw;
    section.Fail(e.key(), e.message());
  }
}

BackendSetup ReadBackendSetup(ConfigReader& root, const std::string& backend_override,
                              bool render_frames) {
  BackendSetup setup;
  root.Read("backend", &setup.name);
  if (!backend_override.empty()) setup.name = backend_override;
  if (setup.name != "lut" && setup.name != "bullet")
    root.Fail("backend", fmt::format("unknown backend '{}' (known: lut, bullet)", setup.name));
  {
    ConfigReader w = root.Child("world");
    setup.world = ReadWorldParams(w);
  }
  // the camera's optics (into world.robot) and sensor; rendered only with `sensors: live`.
  render::CameraParams camera;
  {
    ConfigReader c = root.Child("camera");
    ReadCameraConfig(c, &camera, &setup.world.robot);
  }
  ConfigReader sensors_section = root.Child("sensors");
  const config::SensorSourceConfig sensors = ReadSensorSourceConfig(sensors_section);
  config::TablePaths tables;
  if (root.Has("tables")) {
    ConfigReader t = root.Child("tables");
    tables = ReadTablePaths(t);
  }
  io::SensorTablePaths sensor_paths;
  if (root.Has("sensor_tables")) {
    ConfigReader t = root.Child("sensor_tables");
    sensor_paths = io::ReadSensorTablePaths(t);
  }
  ConfigReader lut_section = root.Child("lut");
  const sim::LutParams lut = ReadLutParams(lut_section);
  ConfigReader bullet_section = root.Child("bullet");
  const sim::BulletParams bullet = ReadBulletParams(bullet_section);
  world::VirtualSensorFactory sensor_factory =
      sensors.live()
          ? MakeLiveSensorFactoryFromConfig(sensors, camera, setup.world, sensors_section)
          : world::MakeCharacterisedSensorFactory(io::LoadSensorCharacterisation(sensor_paths));
  if (render_frames && !sensors.live()) {
    vision::LiveOptions options;
    options.motion_blur = camera.motion_blur;
    options.light_level = sensors.light_level;
    sensor_factory = vision::MakeFrameSensorFactory(
        std::move(sensor_factory), camera, setup.world,
        config::LoadAppearance(ResolveAppearance(sensors_section, sensors.appearance)), options);
  }
  setup.model = MakeRobotModel(setup.world, tables, std::move(sensor_factory));
  // what the model was built from (all loaded above: the paths resolve).
  using config::ResolveProjectPath;
  setup.inputs = {{"tables.ir_wall", ResolveProjectPath(tables.ir_wall)},
                  {"tables.ir_ball", ResolveProjectPath(tables.ir_ball)},
                  {"tables.ir_noise", ResolveProjectPath(tables.ir_noise)},
                  {"tables.odometry", ResolveProjectPath(tables.odometry)}};
  if (render_frames && !sensors.live())
    setup.inputs.push_back(
        {"sensors.appearance", ResolveAppearance(sensors_section, sensors.appearance)});
  if (sensors.live()) {
    for (const auto& [key, name] : {std::pair{"ball_detector", &sensors.ball_detector},
                                    std::pair{"goal_detector", &sensors.goal_detector},
                                    std::pair{"ball_position", &sensors.ball_position}})
      if (!name->empty())
        setup.inputs.push_back({std::string("sensors.") + key, io::ResolveSensorPath(*name)});
    setup.inputs.push_back(
        {"sensors.appearance", ResolveAppearance(sensors_section, sensors.appearance)});
  } else {
    setup.inputs.push_back(
        {"sensor_tables.ball_detector", ResolveProjectPath(sensor_paths.ball_detector)});
    setup.inputs.push_back(
        {"sensor_tables.goal_detector", ResolveProjectPath(sensor_paths.goal_detector)});
    setup.inputs.push_back(
        {"sensor_tables.ball_position", ResolveProjectPath(sensor_paths.ball_position)});
  }
  if (setup.name == "bullet" && bullet.ir_source == sim::IrSource::kSamples) {
    auto with_samples = std::make_shared<world::RobotModel>(*setup.model);
    try {
      with_samples->ir = LoadIrSamples(*setup.model->ir, bullet.ir_samples_dir, &setup.inputs);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;  // a malformed sample names its own file and line
      bullet_section.Fail(bullet_section.Has("ir_samples_dir") ? "ir_samples_dir" : "ir_source",
                          e.message());
    }
    setup.model = with_samples;
  }
  config::RandomiseSpec randomise = config::ReadRandomise(root, lut, bullet);
  auto model = setup.model;
  if (!randomise.empty()) {
    // each trial's backend gets its own draws (keys of the other backend's section are inert).
    auto spec = std::make_shared<const config::RandomiseSpec>(std::move(randomise));
    if (setup.name == "lut")
      setup.factory = [lut, model, spec] {
        return MakeRandomisedBackend([lut, model, spec](std::uint64_t seed) {
          sim::LutParams p = lut;
          spec->Apply(seed, &p, nullptr);
          return sim::MakeLutBackend(p, model);
        });
      };
    else
      setup.factory = [bullet, model, spec] {
        return MakeRandomisedBackend([bullet, model, spec](std::uint64_t seed) {
          sim::BulletParams p = bullet;
          spec->Apply(seed, nullptr, &p);
          return sim::MakeBulletBackend(p, model);
        });
      };
  } else if (setup.name == "lut") {
    setup.factory = [lut, model] { return sim::MakeLutBackend(lut, model); };
  } else {
    setup.factory = [bullet, model] { return sim::MakeBulletBackend(bullet, model); };
  }
  // fail now, at load time, rather than in a worker.
  setup.factory();
  return setup;
}

tasks::RobotTaskConfig ReadRobotTaskConfig(ConfigReader& root, const tasks::RobotTaskKind& kind,
                                           BackendSetup* backend,
                                           const std::string& backend_override) {
  tasks::RobotTaskConfig config;
  config.kind = kind;
  std::string controller = "lee";
  root.Read("controller", &controller);
  if (controller != "lee" && controller != "pixel")
    root.Fail("controller",
              fmt::format("unknown controller language '{}' (known: lee, pixel)", controller));
  config.pixel = controller == "pixel";
  if (config.pixel && kind.hierarchical)
    root.Fail("controller", fmt::format("'{}' evolves an arbitrator; pixel-level controllers are "
                                        "primitives (homing, pushing, spiralling, monolithic)",
                                        kind.name));
  *backend = ReadBackendSetup(root, backend_override, config.pixel);
  config.world = backend->world;
  config.backend = backend->name;
  tasks::FitnessParams fitness;
  fitness.task = kind.task;
  fitness.steps = kind.task == tasks::Task::kPushToGoal ? 500 : 200;
  {
    ConfigReader f = root.Child("fitness");
    fitness = ReadFitnessParams(f, fitness);
  }
  {
    if (!root.Has("trials")) root.Fail("trials", "is required");
    ConfigReader t = root.Child("trials", true);
    config.task.trials = ReadTrialSpec(t, config.world, &fitness.steps);
  }
  config.task.fitness = fitness;
  if (kind.hierarchical) {
    std::vector<std::string> children;
    root.Read("children", &children);
    root.Require(children.size() >= 2, "children",
                 "a hierarchical experiment needs at least two primitive files");
    const std::filesystem::path dir = std::filesystem::path(root.file()).parent_path();
    for (std::size_t i = 0; i < children.size(); ++i) {
      const std::string& c = children[i];
      // the one rule for every path in a config (config/project_path.h), children included.
      const std::string path = config::ResolveProjectPath(c);
      if (!io::FileExists(path)) {
        const std::filesystem::path beside = dir / c;
        const bool is_beside = std::filesystem::path(c).is_relative() && !dir.empty() &&
                               io::FileExists(beside.string());
        root.Fail(
            "children",
            fmt::format("no primitive file '{}' (paths in a config are relative to the "
                        "working directory or the project root, not to the config file{})",
                        c, is_beside ? fmt::format(": did you mean '{}'?", beside.string()) : ""));
      }
      tasks::Primitive prim = io::LoadPrimitiveFile(path, std::nullopt, tasks::kMotorTrees);
      root.Require(prim.module != tasks::Module::kPushToGoal && prim.module != tasks::Module::kRoot,
                   "children", fmt::format("{}: an arbitrator cannot be a child here", c));
      root.Require(!prim.pixel, "children",
                   fmt::format("{}: a pixel-level primitive cannot be arbitrated here", c));
      backend->inputs.push_back({fmt::format("children[{}]", i), path});
      config.children.push_back(std::move(prim));
    }
  } else {
    root.Require(
        !root.Has("children"), "children",
        fmt::format("only hierarchical tasks take children ('{}' evolves a primitive)", kind.name));
  }
  ConfigReader gp_section = root.Child("gp");
  config.gp = ReadGpParams(gp_section);
  return config;
}

std::unique_ptr<tasks::RobotExperiment> MakeRobotExperimentWith(ConfigReader& root,
                                                                const std::string& backend_override,
                                                                std::vector<InputFile>* inputs) {
  std::string task;
  root.ReadRequired("task", &task);
  const tasks::RobotTaskKind* kind = tasks::FindRobotTaskKind(task);
  if (!kind) root.Fail("task", fmt::format("'{}' is not a robot task", task));
  BackendSetup backend;
  tasks::RobotTaskConfig config = ReadRobotTaskConfig(root, *kind, &backend, backend_override);
  if (inputs) *inputs = backend.inputs;
  return std::make_unique<tasks::RobotExperiment>(std::move(config), backend.factory,
                                                  &io::BestTrajectoryFiles);
}

std::unique_ptr<tasks::Experiment> MakeRobotExperiment(ConfigReader& root) {
  return MakeRobotExperimentWith(root, "");
}

tasks::Primitive LoadController(const std::string& path, const tasks::RobotTaskConfig& config,
                                std::string* warning) {
  warning->clear();
  const int trees = config.kind.hierarchical
                        ? tasks::ArbitratorTrees(static_cast<int>(config.children.size()))
                        : tasks::kMotorTrees;
  tasks::Primitive controller =
      io::LoadPrimitiveFile(path, config.kind.module, trees, config.pixel);
  if (!config.kind.hierarchical) return controller;
  if (!tasks::CheckRecordedChildren(controller, config.children)) {
    std::string children;
    for (const std::string& line : tasks::FormatChildRecords(config.children))
      children += (children.empty() ? "" : "; ") + line;
    *warning = fmt::format(
        "{} records no children (written before controller files recorded them): running it "
        "over the config's children, unchecked ({})",
        path, children);
  }
  return controller;
}

}  // namespace evoball::app
