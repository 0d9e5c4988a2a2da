// Robot-task benchmarks on one core, the Google Benchmark twin of
// `evoball bench tasks`: control steps per second of (a) a GP controller with every sensor on
// (the homing config's lut backend: IR and odometry noise, characterised virtual sensors),
// (b) the plain scene (one robot, the ball, the walls, IR only, a trivial reactive controller),
// and (c) the CPU seconds of a whole ball-homing evolution. Run from the project root; quote
// medians of --benchmark_repetitions=5.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <string>

#include "app/backend_setup.h"
#include "bench/support/plain_scene.h"
#include "config/config_reader.h"
#include "config/lut_config.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "core/rng.h"
#include "gp/evolution.h"
#include "gp/operators.h"
#include "sim/lut/factory.h"
#include "tasks/controller.h"
#include "tasks/robot_experiment.h"

namespace evoball {
namespace {

const std::string kHomingConfig = std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml";

std::unique_ptr<tasks::RobotExperiment> LoadHoming() {
  config::ConfigReader root = config::ConfigReader::FromFile(kHomingConfig);
  auto exp = app::MakeRobotExperimentWith(root, "lut");
  config::ReadRunConfig(root);
  root.Finish();
  return exp;
}

/// Runs steps control steps, restarting a trial after 200 steps or on termination.
void Run(world::Backend& backend, tasks::Controller& controller, const world::TrialStart& start,
         std::int64_t steps, std::uint64_t* trial) {
  for (std::int64_t i = 0; i < steps; ++i) {
    const world::Observation& obs = backend.observation();
    if (obs.termination != world::Termination::kNone || obs.step >= 200)
      backend.Reset(start, DeriveSeed(1, {++*trial}));
    backend.Step(controller.Act(backend.observation()));
  }
}

/// GP controller, all sensors on. range(0): depth of the random tree (grow), 8 gives the
/// 348-node controller `evoball bench tasks` uses.
void BM_GpControllerAllSensors(benchmark::State& state) {
  auto exp = LoadHoming();
  Rng rng(42);
  auto individual = std::make_shared<gp::Individual>(
      gp::GenerateIndividual(*exp->primitives(), static_cast<int>(state.range(0)), false, rng));
  tasks::GpController controller(individual, exp->config().kind.module);
  config::ConfigReader root = config::ConfigReader::FromFile(kHomingConfig);
  app::BackendSetup setup = app::ReadBackendSetup(root, "lut");
  auto backend = setup.factory();
  const world::TrialStart start = exp->config().task.trials.starts[0];
  std::uint64_t trial = 0;
  backend->Reset(start, DeriveSeed(1, {trial}));
  Run(*backend, controller, start, 1000, &trial);  // warm up
  constexpr std::int64_t kChunk = 10000;
  for (auto _ : state) Run(*backend, controller, start, kChunk, &trial);
  state.SetItemsProcessed(state.iterations() * kChunk);
  state.counters["nodes"] = static_cast<double>(individual->Size());
}
BENCHMARK(BM_GpControllerAllSensors)->Arg(8)->Arg(5)->Unit(benchmark::kMillisecond);

/// The plain scene: IR only (no virtual sensors), the reactive controller.
void BM_PlainSceneReactive(benchmark::State& state) {
  auto model = app::MakeRobotModel(world::WorldParams{}, config::TablePaths{}, {});
  auto backend = sim::MakeLutBackend(sim::LutParams{}, model);
  bench::ReactiveController controller;
  world::TrialStart start;
  start.robot = {0.2, 0.2, 0.3};
  start.ball = {0.4, 0.35};
  std::uint64_t trial = 0;
  backend->Reset(start, DeriveSeed(1, {trial}));
  Run(*backend, controller, start, 1000, &trial);
  constexpr std::int64_t kChunk = 10000;
  for (auto _ : state) Run(*backend, controller, start, kChunk, &trial);
  state.SetItemsProcessed(state.iterations() * kChunk);
}
BENCHMARK(BM_PlainSceneReactive)->Unit(benchmark::kMillisecond);

/// One whole ball-homing evolution (configs/ball_homing.yaml, one thread, run seed 1).
void BM_HomingRun(benchmark::State& state) {
  double best = 0.0;
  for (auto _ : state) {
    auto exp = LoadHoming();
    gp::Evolution evo(exp->gp_params(), exp->primitives(), exp->MakeFitness(1), nullptr, 1);
    evo.Initialise();
    while (!evo.Done()) evo.RunGeneration();
    best = evo.Best().fitness;
  }
  state.counters["best_fitness"] = best;
}
BENCHMARK(BM_HomingRun)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime();

}  // namespace
}  // namespace evoball

BENCHMARK_MAIN();
