// `evoball bench render`: line-camera frame costs on one core: microseconds per 64-pixel frame
// still and while spinning (motion blur), and images per second for dataset-style rendering
// (random pose, ball and light each frame). Each figure is the median of --repetitions runs;
// wall and CPU time are both given (CPU time is steadier on a shared machine). LP_NUM_THREADS is
// 0 unless the user set it (main.cc). --gl picks the renderer (osmesa, egl, raycast, auto, or all:
// every renderer available here, one after the other, then a side-by-side table of frames per CPU
// second with the ratios to OSMesa). The ray caster runs --raycast-factor times as many frames.

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "core/statistics.h"
#include "render/factory.h"
#include "render/line_camera.h"

namespace evoball::cli {
namespace {

struct BenchRenderOptions {
  int frames = 2000;
  int repetitions = 5;
  double spin_dps = 360.0;
  std::string gl = "all";
  int raycast_factor = 50;
};

double Seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall_us = 0.0;  // median per frame
  double cpu_us = 0.0;   // median per frame
};

template <class F>
Timing Measure(int frames, int repetitions, F&& frame) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < repetitions; ++r) {
    const double w0 = Seconds(CLOCK_MONOTONIC), c0 = Seconds(CLOCK_THREAD_CPUTIME_ID);
    for (int i = 0; i < frames; ++i) frame(i);
    wall.push_back(1e6 * (Seconds(CLOCK_MONOTONIC) - w0) / frames);
    cpu.push_back(1e6 * (Seconds(CLOCK_THREAD_CPUTIME_ID) - c0) / frames);
  }
  return {Median(wall), Median(cpu)};
}

struct Result {
  std::string name;
  Timing still, blur, dataset;
  int subframes = 1;
};

// Benchmarks one camera; returns false (after a message) when it cannot be made.
bool RunOne(const BenchRenderOptions& o, render::GlBackend backend, Result* result) {
  const world::WorldParams world;
  render::CameraParams params;
  params.gl = backend;
  std::unique_ptr<render::LineCamera> cam;
  try {
    cam = render::MakeLineCamera(params, world, render::SceneAppearance{});
  } catch (const render::RenderUnavailable& e) {
    std::fprintf(stderr, "evoball: error: %s\n", e.what());
    return false;
  }
  render::Frame f;
  Rng rng(1);
  const int frames =
      backend == render::GlBackend::kRaycast ? o.frames * o.raycast_factor : o.frames;
  const Pose2 robot{0.3, 0.35, 0.0};
  const Vec2 ball(0.55, 0.38);
  const render::Lighting light;
  const Timing still =
      Measure(frames, o.repetitions, [&](int) { cam->Render(robot, &ball, light, rng, &f); });
  const auto substeps =
      render::SpinSubsteps(robot, ball, o.spin_dps, world.robot.control_step_s, 21);
  const int blur_frames = std::max(1, frames / 10);
  const Timing blur = Measure(blur_frames, o.repetitions,
                              [&](int) { cam->RenderMotion(substeps, true, light, rng, &f); });
  const int subframes = f.subframes;
  render::Lighting random_light;
  const Timing dataset = Measure(frames, o.repetitions, [&](int) {
    const Pose2 p{rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65), rng.Uniform(-kPi, kPi)};
    const Vec2 b(rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65));
    random_light.level = rng.Uniform(0.5, 1.5);
    random_light.patches.clear();
    if (rng.UniformInt(0, 3) == 0) random_light.patches.push_back({b, 0.06, 0.5, 0.02});
    cam->Render(p, &b, random_light, rng, &f);
  });
  const char* threads = std::getenv("LP_NUM_THREADS");
  fmt::print(
      "evoball bench render: {} camera, {} pixels, LP_NUM_THREADS={}, medians of {} "
      "({} still, {} blurred frames each)\n",
      cam->name(), cam->full_pixels(), threads ? threads : "(unset)", o.repetitions, frames,
      blur_frames);
  fmt::print("{:<34} {:>10} {:>10}\n", "", "wall us", "cpu us");
  fmt::print("{:<34} {:>10.2f} {:>10.2f}   (target <= 30)\n", "still frame", still.wall_us,
             still.cpu_us);
  fmt::print("{:<34} {:>10.2f} {:>10.2f}   (target <= 500 at 360 dps)\n",
             fmt::format("spinning {} dps, {} sub-frames", o.spin_dps, subframes), blur.wall_us,
             blur.cpu_us);
  fmt::print("{:<34} {:>10.2f} {:>10.2f}   = {:.0f} images/s wall, {:.0f} per cpu-s\n",
             "dataset frame (random)", dataset.wall_us, dataset.cpu_us, 1e6 / dataset.wall_us,
             1e6 / dataset.cpu_us);
  *result = {cam->name(), still, blur, dataset, subframes};
  return true;
}

// The side-by-side table: frames per CPU second (and per wall second) and the ratio to OSMesa.
void PrintTable(const std::vector<Result>& results) {
  const Result* osmesa = nullptr;
  for (const Result& r : results)
    if (r.name == "osmesa") osmesa = &r;
  fmt::print("\n{:<9} {:>16} {:>16} {:>10} {:>10} {:>12}\n", "renderer", "still frames/s",
             "blurred frames/s", "still x", "blurred x", "sub-frames");
  fmt::print("{:<9} {:>16} {:>16} {:>10} {:>10}\n", "", "cpu (wall)", "cpu (wall)", "osmesa",
             "osmesa");
  for (const Result& r : results) {
    const std::string still =
        fmt::format("{:.0f} ({:.0f})", 1e6 / r.still.cpu_us, 1e6 / r.still.wall_us);
    const std::string blur =
        fmt::format("{:.0f} ({:.0f})", 1e6 / r.blur.cpu_us, 1e6 / r.blur.wall_us);
    std::string still_x = "-", blur_x = "-";
    if (osmesa != nullptr) {
      still_x = fmt::format("{:.1f}", osmesa->still.cpu_us / r.still.cpu_us);
      blur_x = fmt::format("{:.1f}", osmesa->blur.cpu_us / r.blur.cpu_us);
    }
    fmt::print("{:<9} {:>16} {:>16} {:>10} {:>10} {:>12}\n", r.name, still, blur, still_x, blur_x,
               r.subframes);
  }
}

int Run(const BenchRenderOptions& o) {
  if (o.frames < 1) throw InputError("", 0, "--frames", "must be at least 1");
  if (o.repetitions < 1) throw InputError("", 0, "--repetitions", "must be at least 1");
  if (o.raycast_factor < 1) throw InputError("", 0, "--raycast-factor", "must be at least 1");
  if (o.gl == "all") {
    std::vector<Result> results;
    for (render::GlBackend b :
         {render::GlBackend::kOsMesa, render::GlBackend::kEgl, render::GlBackend::kRaycast}) {
      std::string why;
      if (!render::RenderAvailable(b, &why)) {
        fmt::print("evoball bench render: {} skipped: {}\n", render::GlBackendName(b), why);
        continue;
      }
      Result r;
      if (RunOne(o, b, &r)) results.push_back(r);
    }
    PrintTable(results);
    return 0;
  }
  render::GlBackend backend = render::GlBackend::kAuto;
  if (!render::ParseGlBackend(o.gl, &backend))
    throw InputError("", 0, "--gl",
                     "expected osmesa, egl, raycast, auto or all, got '" + o.gl + "'");
  Result r;
  return RunOne(o, backend, &r) ? 0 : 2;
}

EVOBALL_REGISTER_COMMAND(910, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks");
  auto o = std::make_shared<BenchRenderOptions>();
  CLI::App* sub = bench->add_subcommand("render", "Line-camera frame costs on one core");
  sub->add_option("--frames", o->frames, "still frames per repetition (blurred: a tenth)");
  sub->add_option("--repetitions", o->repetitions, "repetitions (the median is reported)");
  sub->add_option("--spin-dps", o->spin_dps, "spin rate for the blurred frames, degrees/s");
  sub->add_option("--gl", o->gl,
                  "renderer: osmesa, egl, raycast, auto or all (each available one, then a table)");
  sub->add_option("--raycast-factor", o->raycast_factor,
                  "the ray caster runs this many times more frames (it is that much faster)");
  sub->final_callback([o, exit_status] { *exit_status = Run(*o); });
});

}  // namespace
}  // namespace evoball::cli
