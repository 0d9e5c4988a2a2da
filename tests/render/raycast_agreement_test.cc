// The ray-cast camera against the OSMesa reference: 10,000 random poses (ball in view, goal in
// view, both, neither; half still, half spinning at up to 360 degrees/s; light levels 0.6-1.4 and
// a shaded patch every 8th frame), noise and non-uniformity on, the same random stream for both.
// At least 99.9% of pixels within 2 grey levels and none beyond 8; the shipped trained sensors
// read the same on at least 99.5% of the frames. The worst frames are printed.
//
// Where a pixel is beyond 8, the reference is asked again at a finer rasterisation: llvmpipe
// snaps every vertex to a 1/256-pixel grid, so GL's edges stand up to 1/512 pixel from where they
// are, and when an edge passes that close to a sample's centre (a wall's top, the ball's rim, a
// goal edge) the sample flips, worth up to about 80 grey levels. OSMesa drawing the same sample
// points into a framebuffer kRefine times finer along each axis (MakeOsMesaCamera's refine) has
// a grid kRefine times finer; the frame is compared with that reference instead. A pixel still
// beyond 8 from it counts as agreeing only when the ray caster's samples shifted by the refined
// grid's own bound (1/(512 kRefine) pixel, along or across) bring it within 8: the sample lies
// within the reference's rasterisation error of an edge, where no GL reference decides it. The
// test asserts that no pixel is beyond 8 otherwise.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "io/sensor_file.h"
#include "render/factory.h"
#include "render/gl_camera.h"
#include "render/line_camera.h"
#include "render/raycast_camera.h"
#include "vision/sensor.h"
#include "world/visibility.h"

namespace evoball::render {
namespace {

constexpr int kFrames = 10000;

struct Pose {
  Pose2 robot;
  Vec2 ball{0.0, 0.0};
  double spin_dps = 0.0;
  Lighting lighting;
};

// A random pose of one category: 0 ball in view, 1 goal in view, 2 both, 3 neither.
Pose RandomPose(const world::WorldParams& world, int category, Rng& rng) {
  const double margin = world.robot.radius_m + 0.005;
  const double r = world.ball.radius_m;
  const bool want_ball = category == 0 || category == 2;
  const bool want_goal = category == 1 || category == 2;
  Pose p;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    p.robot = {rng.Uniform(margin, world.pitch.length_m - margin),
               rng.Uniform(margin, world.pitch.width_m - margin), rng.Uniform(-kPi, kPi)};
    if (want_goal) {
      const Vec2 to_goal = world.pitch.GoalCentre() - p.robot.Position();
      p.robot.theta = std::atan2(to_goal.y(), to_goal.x()) + DegToRad(rng.Uniform(-25.0, 25.0));
    }
    if (want_ball) {
      const double d = rng.Uniform(0.065, 0.6);
      const double a = p.robot.theta + DegToRad(rng.Uniform(-22.0, 22.0));
      p.ball = p.robot.Position() + d * Vec2(std::cos(a), std::sin(a));
    } else {
      p.ball = {rng.Uniform(r, world.pitch.length_m - r), rng.Uniform(r, world.pitch.width_m - r)};
    }
    const bool inside = p.ball.x() > r && p.ball.y() > r && p.ball.x() < world.pitch.length_m - r &&
                        p.ball.y() < world.pitch.width_m - r;
    if (!inside || (p.ball - p.robot.Position()).norm() < world.robot.radius_m + r + 0.001)
      continue;
    const world::CameraView view = world::ComputeView(world, p.robot, &p.ball);
    if (view.ball.visible() == want_ball && view.goal.visible() == want_goal) break;
  }
  return p;
}

// The frame of a pose (still, or blurred while spinning) with the frame's own random stream.
void RenderPose(LineCamera& camera, const Pose& p, std::uint64_t seed, Frame* out) {
  Rng rng(seed);
  if (p.spin_dps == 0.0) {
    camera.Render(p.robot, &p.ball, p.lighting, rng, out);
  } else {
    const auto substeps = SpinSubsteps(p.robot, p.ball, p.spin_dps, 0.2, 11);
    camera.RenderMotion(substeps, true, p.lighting, rng, out);
  }
}

int Diff(std::uint8_t a, std::uint8_t b) {
  return std::abs(static_cast<int>(a) - static_cast<int>(b));
}

// Framebuffer pixels per sample along each axis of the refined reference (odd).
constexpr int kRefine = 15;

// Judges the pixels of a ray-cast frame beyond 8 grey levels from OSMesa against OSMesa drawn
// on a grid kRefine times finer, and the ray caster's samples shifted by that grid's bound from
// where the camera under test has them (base: its sample shift, zero for the camera itself).
class Referee {
 public:
  Referee(CameraParams params, const world::WorldParams& world, const Vec2& base = Vec2(0.0, 0.0)) {
    params.gl = GlBackend::kOsMesa;
    refined_ = MakeOsMesaCamera(params, world, SceneAppearance{}, kRefine);
    params.gl = GlBackend::kRaycast;
    const double e = 1.0 / (512.0 * kRefine);
    for (const Vec2& d : {Vec2(e, 0.0), Vec2(-e, 0.0), Vec2(0.0, e), Vec2(0.0, -e)})
      shifted_.push_back(MakeRaycastCamera(params, world, SceneAppearance{}, base + d));
  }

  // Tallies frame ray (of pose p, stream seed) against reference; returns the pixels that stay
  // beyond 8 from the refined reference and outside its rasterisation error.
  int Judge(const Pose& p, std::uint64_t seed, const Frame& reference, const Frame& ray) {
    bool any = false;
    for (std::size_t j = 0; j < ray.pixels.size(); ++j)
      any = any || Diff(reference.pixels[j], ray.pixels[j]) > 8;
    if (!any) return 0;
    ++frames;
    RenderPose(*refined_, p, seed, &fine_);
    for (std::size_t k = 0; k < shifted_.size(); ++k) RenderPose(*shifted_[k], p, seed, &moved_[k]);
    int wrong = 0;
    for (std::size_t j = 0; j < ray.pixels.size(); ++j) {
      if (Diff(reference.pixels[j], ray.pixels[j]) <= 8) continue;
      ++beyond_8;
      if (Diff(fine_.pixels[j], ray.pixels[j]) <= 8) {
        ++refined_agrees;
        continue;
      }
      bool near_edge = false;
      for (const Frame& m : moved_)
        near_edge = near_edge || Diff(fine_.pixels[j], m.pixels[j]) <= 8;
      ++(near_edge ? within_error : wrong_pixels);
      wrong += near_edge ? 0 : 1;
    }
    return wrong;
  }

  long beyond_8 = 0;        // pixels beyond 8 from OSMesa
  long refined_agrees = 0;  // ... of which within 8 of the refined reference
  long within_error = 0;    // ... else within 8 with samples moved by the refined grid's bound
  long wrong_pixels = 0;    // ... else: the ray caster's own disagreement
  int frames = 0;           // frames with a pixel beyond 8 from OSMesa

 private:
  std::unique_ptr<LineCamera> refined_;
  std::vector<std::unique_ptr<LineCamera>> shifted_;
  Frame fine_;
  Frame moved_[4];
};

struct Worst {
  int frame = 0;
  int max_diff = 0;
  int over_2 = 0;
  int wrong = 0;
  std::string what;
};

TEST(RaycastAgreement, MatchesOsMesaOn10000PosesAndTheTrainedSensorsReadTheSame) {
  std::string why;
  if (!RenderAvailable(GlBackend::kOsMesa, &why)) GTEST_SKIP() << why;
  setenv("LP_NUM_THREADS", "0", 0);
  const world::WorldParams world;
  CameraParams params;
  params.gl = GlBackend::kOsMesa;
  auto reference = MakeLineCamera(params, world, SceneAppearance{});
  params.gl = GlBackend::kRaycast;
  auto raycast = MakeLineCamera(params, world, SceneAppearance{});
  ASSERT_STREQ(raycast->name(), "raycast");
  Referee referee(params, world);
  const vision::Sensor sensors[3] = {io::LoadSensor("data/sensors/trained/ball_detector.yaml"),
                                     io::LoadSensor("data/sensors/trained/goal_detector.yaml"),
                                     io::LoadSensor("data/sensors/trained/ball_position.yaml")};
  const int full = world.robot.camera_pixels;
  auto read = [&](const Frame& f, const vision::Sensor& s) {
    std::vector<std::uint8_t> strip(static_cast<std::size_t>(s.pixels()));
    for (int i = 0; i < s.pixels(); ++i)
      strip[i] = f.pixels[static_cast<std::size_t>(SubsampledSource(i, full, s.pixels()))];
    return s.Read(strip);
  };

  Rng poses(20261218);
  long pixels = 0, within_2 = 0;
  int same_sensors = 0, same_sensor[3] = {0, 0, 0}, blurred = 0, same_subframes = 0;
  std::vector<Worst> worst;
  Frame a, b;
  for (int i = 0; i < kFrames; ++i) {
    Pose p = RandomPose(world, i % 4, poses);
    p.spin_dps = (i / 4) % 2 == 0 ? 0.0 : poses.Uniform(-360.0, 360.0);
    p.lighting.level = poses.Uniform(0.6, 1.4);
    if (i % 8 == 5) p.lighting.patches.push_back({p.ball, 0.06, 0.5, 0.02});
    const std::uint64_t seed = DeriveSeed(7, {static_cast<std::uint64_t>(i)});
    RenderPose(*reference, p, seed, &a);
    RenderPose(*raycast, p, seed, &b);
    if (p.spin_dps != 0.0) {
      ++blurred;
      same_subframes += a.subframes == b.subframes ? 1 : 0;
    }
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    Worst w;
    w.frame = i;
    for (std::size_t j = 0; j < a.pixels.size(); ++j) {
      const int d = Diff(a.pixels[j], b.pixels[j]);
      ++pixels;
      within_2 += d <= 2 ? 1 : 0;
      w.over_2 += d > 2 ? 1 : 0;
      w.max_diff = std::max(w.max_diff, d);
    }
    w.wrong = referee.Judge(p, seed, a, b);
    bool all = true;
    for (int k = 0; k < 3; ++k) {
      const bool same = read(a, sensors[k]) == read(b, sensors[k]);
      same_sensor[k] += same ? 1 : 0;
      all = all && same;
    }
    same_sensors += all ? 1 : 0;
    if (w.max_diff > 2 || !all) {
      char text[400];
      std::snprintf(text, sizeof text,
                    "frame %d category %d robot %.9g,%.9g,%.9g deg ball %.9g,%.9g spin %.9g dps "
                    "light %.3f patch %d subframes %d/%d: max diff %d, %d pixels > 2, %d beyond 8 "
                    "from the refined reference too%s",
                    i, i % 4, p.robot.x, p.robot.y, RadToDeg(p.robot.theta), p.ball.x(), p.ball.y(),
                    p.spin_dps, p.lighting.level, static_cast<int>(p.lighting.patches.size()),
                    a.subframes, b.subframes, w.max_diff, w.over_2, w.wrong,
                    all ? "" : ", sensors differ");
      w.what = text;
      worst.push_back(w);
    }
  }
  std::sort(worst.begin(), worst.end(), [](const Worst& x, const Worst& y) {
    return x.max_diff != y.max_diff ? x.max_diff > y.max_diff : x.frame < y.frame;
  });
  const double share_2 = static_cast<double>(within_2) / pixels;
  const double share_sensors = static_cast<double>(same_sensors) / kFrames;
  std::printf(
      "raycast vs osmesa, %d frames (%d blurred, %d with the same sub-frame count): %.5f of "
      "pixels within 2 grey levels; %ld beyond 8 in %d frames, of which %ld within 8 of osmesa on "
      "a %dx finer grid, %ld within that grid's rasterisation error of an edge, %ld neither; "
      "trained sensors the same on %.4f of frames (ball detector %.4f, goal detector %.4f, ball "
      "position %.4f)\n",
      kFrames, blurred, same_subframes, share_2, referee.beyond_8, referee.frames,
      referee.refined_agrees, kRefine, referee.within_error, referee.wrong_pixels, share_sensors,
      same_sensor[0] / double(kFrames), same_sensor[1] / double(kFrames),
      same_sensor[2] / double(kFrames));
  const bool ok = share_2 >= 0.999 && referee.wrong_pixels == 0 && share_sensors >= 0.995;
  const std::size_t shown =
      ok ? std::min<std::size_t>(worst.size(), 3) : std::min<std::size_t>(worst.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) std::printf("  worst: %s\n", worst[k].what.c_str());
  EXPECT_GE(share_2, 0.999);
  EXPECT_EQ(referee.wrong_pixels, 0) << "pixels beyond 8 grey levels of the reference";
  EXPECT_GE(share_sensors, 0.995);
}

// The thesis_k213 camera model (lagging iris with a narrow range, soft knee, stronger fixed-pattern
// gain, light gradient and the robot's shadow) through both renderers: the options live in the
// shared frame logic and the light field both renderers sample, so they agree within the same
// tolerances as the idealised camera (2,000 poses drawn as above, judged as above).
TEST(RaycastAgreement, ThesisK213ModelMatchesOsMesaOn2000Poses) {
  std::string why;
  if (!RenderAvailable(GlBackend::kOsMesa, &why)) GTEST_SKIP() << why;
  setenv("LP_NUM_THREADS", "0", 0);
  constexpr int kK213Frames = 2000;
  const world::WorldParams world;
  CameraParams params;
  ApplyCameraModel(CameraModel::kThesisK213, &params);
  params.gl = GlBackend::kOsMesa;
  auto reference = MakeLineCamera(params, world, SceneAppearance{});
  params.gl = GlBackend::kRaycast;
  auto raycast = MakeLineCamera(params, world, SceneAppearance{});
  Referee referee(params, world);
  Rng poses(20261219);
  long pixels = 0, within_2 = 0;
  int blurred = 0, same_subframes = 0, same_exposure = 0;
  Frame a, b;
  for (int i = 0; i < kK213Frames; ++i) {
    Pose p = RandomPose(world, i % 4, poses);
    p.spin_dps = (i / 4) % 2 == 0 ? 0.0 : poses.Uniform(-360.0, 360.0);
    p.lighting.level = poses.Uniform(0.6, 1.4);
    if (i % 8 == 5) p.lighting.patches.push_back({p.ball, 0.06, 0.5, 0.02});
    const std::uint64_t seed = DeriveSeed(8, {static_cast<std::uint64_t>(i)});
    RenderPose(*reference, p, seed, &a);
    RenderPose(*raycast, p, seed, &b);
    if (p.spin_dps != 0.0) {
      ++blurred;
      same_subframes += a.subframes == b.subframes ? 1 : 0;
    }
    // printed, not asserted: the exposure follows the view's mean irradiance, which the two
    // renderers give within a grey level or two, not bit for bit
    same_exposure += std::abs(a.integration_s - b.integration_s) <= 1e-3 * a.integration_s;
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (std::size_t j = 0; j < a.pixels.size(); ++j) {
      ++pixels;
      within_2 += Diff(a.pixels[j], b.pixels[j]) <= 2 ? 1 : 0;
    }
    referee.Judge(p, seed, a, b);
  }
  const double share_2 = static_cast<double>(within_2) / pixels;
  std::printf(
      "thesis_k213, raycast vs osmesa, %d frames (%d blurred, %d with the same sub-frame "
      "count, %d with integration times within 0.1%%): %.5f of pixels within 2 grey levels; %ld "
      "beyond 8 in %d frames, of which %ld within 8 of osmesa on a %dx finer grid, %ld within "
      "that grid's rasterisation error of an edge, %ld neither\n",
      kK213Frames, blurred, same_subframes, same_exposure, share_2, referee.beyond_8,
      referee.frames, referee.refined_agrees, kRefine, referee.within_error, referee.wrong_pixels);
  EXPECT_GE(share_2, 0.999);
  EXPECT_EQ(referee.wrong_pixels, 0) << "pixels beyond 8 grey levels of the reference";
}

}  // namespace
}  // namespace evoball::render
