// `evoball bench tasks`: the robot-task speed figures on one core: control
// steps per second of a GP controller with every sensor on, of the plain scene (IR only, a
// trivial reactive controller), and seconds per whole ball-homing evolution (median of runs).
// bench/tasks/bench_tasks.cc measures the same with Google Benchmark.

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "app/backend_setup.h"
#include "bench/support/plain_scene.h"
#include "cli/command.h"
#include "config/config_reader.h"
#include "config/lut_config.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "core/rng.h"
#include "core/statistics.h"
#include "gp/evolution.h"
#include "gp/operators.h"
#include "sim/lut/factory.h"
#include "tasks/controller.h"
#include "tasks/robot_experiment.h"

namespace evoball::cli {
namespace {

struct BenchTasksOptions {
  std::string config = "configs/ball_homing.yaml";
  double steps = 2e6;
  int runs = 3;
  int repetitions = 5;
};

/// CPU time of the calling thread, s: the figures are per core even on a loaded machine.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Steps per second of controller on backend, restarting trials at 200 steps or termination.
double StepsPerSecond(world::Backend& backend, tasks::Controller& controller,
                      const world::TrialStart& start, std::int64_t steps) {
  std::uint64_t trial = 0;
  backend.Reset(start, DeriveSeed(1, {trial}));
  for (int i = 0; i < 1000; ++i) backend.Step(controller.Act(backend.observation()));  // warm up
  const double t0 = ThreadCpuSeconds();
  for (std::int64_t i = 0; i < steps; ++i) {
    const world::Observation& obs = backend.observation();
    if (obs.termination != world::Termination::kNone || obs.step >= 200)
      backend.Reset(start, DeriveSeed(1, {++trial}));
    backend.Step(controller.Act(backend.observation()));
  }
  return static_cast<double>(steps) / (ThreadCpuSeconds() - t0);
}

std::unique_ptr<tasks::RobotExperiment> Load(const std::string& path) {
  config::ConfigReader root = config::ConfigReader::FromFile(path);
  auto exp = app::MakeRobotExperimentWith(root, "lut");
  config::ReadRunConfig(root);
  root.Finish();
  return exp;
}

int RunBenchTasks(const BenchTasksOptions& o) {
  const auto steps = static_cast<std::int64_t>(o.steps);
  auto exp = Load(o.config);
  const world::TrialStart start = exp->config().task.trials.starts[0];

  // GP controllers, all sensors on (IR and odometry noise, characterised virtual sensors): a
  // random grow tree of depth 8 (348 nodes, larger than any evolved best-of-run) and of depth 5
  // (88 nodes, about the size of the largest evolved ones, 18-94 nodes).
  config::ConfigReader root = config::ConfigReader::FromFile(o.config);
  app::BackendSetup setup = app::ReadBackendSetup(root, "lut");
  auto backend = setup.factory();
  std::vector<int> sizes;
  std::vector<double> gp_medians;
  for (int depth : {8, 5}) {
    Rng rng(42);
    auto individual = std::make_shared<gp::Individual>(
        gp::GenerateIndividual(*exp->primitives(), depth, false, rng));
    tasks::GpController gp_controller(individual, exp->config().kind.module);
    std::vector<double> gp_rates;
    for (int r = 0; r < o.repetitions; ++r)
      gp_rates.push_back(StepsPerSecond(*backend, gp_controller, start, steps));
    sizes.push_back(individual->Size());
    gp_medians.push_back(Median(gp_rates));
  }

  // the plain scene: IR only, no virtual sensors, a reactive controller.
  auto plain_model = app::MakeRobotModel(setup.world, config::TablePaths{}, {});
  auto plain = sim::MakeLutBackend(sim::LutParams{}, plain_model);
  bench::ReactiveController reactive;
  world::TrialStart open = start;
  open.robot = {0.2, 0.2, 0.3};
  std::vector<double> plain_rates;
  for (int r = 0; r < o.repetitions; ++r)
    plain_rates.push_back(StepsPerSecond(*plain, reactive, open, steps));

  // whole homing runs, one thread.
  std::vector<double> run_seconds;
  std::vector<double> best;
  for (int r = 0; r < o.runs; ++r) {
    auto run_exp = Load(o.config);
    const double t0 = ThreadCpuSeconds();
    gp::Evolution evo(run_exp->gp_params(), run_exp->primitives(), run_exp->MakeFitness(1), nullptr,
                      static_cast<std::uint64_t>(r + 1));
    evo.Initialise();
    while (!evo.Done()) evo.RunGeneration();
    run_seconds.push_back(ThreadCpuSeconds() - t0);
    best.push_back(evo.Best().fitness);
  }

  fmt::print("evoball bench tasks ({}; one thread, thread CPU time; medians of {} repetitions)\n",
             o.config, o.repetitions);
  for (std::size_t k = 0; k < sizes.size(); ++k)
    fmt::print("  GP controller ({} nodes), all sensors on: {:.3g} control steps/s\n", sizes[k],
               gp_medians[k]);
  fmt::print("  plain scene, IR only, reactive controller: {:.3g} control steps/s\n",
             Median(plain_rates));
  fmt::print("  whole {} run (seeds 1..{}): median {:.2f} CPU s per run (best fitness", exp->name(),
             o.runs, Median(run_seconds));
  for (double b : best) fmt::print(" {:.1f}", b);
  fmt::print(")\n");
  return 0;
}

EVOBALL_REGISTER_COMMAND(910, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks");
  auto opts = std::make_shared<BenchTasksOptions>();
  CLI::App* sub = bench->add_subcommand(
      "tasks", "Control steps/s (GP controller, plain scene) and seconds per homing run");
  sub->add_option("--config", opts->config, "Robot-task config (default configs/ball_homing.yaml)");
  sub->add_option("--steps", opts->steps, "Control steps per throughput measurement")
      ->check(Positive());
  sub->add_option("--runs", opts->runs, "Whole evolutions to time")->check(Positive());
  sub->add_option("--repetitions", opts->repetitions, "Repetitions of each throughput figure")
      ->check(Positive());
  sub->final_callback([opts, exit_status] { *exit_status = RunBenchTasks(*opts); });
});

}  // namespace
}  // namespace evoball::cli
