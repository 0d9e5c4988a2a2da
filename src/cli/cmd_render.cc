// `evoball render`: one line-camera frame from a pose, written as a scaled-up PNG plus its values
// as CSV (docs/camera.md). Bad pose, flags or an unwritable output: a clear error, exit status 2;
// no OSMesa on the machine: a message saying what to install, exit status 2.

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "config/config_reader.h"
#include "config/project_path.h"
#include "config/render_config.h"
#include "core/error.h"
#include "io/image_io.h"
#include "io/run_folder.h"
#include "render/factory.h"
#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::cli {
namespace {

struct RenderOptions {
  std::string pose;
  std::string ball;
  double light = 1.0;
  double spin_dps = 0.0;
  int pixels = 0;
  std::string out;  // empty: runs/render-<time>/strip.png
  std::string config;
  std::vector<std::string> sets;
  std::string appearance = config::kDefaultAppearancePath;
  std::uint64_t seed = 1;
  int scale = 8;
  int height = 32;
  bool no_iris = false;
};

/// The fastest spin `--spin-dps` accepts, degrees/s (ten turns a second).
constexpr double kMaxSpinDps = 3600.0;

// Parses "a,b[,c]" into exactly n numbers; InputError naming the flag otherwise.
std::vector<double> Numbers(const std::string& flag, const std::string& text, std::size_t n) {
  std::vector<double> v;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    const std::string part = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (part.empty() || end == part.c_str() || *end != '\0')
      throw InputError(
          "", 0, flag,
          "expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
    if (!std::isfinite(x))
      throw InputError("", 0, flag, "'" + part + "' in '" + text + "' is not a finite number");
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != n)
    throw InputError(
        "", 0, flag,
        "expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return v;
}

int Run(const RenderOptions& o) {
  world::WorldParams world;
  render::CameraParams camera;
  config::ConfigReader root = o.config.empty() ? config::ConfigReader::FromString("{}", "--set")
                                               : config::ConfigReader::FromFile(o.config);
  for (const std::string& s : o.sets) root.ApplyOverride(s);
  if (o.pixels != 0 && o.pixels != 64 && o.pixels != 32 && o.pixels != 16)
    throw InputError("", 0, "--pixels", "expected 64, 32 or 16, got " + std::to_string(o.pixels));
  if (root.Has("camera")) {
    config::ConfigReader section = root.Child("camera");
    config::ReadCameraConfig(section, &camera, &world.robot);
  }
  if (o.pixels != 0) camera.output_pixels = o.pixels;
  if (o.no_iris) camera.iris = false;
  camera.seed = o.seed;
  try {
    config::ValidateCamera(camera, world.robot);
  } catch (const InputError& e) {
    if (o.pixels != 0 && e.key() == "camera.output_pixels")
      throw InputError("", 0, "--pixels", e.message());
    throw;
  }
  const render::SceneAppearance appearance =
      config::LoadAppearance(config::ResolveProjectPath(o.appearance));

  const std::vector<double> p = Numbers("--pose", o.pose, 3);
  const Pose2 robot{p[0], p[1], DegToRad(p[2])};
  const double rr = world.robot.radius_m;
  if (!(robot.x >= rr && robot.x <= world.pitch.length_m - rr && robot.y >= rr &&
        robot.y <= world.pitch.width_m - rr))
    throw InputError(
        "", 0, "--pose",
        fmt::format("robot at ({}, {}) is outside the pitch: its centre must be in "
                    "[{}, {}] x [{}, {}] m",
                    robot.x, robot.y, rr, world.pitch.length_m - rr, rr, world.pitch.width_m - rr));
  Vec2 ball(0.0, 0.0);
  const bool has_ball = !o.ball.empty();
  if (has_ball) {
    const std::vector<double> b = Numbers("--ball", o.ball, 2);
    ball = {b[0], b[1]};
    const double br = world.ball.radius_m;
    if (!(ball.x() >= br && ball.x() <= world.pitch.length_m - br && ball.y() >= br &&
          ball.y() <= world.pitch.width_m - br))
      throw InputError("", 0, "--ball",
                       fmt::format("ball at ({}, {}) is outside the pitch", ball.x(), ball.y()));
    if ((ball - robot.Position()).norm() < rr + br)
      throw InputError("", 0, "--ball", "the ball overlaps the robot");
  }
  if (!(std::abs(o.spin_dps) <= kMaxSpinDps))
    throw InputError("", 0, "--spin-dps",
                     fmt::format("the spin rate must be a number in [-{0}, {0}] degrees/s, got {1}",
                                 kMaxSpinDps, o.spin_dps));
  if (!(o.light > 0.0 && o.light <= 100.0))
    throw InputError("", 0, "--light",
                     "light level must be in (0, 100], got " + std::to_string(o.light));
  if (!(o.scale >= 1 && o.scale <= 64)) throw InputError("", 0, "--scale", "must be in [1, 64]");
  if (!(o.height >= 1 && o.height <= 1024))
    throw InputError("", 0, "--height", "must be in [1, 1024]");

  std::unique_ptr<render::LineCamera> cam;
  try {
    cam = render::MakeLineCamera(camera, world, appearance);
  } catch (const render::RenderUnavailable& e) {
    std::fprintf(stderr, "evoball: error: %s\n", e.what());
    return 2;
  }
  render::Lighting lighting;
  lighting.level = o.light;
  Rng rng = Rng::Derive(o.seed, {0x52454e44ULL});  // "REND"
  render::Frame frame;
  if (o.spin_dps != 0.0) {
    const auto substeps =
        render::SpinSubsteps(robot, ball, o.spin_dps, world.robot.control_step_s, 21);
    cam->RenderMotion(substeps, has_ball, lighting, rng, &frame);
  } else {
    cam->Render(robot, has_ball ? &ball : nullptr, lighting, rng, &frame);
  }
  const std::string out =
      o.out.empty() ? fmt::format("runs/render-{}/strip.png", io::CompactUtcNow()) : o.out;
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec)
    throw InputError(out, 0, "", "cannot create folder " + parent.string() + ": " + ec.message());
  io::WriteStrip(out, frame.pixels, o.scale * 64 / static_cast<int>(frame.pixels.size()), o.height);
  fmt::print("{} pixels, integration {:.1f} ms, light sensor {:.3f}, {} sub-frame(s): {} and {}\n",
             frame.pixels.size(), 1e3 * frame.integration_s, frame.light_sensor, frame.subframes,
             out, io::CsvPathFor(out));
  std::string values;
  for (int v : frame.pixels) values += (values.empty() ? "" : " ") + std::to_string(v);
  fmt::print("{}\n", values);
  return 0;
}

EVOBALL_REGISTER_COMMAND(300, [](CLI::App& app, int* exit_status) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render one K213 line-camera frame to a PNG strip and CSV (docs/camera.md)");
  sub->add_option("--pose", o->pose, "robot pose X,Y,THETA_DEG (m, m, degrees)")->required();
  sub->add_option("--ball", o->ball, "ball centre X,Y (m); no ball when absent");
  sub->add_option("--light", o->light, "global light level (1 = the room's normal light)");
  sub->add_option("--spin-dps", o->spin_dps,
                  "spin in place at this rate during the step (motion blur), degrees/s");
  sub->add_option("--pixels", o->pixels, "output pixels: 64, or the K213's sub-sampled 32 or 16");
  sub->add_option("--out", o->out,
                  "PNG path, its folder made if missing; the CSV goes beside it (strip.png -> "
                  "strip.csv); default runs/render-<time>/strip.png")
      ->check(NonEmptyPath());
  sub->add_option("--config", o->config, "YAML file with a camera: section");
  sub->add_option("--set", o->sets, "override a config key, e.g. camera.iris.enabled=false");
  sub->add_option("--appearance", o->appearance, "appearance YAML (reflectances, light)");
  sub->add_option("--seed", o->seed, "camera and noise seed")->check(Unsigned64());
  sub->add_option("--scale", o->scale, "PNG width per 64-pixel pixel");
  sub->add_option("--height", o->height, "PNG height, pixels");
  sub->add_flag("--no-iris", o->no_iris, "fixed integration time (iris ablation)");
  sub->final_callback([o, exit_status] { *exit_status = Run(*o); });
});

}  // namespace
}  // namespace evoball::cli
