// GP engine benchmarks: controller evaluations/s for a 90-node 6-tree controller on one
// sensor vector; classifier node evaluations/s over a batch of 1,000 32-pixel images; tree
// generation; crossover. Run: build/<dir>/bench/gp/gp_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include "bench/support/gp_workloads.h"
#include "core/rng.h"
#include "gp/languages.h"
#include "gp/operators.h"
#include "gp/params.h"

namespace evoball::gp {
namespace {

using bench::ClassifierWorkload;
using bench::ControllerWorkload;
using bench::IndividualOfSize;
using bench::MakeClassifierWorkload;
using bench::MakeControllerWorkload;

void BM_ControllerEvaluation(benchmark::State& state) {
  const ControllerWorkload w = MakeControllerWorkload();
  std::vector<double> sensors = w.sensors;
  std::uint32_t acc = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sensors.data());
    acc += EvaluateControllerBits(w.controller, sensors.data());
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(acc);
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["nodes"] = w.controller.Size();
}
BENCHMARK(BM_ControllerEvaluation);

void BM_ClassifierBatch(benchmark::State& state) {
  const ClassifierWorkload w = MakeClassifierWorkload(20, static_cast<int>(state.range(0)));
  ClassifierWorkspace ws;
  std::vector<float> out(w.batch.count);
  for (auto _ : state) {
    for (const Tree& t : w.trees) EvaluateClassifierBatch(t, w.batch, out.data(), ws);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["node_evals_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(w.nodes) * w.batch.count,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClassifierBatch)->Arg(1000);

void BM_GenerateRamped(benchmark::State& state) {
  auto ps = MakeControllerLanguage({"ir0", "ir1", "ir2", "ir3", "ir4", "ir5", "ir6", "ir7"}, 6);
  GpParams params;
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    Individual ind = InitialIndividual(*ps, params, k++, rng);
    benchmark::DoNotOptimize(ind.trees.data());
  }
  state.counters["individuals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateRamped);

void BM_Crossover(benchmark::State& state) {
  const ControllerWorkload w = MakeControllerWorkload(1);
  const Individual other = IndividualOfSize(*w.language, 90, 5, 2);
  Rng rng(3);
  for (auto _ : state) {
    auto children = Crossover(w.controller, other, rng.Bernoulli(0.5), 8, rng);
    benchmark::DoNotOptimize(children.first.trees.data());
  }
  state.counters["crossovers_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Crossover);

}  // namespace
}  // namespace evoball::gp

BENCHMARK_MAIN();
