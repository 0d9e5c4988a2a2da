// Line-camera frame costs: a 64-pixel frame unblurred, with motion blur while spinning (1 rev/s:
// 32 sub-frames), and dataset-style random frames. One camera, one thread; each benchmark runs
// for the OSMesa and the EGL surfaceless GL backends and the ray caster (/gl:1 OSMesa, /gl:2 EGL,
// /gl:3 raycast).
// LP_NUM_THREADS=0 (llvmpipe rasterises on the calling thread) is set unless already given: it is
// the fastest for these tiny framebuffers.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "render/factory.h"
#include "render/line_camera.h"

namespace evoball::render {
namespace {

// The camera of the backend named by state.range(0) (a GlBackend), or null after SkipWithError.
std::unique_ptr<LineCamera> Camera(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", 0);
  static const world::WorldParams world;
  CameraParams params;
  params.gl = static_cast<GlBackend>(state.range(0));
  std::string why;
  if (!RenderAvailable(params.gl, &why)) {
    state.SkipWithError(why.c_str());
    return nullptr;
  }
  return MakeLineCamera(params, world, SceneAppearance{});
}

void Backends(benchmark::internal::Benchmark* b) {
  b->ArgName("gl");
  for (GlBackend g : {GlBackend::kOsMesa, GlBackend::kEgl, GlBackend::kRaycast})
    b->Arg(static_cast<int>(g));
}

// A still frame of ball and goal.
void BM_FrameStill(benchmark::State& state) {
  auto cam = Camera(state);
  if (!cam) return;
  Frame f;
  Rng rng(1);
  const Pose2 robot{0.3, 0.35, 0.0};
  const Vec2 ball(0.55, 0.38);
  for (auto _ : state) {
    cam->Render(robot, &ball, Lighting{}, rng, &f);
    benchmark::DoNotOptimize(f.pixels.data());
  }
}
BENCHMARK(BM_FrameStill)->Apply(Backends)->Unit(benchmark::kMicrosecond);

// A frame while spinning in place at state.range(1) degrees per second.
void BM_FrameSpinning(benchmark::State& state) {
  auto cam = Camera(state);
  if (!cam) return;
  Frame f;
  Rng rng(1);
  const Pose2 robot{0.3, 0.35, 0.0};
  const Vec2 ball(0.55, 0.38);
  const auto substeps = SpinSubsteps(robot, ball, static_cast<double>(state.range(1)), 0.2, 21);
  for (auto _ : state) {
    cam->RenderMotion(substeps, true, Lighting{}, rng, &f);
    benchmark::DoNotOptimize(f.pixels.data());
  }
  state.counters["subframes"] = f.subframes;
}
BENCHMARK(BM_FrameSpinning)
    ->ArgNames({"gl", "dps"})
    ->ArgsProduct({{static_cast<int>(GlBackend::kOsMesa), static_cast<int>(GlBackend::kEgl),
                    static_cast<int>(GlBackend::kRaycast)},
                   {90, 360}})
    ->Unit(benchmark::kMicrosecond);

// Dataset-style: random robot pose, ball and light level each frame, a shaded patch every 4th.
void BM_DatasetFrames(benchmark::State& state) {
  auto cam = Camera(state);
  if (!cam) return;
  Frame f;
  Rng rng(7);
  Lighting light;
  for (auto _ : state) {
    const Pose2 robot{rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65), rng.Uniform(-3.14, 3.14)};
    const Vec2 ball(rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65));
    light.level = rng.Uniform(0.5, 1.5);
    light.patches.clear();
    if (rng.UniformInt(0, 3) == 0) light.patches.push_back({ball, 0.06, 0.5, 0.02});
    cam->Render(robot, &ball, light, rng, &f);
    benchmark::DoNotOptimize(f.pixels.data());
  }
  state.counters["images_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DatasetFrames)->Apply(Backends)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evoball::render

BENCHMARK_MAIN();
