// `evoball bench render`: line-camera frame costs on one core (issue 5, "Done when" 3):
// microseconds per 64-pixel frame still and while spinning (motion blur), and images per second
// for dataset-style rendering (random pose, ball and light each frame). Each figure is the median
// of --repetitions runs; wall and CPU time are both given (CPU time is steadier on a shared
// machine). LP_NUM_THREADS=0 is set unless already given. --gl picks the backend (osmesa, egl,
// auto, or all: every backend available here, one after the other).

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

// Benchmarks one camera; returns false (after a message) when it cannot be made.
bool RunOne(const BenchRenderOptions& o, render::GlBackend backend) {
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
  const Pose2 robot{0.3, 0.35, 0.0};
  const Vec2 ball(0.55, 0.38);
  const render::Lighting light;
  const Timing still =
      Measure(o.frames, o.repetitions, [&](int) { cam->Render(robot, &ball, light, rng, &f); });
  const auto substeps =
      render::SpinSubsteps(robot, ball, o.spin_dps, world.robot.control_step_s, 21);
  const int blur_frames = std::max(1, o.frames / 10);
  const Timing blur = Measure(blur_frames, o.repetitions,
                              [&](int) { cam->RenderMotion(substeps, true, light, rng, &f); });
  const int subframes = f.subframes;
  render::Lighting random_light;
  const Timing dataset = Measure(o.frames, o.repetitions, [&](int) {
    const Pose2 p{rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65), rng.Uniform(-kPi, kPi)};
    const Vec2 b(rng.Uniform(0.05, 0.75), rng.Uniform(0.05, 0.65));
    random_light.level = rng.Uniform(0.5, 1.5);
    random_light.patches.clear();
    if (rng.UniformInt(0, 3) == 0) random_light.patches.push_back({b, 0.06, 0.5, 0.02});
    cam->Render(p, &b, random_light, rng, &f);
  });
  const char* threads = std::getenv("LP_NUM_THREADS");
  fmt::print("evoball bench render: {} camera, {} pixels, LP_NUM_THREADS={}, medians of {}\n",
             cam->name(), cam->full_pixels(), threads ? threads : "(unset)", o.repetitions);
  fmt::print("{:<34} {:>10} {:>10}\n", "", "wall us", "cpu us");
  fmt::print("{:<34} {:>10.1f} {:>10.1f}   (target <= 30)\n", "still frame", still.wall_us,
             still.cpu_us);
  fmt::print("{:<34} {:>10.1f} {:>10.1f}   (target <= 500 at 360 dps)\n",
             fmt::format("spinning {} dps, {} sub-frames", o.spin_dps, subframes), blur.wall_us,
             blur.cpu_us);
  fmt::print("{:<34} {:>10.1f} {:>10.1f}   = {:.0f} images/s wall, {:.0f} per cpu-s\n",
             "dataset frame (random)", dataset.wall_us, dataset.cpu_us, 1e6 / dataset.wall_us,
             1e6 / dataset.cpu_us);
  return true;
}

int Run(const BenchRenderOptions& o) {
  if (o.frames < 1) throw InputError("", 0, "--frames", "must be at least 1");
  if (o.repetitions < 1) throw InputError("", 0, "--repetitions", "must be at least 1");
  setenv("LP_NUM_THREADS", "0", 0);
  if (o.gl == "all") {
    int made = 0;
    for (render::GlBackend b : {render::GlBackend::kOsMesa, render::GlBackend::kEgl}) {
      std::string why;
      if (!render::RenderAvailable(b, &why)) {
        fmt::print("evoball bench render: {} skipped: {}\n", render::GlBackendName(b), why);
        continue;
      }
      made += RunOne(o, b) ? 1 : 0;
    }
    if (made == 0) std::fprintf(stderr, "evoball: error: no off-screen GL backend works here\n");
    return made > 0 ? 0 : 2;
  }
  render::GlBackend backend = render::GlBackend::kAuto;
  if (!render::ParseGlBackend(o.gl, &backend))
    throw InputError("", 0, "--gl", "expected osmesa, egl, auto or all, got '" + o.gl + "'");
  return RunOne(o, backend) ? 0 : 2;
}

EVOBALL_REGISTER_COMMAND(910, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks");
  auto o = std::make_shared<BenchRenderOptions>();
  CLI::App* sub = bench->add_subcommand("render", "Line-camera frame costs on one core");
  sub->add_option("--frames", o->frames, "still frames per repetition (blurred: a tenth)");
  sub->add_option("--repetitions", o->repetitions, "repetitions (the median is reported)");
  sub->add_option("--spin-dps", o->spin_dps, "spin rate for the blurred frames, degrees/s");
  sub->add_option("--gl", o->gl, "GL backend: osmesa, egl, auto or all (each available one)");
  sub->final_callback([o, exit_status] { *exit_status = Run(*o); });
});

}  // namespace
}  // namespace evoball::cli
