#include "io/task_config.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "io/bullet_config.h"
#include "io/files.h"
#include "io/gp_config.h"
#include "io/lut_config.h"
#include "io/render_config.h"
#include "io/sensor_source_config.h"
#include "io/sensor_tables.h"
#include "io/trajectory.h"
#include "io/world_config.h"
#include "sim/bullet/factory.h"
#include "sim/lut/factory.h"
#include "world/sensor_characterisation.h"

namespace evoball::io {
namespace {

/// Reads one start: robot x_m, y_m, heading_deg; ball absolute (ball_x_m, ball_y_m), relative
/// (ball_distance_m, ball_bearing_deg), or the trials' default ball.
world::TrialStart ReadStart(ConfigReader& s, const world::WorldParams& world, Vec2 default_ball) {
  world::TrialStart start;
  double x = 0, y = 0, heading_deg = 0;
  s.ReadRequired("x_m", &x);
  s.ReadRequired("y_m", &y);
  s.Read("heading_deg", &heading_deg);
  start.robot = {x, y, WrapAngle(DegToRad(heading_deg))};
  const bool absolute = s.Has("ball_x_m") || s.Has("ball_y_m");
  const bool relative = s.Has("ball_distance_m") || s.Has("ball_bearing_deg");
  if (absolute && relative)
    s.Fail("ball_distance_m",
           "give the ball either as ball_x_m/ball_y_m or as "
           "ball_distance_m/ball_bearing_deg, not both");
  start.ball = default_ball;
  if (absolute) {
    double bx = default_ball.x(), by = default_ball.y();
    s.ReadRequired("ball_x_m", &bx);
    s.ReadRequired("ball_y_m", &by);
    start.ball = {bx, by};
  } else if (relative) {
    double d = 0, bearing_deg = 0;
    s.ReadRequired("ball_distance_m", &d);
    s.Read("ball_bearing_deg", &bearing_deg);
    const double a = start.robot.theta + DegToRad(bearing_deg);
    start.ball = start.robot.Position() + d * Vec2(std::cos(a), std::sin(a));
  }
  bool has_ball = true;
  s.Read("has_ball", &has_ball);
  start.has_ball = has_ball;
  const double L = world.pitch.length_m, W = world.pitch.width_m;
  const double r = world.robot.radius_m, br = world.ball.radius_m;
  s.Require(x >= r && x <= L - r, "x_m",
            fmt::format("robot x {} m is outside the pitch (must be in [{}, {}] m for a {} m "
                        "robot radius)",
                        x, r, L - r, r));
  s.Require(y >= r && y <= W - r, "y_m",
            fmt::format("robot y {} m is outside the pitch (must be in [{}, {}] m)", y, r, W - r));
  if (start.has_ball) {
    const char* key = relative ? "ball_distance_m" : absolute ? "ball_x_m" : "x_m";
    s.Require(start.ball.x() >= br && start.ball.x() <= L - br && start.ball.y() >= br &&
                  start.ball.y() <= W - br,
              key,
              fmt::format("ball at ({:.4f}, {:.4f}) m is outside the pitch", start.ball.x(),
                          start.ball.y()));
    const double sep = (start.ball - start.robot.Position()).norm();
    s.Require(sep >= r + br - 1e-9, key,
              fmt::format("ball centre {:.4f} m from the robot centre overlaps the robot (needs "
                          ">= {:.4f} m)",
                          sep, r + br));
  }
  s.Finish();
  return start;
}

}  // namespace

BackendSetup ReadBackendSetup(ConfigReader& root, const std::string& backend_override) {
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
  const SensorSourceConfig sensors = ReadSensorSourceConfig(sensors_section);
  TablePaths tables;
  if (root.Has("tables")) {
    ConfigReader t = root.Child("tables");
    tables = ReadTablePaths(t);
  }
  SensorTablePaths sensor_paths;
  if (root.Has("sensor_tables")) {
    ConfigReader t = root.Child("sensor_tables");
    sensor_paths = ReadSensorTablePaths(t);
  }
  ConfigReader lut_section = root.Child("lut");
  const sim::LutParams lut = ReadLutParams(lut_section);
  ConfigReader bullet_section = root.Child("bullet");
  const sim::BulletParams bullet = ReadBulletParams(bullet_section);
  setup.model = MakeRobotModel(
      setup.world, tables,
      sensors.live()
          ? MakeLiveSensorFactoryFromConfig(sensors, camera, setup.world, sensors_section)
          : world::MakeCharacterisedSensorFactory(LoadSensorCharacterisation(sensor_paths)));
  auto model = setup.model;
  if (setup.name == "lut")
    setup.factory = [lut, model] { return sim::MakeLutBackend(lut, model); };
  else
    setup.factory = [bullet, model] { return sim::MakeBulletBackend(bullet, model); };
  // fail now, at load time, rather than in a worker.
  setup.factory();
  return setup;
}

tasks::TrialSpec ReadTrialSpec(ConfigReader& section, const world::WorldParams& world, int* steps) {
  tasks::TrialSpec spec;
  section.Read("steps", steps);
  section.Require(*steps >= 1 && *steps <= 1000000, "steps", "must be in [1, 1000000]");
  section.Read("repeats", &spec.repeats);
  section.Require(spec.repeats >= 1 && spec.repeats <= 10000, "repeats", "must be in [1, 10000]");
  std::string combination = std::string(tasks::CombinationName(spec.combination));
  section.Read("combination", &combination);
  const auto c = tasks::ParseCombination(combination);
  section.Require(
      c.has_value(), "combination",
      fmt::format("unknown combination '{}' (known: mean, min, median, mean_of_min)", combination));
  spec.combination = *c;
  section.Read("select_candidates", &spec.select_candidates);
  section.Require(spec.select_candidates >= 0 && spec.select_candidates <= 100000,
                  "select_candidates", "must be in [0, 100000] (0: no re-evaluation)");
  section.Read("select_repeats", &spec.select_repeats);
  section.Require(spec.select_repeats >= 1 && spec.select_repeats <= 10000, "select_repeats",
                  "must be in [1, 10000]");
  Vec2 ball = world.pitch.CentreSpot();
  std::vector<double> ball_m;
  section.Read("ball_m", &ball_m);
  if (!ball_m.empty()) {
    section.Require(ball_m.size() == 2, "ball_m", "must be [x, y] in metres");
    ball = {ball_m[0], ball_m[1]};
  }
  if (!section.Has("starts")) section.Fail("starts", "is required (a list of start states)");
  for (ConfigReader& s : section.ChildList("starts"))
    spec.starts.push_back(ReadStart(s, world, ball));
  section.Require(!spec.starts.empty(), "starts", "needs at least one start state");
  section.Finish();
  return spec;
}

tasks::FitnessParams ReadFitnessParams(ConfigReader& s, const tasks::FitnessParams& defaults) {
  tasks::FitnessParams p = defaults;
  s.ReadPositive("tau_m", &p.tau_m);
  s.Read("alpha", &p.alpha);
  s.Read("beta", &p.beta);
  s.Read("gamma", &p.gamma);
  s.Read("wall_bonus", &p.wall_bonus);
  s.Read("sectors", &p.sectors);
  s.Require(p.sectors >= 1 && p.sectors <= 64, "sectors", "must be in [1, 64]");
  s.Read("limit_threshold", &p.limit_threshold);
  s.Require(p.limit_threshold >= 0.0 && p.limit_threshold <= 1.0, "limit_threshold",
            "must be in [0, 1] (IR readings are normalised)");
  s.Read("visit_max_distance_m", &p.visit_max_distance_m);
  s.ReadPositive("goal_scale_m", &p.goal_scale_m);
  s.Finish();
  return p;
}

tasks::Primitive LoadPrimitiveFile(const std::string& path,
                                   std::optional<tasks::Module> expected_module,
                                   int expected_trees) {
  return tasks::ParsePrimitive(ReadFile(path), path, expected_module, expected_trees);
}

tasks::RobotTaskConfig ReadRobotTaskConfig(ConfigReader& root, const tasks::RobotTaskKind& kind,
                                           BackendSetup* backend,
                                           const std::string& backend_override) {
  tasks::RobotTaskConfig config;
  config.kind = kind;
  *backend = ReadBackendSetup(root, backend_override);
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
    for (const std::string& c : children) {
      std::filesystem::path p(c);
      if (p.is_relative()) p = dir / p;
      tasks::Primitive prim = LoadPrimitiveFile(p.string(), std::nullopt, tasks::kMotorTrees);
      root.Require(prim.module != tasks::Module::kPushToGoal && prim.module != tasks::Module::kRoot,
                   "children", fmt::format("{}: an arbitrator cannot be a child here", c));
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

std::unique_ptr<tasks::RobotExperiment> MakeRobotExperimentWith(
    ConfigReader& root, const std::string& backend_override) {
  std::string task;
  root.ReadRequired("task", &task);
  const tasks::RobotTaskKind* kind = tasks::FindRobotTaskKind(task);
  if (!kind) root.Fail("task", fmt::format("'{}' is not a robot task", task));
  BackendSetup backend;
  tasks::RobotTaskConfig config = ReadRobotTaskConfig(root, *kind, &backend, backend_override);
  return std::make_unique<tasks::RobotExperiment>(std::move(config), backend.factory,
                                                  &BestTrajectoryFiles);
}

std::unique_ptr<tasks::Experiment> MakeRobotExperiment(ConfigReader& root) {
  return MakeRobotExperimentWith(root, "");
}

}  // namespace evoball::io
