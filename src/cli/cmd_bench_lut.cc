// `evoball bench lut`: control steps per second of the lut backend on one core, for the plain
// scene (robot, ball, walls; IR only; a trivial reactive controller) and with the characterised
// virtual sensors on. Prints the median of --repetitions runs.

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/backend_setup.h"
#include "cli/command.h"
#include "config/lut_config.h"
#include "core/error.h"
#include "core/statistics.h"
#include "io/sensor_tables.h"
#include "sim/lut/factory.h"
#include "sim/lut/scene_bench.h"
#include "world/sensor_characterisation.h"

namespace evoball::cli {
namespace {

struct BenchOptions {
  std::int64_t steps = 2000000;
  int repetitions = 5;
};

double MedianStepsPerSecond(world::Backend& backend, const BenchOptions& o) {
  std::vector<double> rates;
  double sink = 0.0;
  sim::RunScene(backend, 10000, 99);  // warm-up
  for (int r = 0; r < o.repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    sink += sim::RunScene(backend, o.steps, 1 + 1000 * static_cast<std::uint64_t>(r));
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    rates.push_back(static_cast<double>(o.steps) / dt.count());
  }
  if (sink == 12345.678) fmt::print(" ");  // keeps the runs observable
  return Median(rates);
}

EVOBALL_REGISTER_COMMAND(210, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks");
  CLI::App* sub = bench->add_subcommand("lut", "lut backend control steps per second, one core");
  auto o = std::make_shared<BenchOptions>();
  sub->add_option("--steps", o->steps, "control steps per repetition")->capture_default_str();
  sub->add_option("--repetitions", o->repetitions, "repetitions (the median is printed)")
      ->capture_default_str();
  sub->final_callback([o, exit_status] {
    if (o->steps < 1) throw InputError("", 0, "--steps", "must be >= 1");
    if (o->repetitions < 1) throw InputError("", 0, "--repetitions", "must be >= 1");
    const world::WorldParams world;
    auto plain = app::MakeRobotModel(world, config::TablePaths{}, {});
    auto sensed = app::MakeRobotModel(
        world, config::TablePaths{},
        world::MakeCharacterisedSensorFactory(io::LoadSensorCharacterisation({})));
    auto a = sim::MakeLutBackend(sim::LutParams{}, plain);
    const double plain_rate = MedianStepsPerSecond(*a, *o);
    fmt::print("lut plain scene (IR only, reactive controller): {:.3g} steps/s (median of {})\n",
               plain_rate, o->repetitions);
    auto b = sim::MakeLutBackend(sim::LutParams{}, sensed);
    const double sensed_rate = MedianStepsPerSecond(*b, *o);
    fmt::print(
        "lut all sensors (IR + characterised virtual sensors): {:.3g} steps/s (median of "
        "{})\n",
        sensed_rate, o->repetitions);
    *exit_status = 0;
  });
});

}  // namespace
}  // namespace evoball::cli
