// `evoball bench gp`: the GP engine's speed on one core, from a
// self-timed loop (median of repetitions): controller evaluations/s of a 90-node 6-tree
// controller on one sensor vector, and classifier node evaluations/s over a batch of 1,000
// 32-pixel images. bench/gp/gp_bench.cc measures the same with Google Benchmark.

#include <fmt/core.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "bench/support/gp_workloads.h"
#include "cli/command.h"
#include "core/statistics.h"
#include "gp/languages.h"

namespace evoball::cli {
namespace {

struct BenchGpOptions {
  int repetitions = 5;
  double seconds = 0.5;
  int images = 1000;
};

// CPU time of the calling thread, s: the figure is per core even on a busy machine.
double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WallSeconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Rate {
  double cpu;   // per CPU second of this thread
  double wall;  // per wall second
};

// Repeats work (returning the units it did) for about `seconds`, `repetitions` times.
template <class F>
Rate Measure(const BenchGpOptions& o, F work) {
  std::vector<double> cpu, wall;
  work();  // warm-up: workspaces, caches
  for (int r = 0; r < o.repetitions; ++r) {
    double units = 0;
    const double c0 = ThreadSeconds(), w0 = WallSeconds();
    double c1 = c0;
    while (c1 - c0 < o.seconds) {
      units += work();
      c1 = ThreadSeconds();
    }
    cpu.push_back(units / (c1 - c0));
    wall.push_back(units / (WallSeconds() - w0));
  }
  return {Median(cpu), Median(wall)};
}

int RunBenchGp(const BenchGpOptions& o) {
  const bench::ControllerWorkload cw = bench::MakeControllerWorkload();
  std::vector<double> sensors = cw.sensors;
  volatile std::uint32_t sink = 0;
  const Rate controller = Measure(o, [&] {
    std::uint32_t acc = 0;
    for (int i = 0; i < 100000; ++i) {
      sensors[i % 9] = (i & 1023) * (1.0 / 1024.0);  // vary the input so no result is reused
      acc += gp::EvaluateControllerBits(cw.controller, sensors.data());
    }
    sink = sink + acc;
    return 100000.0;
  });
  const bench::ClassifierWorkload kw = bench::MakeClassifierWorkload(20, o.images);
  gp::ClassifierWorkspace ws;
  std::vector<float> out(kw.batch.count);
  const Rate classifier = Measure(o, [&] {
    for (const gp::Tree& t : kw.trees) gp::EvaluateClassifierBatch(t, kw.batch, out.data(), ws);
    sink = sink + static_cast<std::uint32_t>(out[0] > 0);
    return static_cast<double>(kw.nodes) * kw.batch.count;
  });
  fmt::print("evoball bench gp (one thread; medians of {} repetitions of {:.2g} s CPU)\n",
             o.repetitions, o.seconds);
  fmt::print(
      "  controller ({} nodes, 6 trees, 9 sensors): {:.3g} evaluations/s per core "
      "(target 5e6; wall clock {:.3g}/s)\n",
      cw.controller.Size(), controller.cpu, controller.wall);
  fmt::print(
      "  classifier ({} trees, {} nodes, batch of {} 32-pixel images): {:.3g} node "
      "evaluations/s per core (target 2e9; wall clock {:.3g}/s)\n",
      kw.trees.size(), kw.nodes, kw.batch.count, classifier.cpu, classifier.wall);
  return 0;
}

EVOBALL_REGISTER_COMMAND(900, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks");
  auto opts = std::make_shared<BenchGpOptions>();
  CLI::App* sub = bench->add_subcommand(
      "gp", "GP engine: controller evaluations/s and classifier node evaluations/s (one core)");
  sub->add_option("--repetitions", opts->repetitions, "Repetitions (the median is printed)")
      ->check(Positive());
  sub->add_option("--seconds", opts->seconds, "CPU seconds per repetition")->check(Positive());
  sub->add_option("--images", opts->images, "Images in the classifier batch")->check(Positive());
  sub->final_callback([opts, exit_status] { *exit_status = RunBenchGp(*opts); });
});

}  // namespace
}  // namespace evoball::cli
