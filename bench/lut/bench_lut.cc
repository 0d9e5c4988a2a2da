// lut backend benchmarks: control steps per second on one core for (a) the plain scene (robot,
// ball, walls; IR only; a trivial reactive controller) and (b) the same with the characterised
// virtual sensors on; plus the IR and odometry kernels alone. Run from the project root (the
// all-sensors case reads data/). Quote medians of --benchmark_repetitions=5.

#include <benchmark/benchmark.h>

#include <memory>

#include "app/backend_setup.h"
#include "bench/support/plain_scene.h"
#include "config/lut_config.h"
#include "io/sensor_tables.h"
#include "sim/lut/calibration.h"
#include "sim/lut/factory.h"
#include "world/ir_model.h"
#include "world/odometry_model.h"
#include "world/sensor_characterisation.h"

namespace evoball {
namespace {

std::shared_ptr<const world::RobotModel> PlainModel() {
  static const std::shared_ptr<const world::RobotModel> m =
      app::MakeRobotModel(world::WorldParams{}, config::TablePaths{}, {});
  return m;
}

std::shared_ptr<const world::RobotModel> SensorModel() {
  static const std::shared_ptr<const world::RobotModel> m = [] {
    return app::MakeRobotModel(
        world::WorldParams{}, config::TablePaths{},
        world::MakeCharacterisedSensorFactory(io::LoadSensorCharacterisation({})));
  }();
  return m;
}

void BM_LutPlainScene(benchmark::State& state) {
  auto backend = sim::MakeLutBackend(sim::LutParams{}, PlainModel());
  const std::int64_t chunk = 10000;
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(bench::RunScene(*backend, chunk, seed++));
  state.SetItemsProcessed(state.iterations() * chunk);
}
BENCHMARK(BM_LutPlainScene)->Unit(benchmark::kMillisecond);

void BM_LutAllSensors(benchmark::State& state) {
  auto backend = sim::MakeLutBackend(sim::LutParams{}, SensorModel());
  const std::int64_t chunk = 10000;
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(bench::RunScene(*backend, chunk, seed++));
  state.SetItemsProcessed(state.iterations() * chunk);
}
BENCHMARK(BM_LutAllSensors)->Unit(benchmark::kMillisecond);

void BM_ComputeIrNoisy(benchmark::State& state) {
  const auto m = PlainModel();
  Rng rng(1);
  std::array<double, world::kNumIr> out{};
  const Vec2 ball{0.45, 0.4};
  double x = 0.1;
  for (auto _ : state) {
    x = x > 0.7 ? 0.1 : x + 0.001;
    world::ComputeIr(*m->ir, m->params, {x, 0.35, x * 3}, &ball, &rng, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ComputeIrNoisy);

void BM_SampleMotion(benchmark::State& state) {
  const auto m = PlainModel();
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    k = (k + 1) & 63;
    benchmark::DoNotOptimize(world::SampleMotion(*m->odometry, {k >> 3, k & 7}, 0.053, rng));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleMotion);

}  // namespace
}  // namespace evoball

BENCHMARK_MAIN();
