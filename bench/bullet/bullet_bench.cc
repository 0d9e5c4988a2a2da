// Bullet backend speed: control steps per second per core without and
// with contacts, the cost of a Reset (world reused or rebuilt), and the full 10,000-trial
// robustness run. Run: build/<dir>/bench/bullet/bullet_bench --benchmark_repetitions=5.

#include <benchmark/benchmark.h>

#include <memory>

#include "bench/support/bullet_robustness.h"
#include "bench/support/synthetic_model.h"
#include "sim/bullet/bullet_backend.h"

namespace evoball::sim {
namespace {

using bench::MakeSyntheticModel;
using bench::RobustnessOptions;
using bench::RobustnessReport;
using bench::RunRobustness;

// Free driving: the robot circles in open space, the ball rests far away (only its floor
// contact is active).
void BM_StepFree(benchmark::State& state) {
  BulletBackend b(BulletParams{}, MakeSyntheticModel());
  world::TrialStart ts;
  ts.robot = {0.4, 0.35, 0.0};
  ts.ball = {0.1, 0.1};
  b.Reset(ts, 1);
  std::int64_t steps = 0;
  for (auto _ : state) {
    if (b.observation().step >= 200) b.Reset(ts, 1);
    b.Step({7, 5});
    ++steps;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepFree);

// Contacts every substep: the robot pins the ball into a corner (physics mode): robot-ball,
// two ball-wall and the ball-floor contact.
void BM_StepContacts(benchmark::State& state) {
  BulletParams p;
  p.mode = BulletMode::kPhysics;
  BulletBackend b(p, MakeSyntheticModel());
  world::TrialStart ts;
  ts.robot = {0.66, 0.56, 0.785398};
  ts.ball = {0.72, 0.62};
  auto approach = [&] {
    b.Reset(ts, 1);
    for (int i = 0; i < 6; ++i) b.Step({7, 7});  // drive into the corner
  };
  approach();
  std::int64_t steps = 0, pinned = 0;
  for (auto _ : state) {
    if (b.observation().step >= 20) {  // before the robot slides off the ball (about step 30)
      state.PauseTiming();
      approach();
      state.ResumeTiming();
    }
    b.Step({7, 7});
    ++steps;
    pinned += b.observation().contacts.robot_ball && b.observation().contacts.ball_wall;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["pinned_share"] = static_cast<double>(pinned) / static_cast<double>(steps);
}
BENCHMARK(BM_StepContacts);

// Reset: empty and reuse the world (default) or rebuild it.
void BM_Reset(benchmark::State& state) {
  BulletParams p;
  p.rebuild_world_on_reset = state.range(0) != 0;
  BulletBackend b(p, MakeSyntheticModel());
  world::TrialStart ts;
  ts.robot = {0.4, 0.35, 0.0};
  ts.ball = {0.6, 0.35};
  for (auto _ : state) b.Reset(ts, 1);
  state.SetLabel(p.rebuild_world_on_reset ? "rebuild" : "reuse");
}
BENCHMARK(BM_Reset)->Arg(0)->Arg(1);

// The full robustness run (10,000 trials of 50 steps, one thread).
void BM_Robustness10k(benchmark::State& state) {
  RobustnessOptions o;
  o.trials = 10000;
  o.steps = 50;
  RobustnessReport r;
  for (auto _ : state) r = RunRobustness(BulletParams{}, MakeSyntheticModel(), o);
  if (!r.ok()) state.SkipWithError("robustness failures");
  state.counters["trials"] = r.trials;
  state.counters["failures"] = r.numeric_errors + r.outside_pitch + r.below_floor + r.too_deep;
  state.counters["max_penetration_mm"] = 1000.0 * r.max_penetration_m;
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(r.steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Robustness10k)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace evoball::sim

BENCHMARK_MAIN();
