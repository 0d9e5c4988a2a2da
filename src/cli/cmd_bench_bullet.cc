// `evoball bench bullet`: the bullet backend's robustness run (random controllers from random
// starts; no NaN, nothing outside the pitch or below the floor, no penetration beyond 1 mm) and
// its speed in control steps per second per core, free and with contacts. Exit status 0 when every
// trial passed, 1 otherwise, 2 on bad input.

#include <fmt/core.h>

#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/backend_setup.h"
#include "bench/support/bullet_robustness.h"
#include "bench/support/synthetic_model.h"
#include "cli/command.h"
#include "config/bullet_config.h"
#include "config/config_reader.h"
#include "config/lut_config.h"
#include "config/project_path.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "io/files.h"
#include "sim/bullet/factory.h"
#include "world/model.h"

namespace evoball::cli {
namespace {

struct BenchBulletOptions {
  int trials = 10000;
  int steps = 50;
  int threads = 1;
  std::uint64_t seed = 1;
  int speed_steps = 2000;
  std::string config;
  std::vector<std::string> sets;
  std::string tables = "auto";
};

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WallSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The bullet parameters of --config's `bullet:` section (if any) after the --set overrides.
sim::BulletParams LoadParams(const BenchBulletOptions& o) {
  config::ConfigReader root = o.config.empty() ? config::ConfigReader::FromString("{}", "--set")
                                               : config::ConfigReader::FromFile(o.config);
  for (const std::string& s : o.sets) root.ApplyOverride(s);
  if (!root.Has("bullet")) return sim::BulletParams{};
  config::ConfigReader section = root.Child("bullet");
  return config::ReadBulletParams(section);
}

std::shared_ptr<const world::RobotModel> LoadModel(const BenchBulletOptions& o,
                                                   std::string* which) {
  config::TablePaths paths;
  for (std::string* p : {&paths.ir_wall, &paths.ir_ball, &paths.ir_noise, &paths.odometry})
    *p = config::ResolveProjectPath(*p);
  const bool measured_present =
      std::filesystem::exists(paths.ir_wall) && std::filesystem::exists(paths.ir_ball) &&
      std::filesystem::exists(paths.ir_noise) && std::filesystem::exists(paths.odometry);
  if (o.tables == "measured" || (o.tables == "auto" && measured_present)) {
    *which = "measured (" + paths.ir_wall + ", " + paths.ir_ball + ", " + paths.ir_noise + ", " +
             paths.odometry + ")";
    return app::MakeRobotModel(world::WorldParams{}, paths, {});
  }
  *which = "synthetic (bench/support/synthetic_model.h; the measured tables are not installed)";
  if (o.tables == "synthetic") *which = "synthetic (bench/support/synthetic_model.h)";
  return bench::MakeSyntheticModel();
}

// Control steps per CPU second of one scenario run for n steps.
double StepsPerCpuSecond(world::Backend& b, const world::TrialStart& start, world::MotorCommand cmd,
                         int n, int reset_every, int* contact_steps) {
  b.Reset(start, 1);
  *contact_steps = 0;
  const double t0 = CpuSeconds();
  for (int i = 0; i < n; ++i) {
    if (b.observation().step >= reset_every) b.Reset(start, 1);
    b.Step(cmd);
    const world::Contacts& c = b.observation().contacts;
    *contact_steps += c.robot_ball || c.ball_wall || c.robot_wall;
  }
  return n / (CpuSeconds() - t0);
}

void Run(const BenchBulletOptions& o, int* exit_status) {
  CheckThreadCount(o.threads, "--threads");
  const sim::BulletParams params = LoadParams(o);
  std::string which;
  const auto model = LoadModel(o, &which);
  fmt::print("bullet robustness: {} trials x {} steps, seed {}, {} thread(s), tables {}\n",
             o.trials, o.steps, o.seed, o.threads, which);
  bench::RobustnessOptions ro;
  ro.trials = o.trials;
  ro.steps = o.steps;
  ro.seed = o.seed;
  ro.threads = o.threads;
  const double c0 = CpuSeconds(), w0 = WallSeconds();
  const bench::RobustnessReport r = bench::RunRobustness(params, model, ro);
  const double cpu = CpuSeconds() - c0, wall = WallSeconds() - w0;
  fmt::print("  control steps      {} ({} physics substeps)\n", r.steps, r.substeps);
  fmt::print("  numeric errors     {}\n", r.numeric_errors);
  fmt::print("  outside the pitch  {}\n", r.outside_pitch);
  fmt::print("  below the floor    {}\n", r.below_floor);
  fmt::print("  penetration > {:g} mm  {}\n", 1e3 * ro.penetration_limit_m, r.too_deep);
  fmt::print("  max penetration    {:.3f} mm\n", 1e3 * r.max_penetration_m);
  fmt::print("  ball centre height {:.3f} .. {:.3f} mm (radius {:.1f} mm)\n", 1e3 * r.min_ball_z_m,
             1e3 * r.max_ball_z_m, 1e3 * model->params.ball.radius_m);
  fmt::print("  robot-wall ends {}, robot-ball contacts {}, ball-wall contacts {}, goals {}\n",
             r.robot_wall_ends, r.robot_ball_contacts, r.ball_wall_contacts, r.goals);
  fmt::print("  result hash        {:016x}\n", r.hash);
  fmt::print("  speed              {:.0f} control steps per CPU second ({:.0f} per wall second)\n",
             r.steps / cpu, r.steps / wall);

  if (o.speed_steps > 0) {
    sim::BulletParams pp = params;
    pp.mode = sim::BulletMode::kPhysics;
    auto b = sim::MakeBulletBackend(pp, model);
    int contacts = 0;
    world::TrialStart free_start;
    free_start.robot = {0.4, 0.35, 0.0};
    free_start.ball = {0.1, 0.1};
    const double free_rate =
        StepsPerCpuSecond(*b, free_start, {7, 5}, o.speed_steps, 200, &contacts);
    fmt::print(
        "  free driving       {:.0f} control steps per CPU second ({} steps with contacts)\n",
        free_rate, contacts);
    world::TrialStart pin;
    pin.robot = {0.66, 0.56, 0.785398};
    pin.ball = {0.72, 0.62};
    const double pin_rate = StepsPerCpuSecond(*b, pin, {7, 7}, o.speed_steps, 20, &contacts);
    fmt::print(
        "  ball pinned        {:.0f} control steps per CPU second ({}/{} steps with "
        "contacts)\n",
        pin_rate, contacts, o.speed_steps);
    fmt::print("  real time factor   {:.0f}x (free), {:.0f}x (pinned) at {:g} s per step\n",
               free_rate * model->params.robot.control_step_s,
               pin_rate * model->params.robot.control_step_s, model->params.robot.control_step_s);
  }
  fmt::print("{}\n", r.ok() ? "PASS" : "FAIL");
  *exit_status = r.ok() ? 0 : 1;
}

EVOBALL_REGISTER_COMMAND(72, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks and robustness runs");
  CLI::App* sub = bench->add_subcommand(
      "bullet", "Bullet backend: robustness of random trials, control steps per second");
  auto opt = std::make_shared<BenchBulletOptions>();
  sub->add_option("--trials", opt->trials, "random trials (default 10000)")->check(NonNegative());
  sub->add_option("--steps", opt->steps, "control steps per trial (default 50)")
      ->check(NonNegative());
  sub->add_option("--threads", opt->threads, "worker threads (default 1)")->check(Positive());
  sub->add_option("--seed", opt->seed, "run seed (default 1)")->check(Unsigned64());
  sub->add_option("--speed-steps", opt->speed_steps,
                  "steps of each speed scenario, 0 to skip (default 2000)")
      ->check(NonNegative());
  sub->add_option("--config", opt->config, "a YAML file whose `bullet:` section is used");
  sub->add_option("--set", opt->sets, "override, e.g. --set bullet.substep_hz=480");
  sub->add_option("--tables", opt->tables,
                  "auto (measured data/ tables when present), measured or synthetic")
      ->check(CLI::IsMember({"auto", "measured", "synthetic"}));
  sub->final_callback([opt, exit_status] { Run(*opt, exit_status); });
});

}  // namespace
}  // namespace evoball::cli
