// Known scenes through the line camera, run against every renderer
// (OSMesa and EGL surfaceless, a backend this machine lacks skipped with the reason, and the ray
// caster).

#include "render/line_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "render/camera_model.h"
#include "render/factory.h"

namespace evoball::render {
namespace {

std::string Dump(const Frame& f) {
  std::string s;
  for (int v : f.pixels) s += std::to_string(v) + " ";
  return s;
}

class LineCameraTest : public ::testing::TestWithParam<GlBackend> {
 protected:
  void SetUp() override {
    std::string why;
    if (!RenderAvailable(GetParam(), &why)) GTEST_SKIP() << why;
  }
  static std::unique_ptr<LineCamera> Make(CameraParams c, const SceneAppearance& appearance = {}) {
    c.gl = GetParam();
    return MakeLineCamera(c, world_, appearance);
  }
  static CameraParams Clean() {
    CameraParams c;
    c.noise_sd = 0.0;
    c.prnu_sd = 0.0;
    return c;
  }
  // Robot pose whose camera is dist_m in front of the goal's centre, looking at it.
  static Pose2 FacingGoal(double dist_m) {
    const Vec2 g = world_.pitch.GoalCentre();
    return {g.x() - dist_m - world_.robot.camera_forward_m, g.y(), 0.0};
  }
  // Full-resolution pixels strictly inside the goal's image extent, seen from FacingGoal.
  static std::pair<int, int> GoalPixels(double dist_m) {
    const double half = 0.5 * world_.pitch.goal_width_m;
    const double a = RadToDeg(std::atan2(half, dist_m));
    const double fov = world_.robot.camera_fov_deg;
    const int n = world_.robot.camera_pixels;
    return {static_cast<int>(std::ceil(PixelOfAngle(a, fov, n))),
            static_cast<int>(std::floor(PixelOfAngle(-a, fov, n))) - 1};
  }
  // Stripe contrast: mean absolute difference of neighbouring pixels in [lo, hi] (blind to the
  // smooth ramp a wall entering the window gives).
  static double StripeContrast(const Frame& f, int lo, int hi) {
    double s = 0.0;
    for (int i = lo; i < hi; ++i) s += std::abs(f.pixels[i + 1] - f.pixels[i]);
    return s / (hi - lo);
  }
  static inline const world::WorldParams world_{};
};

TEST_P(LineCameraTest, CentredBallGivesTheBrightestPixelsAtTheCentre) {
  auto cam = Make(CameraParams{});
  Frame f;
  Rng rng(7);
  // facing the side wall y = width, ball 25 cm ahead of the camera.
  const Pose2 robot{0.4, 0.2, kPi / 2};
  const Vec2 ball(0.4, 0.2 + 0.01 + 0.25);
  cam->Render(robot, &ball, Lighting{}, rng, &f);
  ASSERT_EQ(f.pixels.size(), 64u);
  std::vector<int> order(64);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return f.pixels[a] > f.pixels[b]; });
  double centroid = 0.0;
  for (int i = 0; i < 8; ++i) centroid += order[i] / 8.0;
  EXPECT_NEAR(centroid, 31.5, 1.0) << Dump(f);
  EXPECT_GT(f.pixels[31], f.pixels[0] + 80) << Dump(f);
  EXPECT_GT(f.pixels[32], f.pixels[63] + 80) << Dump(f);
}

// Counts alternating dark/bright runs among the sub-sampled pixels whose source lies inside
// [lo, hi], thresholding halfway between the darkest and brightest of them.
int StripeRuns(const Frame& f, int full, int lo, int hi) {
  const int n = static_cast<int>(f.pixels.size());
  std::vector<int> v;
  for (int i = 0; i < n; ++i) {
    const int src = SubsampledSource(i, full, n);
    if (src >= lo && src <= hi) v.push_back(f.pixels[i]);
  }
  const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  const double threshold = 0.5 * (*mn + *mx);
  int runs = 0;
  bool prev = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const bool bright = v[i] > threshold;
    if (i == 0 || bright != prev) ++runs;
    prev = bright;
  }
  return runs;
}

TEST_P(LineCameraTest, GoalStripesResolvedAt50cmWith32PixelsNotAllWith16) {
  const double dist = 0.5;
  const auto [lo, hi] = GoalPixels(dist);
  const int stripes =
      static_cast<int>(std::lround(world_.pitch.goal_width_m / world_.pitch.goal_stripe_m));
  int runs[3] = {0, 0, 0};
  const int outputs[3] = {64, 32, 16};
  std::string dumps;
  for (int k = 0; k < 3; ++k) {
    CameraParams c;
    c.output_pixels = outputs[k];
    auto cam = Make(c);
    Frame f;
    Rng rng(11);
    cam->Render(FacingGoal(dist), nullptr, Lighting{}, rng, &f);
    ASSERT_EQ(static_cast<int>(f.pixels.size()), outputs[k]);
    runs[k] = StripeRuns(f, 64, lo, hi);
    dumps += std::to_string(outputs[k]) + ": " + Dump(f) + "\n";
  }
  // the goal's edge stripes are cut by the extent's pixel rounding, so allow one fewer.
  EXPECT_GE(runs[0], stripes - 1) << dumps;
  EXPECT_GE(runs[1], stripes - 1) << dumps;
  EXPECT_LT(runs[2], stripes - 2) << dumps;
}

TEST_P(LineCameraTest, IrisRemovesTheLightLevelAndItsAblationDoesNot) {
  const Pose2 robot = FacingGoal(0.45);
  const Vec2 ball(0.6, 0.3);
  Lighting bright, dim;
  dim.level = 0.5;
  for (bool iris : {true, false}) {
    CameraParams c;
    c.iris = iris;
    auto cam = Make(c);
    Frame a, b;
    Rng r1(5), r2(5);
    cam->Render(robot, &ball, bright, r1, &a);
    cam->Render(robot, &ball, dim, r2, &b);
    double mean_a = 0.0, mean_b = 0.0;
    int max_diff = 0;
    for (int i = 0; i < 64; ++i) {
      mean_a += a.pixels[i] / 64.0;
      mean_b += b.pixels[i] / 64.0;
      max_diff = std::max(max_diff, std::abs(a.pixels[i] - b.pixels[i]));
    }
    if (iris) {
      EXPECT_LE(max_diff, 2) << Dump(a) << "\n" << Dump(b);
      EXPECT_NEAR(b.integration_s, 2.0 * a.integration_s, 1e-9);
    } else {
      EXPECT_NEAR(mean_b / mean_a, 0.5, 0.05) << Dump(a) << "\n" << Dump(b);
      EXPECT_EQ(a.integration_s, b.integration_s);
    }
  }
}

TEST_P(LineCameraTest, IrisHidesWhetherTheBackgroundIsLightOrDark) {
  // thesis figure 5.3: with the scene in the light sensor's view, a light and a dark wall give
  // closer images than their reflectances would.
  CameraParams c = Clean();
  c.iris_scene_weight = 1.0;
  SceneAppearance dark, light;
  light.wall = {2.0 * dark.wall.r, 2.0 * dark.wall.g, 2.0 * dark.wall.b};
  auto cam_dark = Make(c, dark);
  auto cam_light = Make(c, light);
  Frame a, b;
  Rng rng(1);
  const Pose2 robot{0.4, 0.2, kPi / 2};
  cam_dark->Render(robot, nullptr, Lighting{}, rng, &a);
  cam_light->Render(robot, nullptr, Lighting{}, rng, &b);
  EXPECT_NEAR(a.pixels[32], b.pixels[32], 2) << Dump(a) << "\n" << Dump(b);
  EXPECT_NEAR(b.irradiance[32] / a.irradiance[32], 2.0, 0.05);
}

TEST_P(LineCameraTest, StripeContrastFallsSteadilyAsSpinSpeedRises) {
  CameraParams c = Clean();
  auto cam = Make(c);
  const double dist = 0.5;
  const auto [lo, hi] = GoalPixels(dist);
  const int a = lo + 2, b = hi - 2;
  double previous = 1e9;
  std::string dumps;
  int subframes_at_one_rev = 0;
  double first = 0.0, last = 0.0;
  for (double dps : {0.0, 30.0, 60.0, 120.0, 240.0, 360.0}) {
    const auto substeps = SpinSubsteps(FacingGoal(dist), Vec2(0.1, 0.1), dps, 0.2, 21);
    Frame f;
    Rng rng(3);
    cam->RenderMotion(substeps, false, Lighting{}, rng, &f);
    const double contrast = StripeContrast(f, a, b);
    dumps += std::to_string(dps) + " dps (" + std::to_string(f.subframes) +
             " sub-frames): " + Dump(f) + "\n";
    EXPECT_LT(contrast, previous) << dumps;
    previous = contrast;
    if (dps == 0.0) first = contrast;
    last = contrast;
    if (dps == 360.0) subframes_at_one_rev = f.subframes;
  }
  EXPECT_GT(first, 20.0) << dumps;
  EXPECT_LT(last, 0.1 * first) << dumps;
  EXPECT_GE(subframes_at_one_rev, 16) << dumps;
}

TEST_P(LineCameraTest, CloseBallFadesInWithDistance) {
  auto cam = Make(Clean());
  const Pose2 robot{0.4, 0.2, kPi / 2};
  Frame none;
  Rng rng(1);
  cam->Render(robot, nullptr, Lighting{}, rng, &none);
  std::vector<double> centre;
  std::string dumps;
  // the camera is 3 mm above the ball's top: the ball rises through the rows of the vertical
  // spread as it moves away (8 rows, so the fade comes in steps: sample across them).
  for (double d : {0.052, 0.07, 0.13}) {
    const Vec2 ball(0.4, 0.2 + 0.01 + d);
    Frame f;
    cam->Render(robot, &ball, Lighting{}, rng, &f);
    // the ball's share of the centre pixels, unit-light irradiance (free of the iris)
    centre.push_back(0.5 * (f.irradiance[31] + f.irradiance[32]) -
                     0.5 * (none.irradiance[31] + none.irradiance[32]));
    dumps += std::to_string(d) + ": " + Dump(f) + "\n";
  }
  for (std::size_t i = 1; i < centre.size(); ++i) EXPECT_GT(centre[i], centre[i - 1]) << dumps;
  EXPECT_GT(centre.back(), 4.0 * centre.front()) << dumps;
}

TEST_P(LineCameraTest, ShadedPatchDarkensWhatIsInIt) {
  auto cam = Make(Clean());
  const Pose2 robot{0.4, 0.2, kPi / 2};
  const Vec2 ball(0.4, 0.5);
  Lighting plain, shaded;
  shaded.patches.push_back({ball, 0.05, 0.4, 0.01});  // shades the ball, not the wall behind
  Frame a, b, none;
  Rng rng(1);
  cam->Render(robot, &ball, plain, rng, &a);
  cam->Render(robot, &ball, shaded, rng, &b);
  cam->Render(robot, nullptr, plain, rng, &none);
  const double ball_plain = a.irradiance[32] - none.irradiance[32] * 0.0;
  ASSERT_GT(a.irradiance[32], 1.5 * none.irradiance[32]);
  // the pixel mixes ball rows (shaded) and wall rows above it (not shaded)
  EXPECT_LT(b.irradiance[32], 0.75 * ball_plain);
  EXPECT_GT(b.irradiance[32], 0.4 * ball_plain);
  EXPECT_NEAR(b.irradiance[2] / a.irradiance[2], 1.0, 1e-6);
  // shading the turret too lowers the light sensor (the iris opens)
  Lighting turret = shaded;
  turret.patches.push_back({robot.Position(), 0.05, 0.5, 0.01});
  Frame c;
  cam->Render(robot, &ball, turret, rng, &c);
  EXPECT_GT(c.integration_s, b.integration_s);
}

TEST_P(LineCameraTest, StillMotionEqualsStillFrame) {
  auto cam = Make(CameraParams{});
  const Pose2 robot = FacingGoal(0.4);
  const Vec2 ball(0.55, 0.4);
  std::vector<world::Substep> still = {{0.0, robot, ball}, {0.2, robot, ball}};
  Frame a, b;
  Rng r1(9), r2(9);
  cam->Render(robot, &ball, Lighting{}, r1, &a);
  cam->RenderMotion(still, true, Lighting{}, r2, &b);
  EXPECT_EQ(b.subframes, 1);
  EXPECT_EQ(a.pixels, b.pixels);
}

// All sub-frames of a blurred frame are drawn in one pass, each into its own band: the result
// must be the mean of the same views rendered one by one as still frames.
TEST_P(LineCameraTest, BlurredFrameIsTheMeanOfItsSubframesRenderedAlone) {
  CameraParams c = Clean();
  auto cam = Make(c);
  const Pose2 robot = FacingGoal(0.4);
  const Vec2 ball(0.62, 0.38);
  for (double dps : {90.0, 360.0}) {
    for (const Lighting& light : {Lighting{}, Lighting{1.0, {{ball, 0.05, 0.5, 0.01}}}}) {
      const auto substeps = SpinSubsteps(robot, ball, dps, 0.2, 21);
      Rng rng(17), replay(17);
      Frame blurred;
      cam->RenderMotion(substeps, true, light, rng, &blurred);
      ASSERT_GT(blurred.subframes, 4);
      const int n = blurred.subframes;
      const double t1 = substeps.back().t_s, t0 = t1 - blurred.integration_s;
      std::vector<double> mean(blurred.irradiance.size(), 0.0);
      for (int k = 0; k < n; ++k) {
        const double t = t0 + blurred.integration_s * (k + replay.Uniform()) / n;
        const Vec2 b = BallAt(substeps, t);
        Frame still;
        Rng unused(1);
        cam->Render(RobotAt(substeps, t), &b, light, unused, &still);
        for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += still.irradiance[i] / n;
      }
      for (std::size_t i = 0; i < mean.size(); ++i)
        EXPECT_NEAR(blurred.irradiance[i], mean[i], 1e-6 + 1e-6 * mean[i])
            << dps << " dps, pixel " << i << ", " << light.patches.size() << " patches";
    }
  }
}

// Cameras of different backends (or several of one) may share a thread: each rebinds its own
// context, so interleaved frames equal those of a camera used alone.
TEST_P(LineCameraTest, CamerasSharingAThreadDoNotDisturbEachOther) {
  std::string why;
  const GlBackend other = GetParam() == GlBackend::kEgl ? GlBackend::kOsMesa : GlBackend::kEgl;
  CameraParams c = Clean();
  auto alone = Make(c);
  auto mine = Make(c);
  std::unique_ptr<LineCamera> theirs;
  if (RenderAvailable(other, &why)) {
    CameraParams o = c;
    o.gl = other;
    o.output_pixels = 32;
    theirs = MakeLineCamera(o, world_, SceneAppearance{});
  }
  Rng poses(5);
  for (int i = 0; i < 6; ++i) {
    const Pose2 robot{poses.Uniform(0.1, 0.7), poses.Uniform(0.1, 0.6), poses.Uniform(-kPi, kPi)};
    const Vec2 ball(poses.Uniform(0.1, 0.7), poses.Uniform(0.1, 0.6));
    const auto substeps = SpinSubsteps(robot, ball, 200.0, 0.2, 11);
    Frame a, b, x;
    Rng r1(i), r2(i), r3(i);
    alone->RenderMotion(substeps, true, Lighting{}, r1, &a);
    if (theirs) theirs->Render(robot, &ball, Lighting{}, r3, &x);
    mine->RenderMotion(substeps, true, Lighting{}, r2, &b);
    if (theirs) theirs->RenderMotion(substeps, true, Lighting{}, r3, &x);
    EXPECT_EQ(a.pixels, b.pixels) << "frame " << i;
    EXPECT_EQ(a.irradiance, b.irradiance) << "frame " << i;
  }
}

TEST_P(LineCameraTest, SameSeedSameBytesAndGoldenHash) {
  CameraParams c;
  c.seed = 42;
  auto one = Make(c);
  auto two = Make(c);
  Fnv1a hash_one, hash_two;
  for (LineCamera* cam : {one.get(), two.get()}) {
    Rng rng(2026);
    Fnv1a& h = cam == one.get() ? hash_one : hash_two;
    for (int i = 0; i < 12; ++i) {
      const Pose2 robot{rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6), rng.Uniform(-kPi, kPi)};
      const Vec2 ball(rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6));
      Lighting light;
      light.level = rng.Uniform(0.5, 1.5);
      if (i % 3 == 0) light.patches.push_back({ball, 0.06, 0.5, 0.02});
      Frame f;
      if (i % 2 == 0) {
        cam->Render(robot, &ball, light, rng, &f);
      } else {
        const auto sub = SpinSubsteps(robot, ball, rng.Uniform(-360.0, 360.0), 0.2, 11);
        cam->RenderMotion(sub, true, light, rng, &f);
      }
      h.Add(f.pixels.data(), f.pixels.size());
    }
  }
  EXPECT_EQ(hash_one.value(), hash_two.value());
  // GL: pinned with Mesa 22.3.6 llvmpipe (Debian 12); another Mesa may round differently. The
  // ray caster has its own (it agrees with GL to within a grey level or two, not bit for bit).
  const std::uint64_t golden =
      GetParam() == GlBackend::kRaycast ? 0x5c8543db5be44a3fULL : 0x345767b76cb45723ULL;
  EXPECT_EQ(hash_one.value(), golden) << "golden hash changed: 0x" << std::hex << hash_one.value();
}

TEST_P(LineCameraTest, DifferentCameraSeedsDifferInNonUniformityOnly) {
  CameraParams c1, c2;
  c1.seed = 1;
  c2.seed = 2;
  c1.noise_sd = c2.noise_sd = 0.0;
  auto a = Make(c1), b = Make(c2);
  Frame fa, fb;
  Rng r1(1), r2(1);
  const Pose2 robot = FacingGoal(0.3);
  a->Render(robot, nullptr, Lighting{}, r1, &fa);
  b->Render(robot, nullptr, Lighting{}, r2, &fb);
  EXPECT_NE(fa.pixels, fb.pixels);
  EXPECT_EQ(fa.irradiance, fb.irradiance);
}

// Dataset workers make and use a camera on their own thread; it is destroyed on the main thread
// after the worker has ended. Frames equal those of a camera on the main thread.
TEST_P(LineCameraTest, CameraMadeAndUsedOnAWorkerThreadMatchesTheMainThread) {
  const Pose2 robot = FacingGoal(0.35);
  const Vec2 ball(0.6, 0.33);
  const auto substeps = SpinSubsteps(robot, ball, 300.0, 0.2, 11);
  auto main_camera = Make(CameraParams{});
  Frame want, want_blur;
  Rng r1(3);
  main_camera->Render(robot, &ball, Lighting{}, r1, &want);
  main_camera->RenderMotion(substeps, true, Lighting{}, r1, &want_blur);
  std::unique_ptr<LineCamera> worker_camera;
  Frame got, got_blur;
  std::thread worker([&] {
    worker_camera = Make(CameraParams{});
    Rng r2(3);
    worker_camera->Render(robot, &ball, Lighting{}, r2, &got);
    worker_camera->RenderMotion(substeps, true, Lighting{}, r2, &got_blur);
  });
  worker.join();
  EXPECT_EQ(want.pixels, got.pixels);
  EXPECT_EQ(want_blur.pixels, got_blur.pixels);
  worker_camera.reset();
  Frame again;
  Rng r3(3);
  main_camera->Render(robot, &ball, Lighting{}, r3, &again);  // the main camera is unharmed
  EXPECT_EQ(want.pixels, again.pixels);
}

// Studies make, use and destroy a camera per cell on every worker thread at once, and evolve
// makes each worker's camera on the main thread: cameras made, used and destroyed on two threads
// at the same time, and cameras handed from the thread that made them to another, give the same
// frames as one thread (under ThreadSanitizer this is the test that finds unsynchronised work
// inside Mesa between one thread's context destruction and another's drawing).
TEST_P(LineCameraTest, CamerasOnTwoThreadsAtOnceGiveTheFramesOfOneThread) {
  constexpr int kCells = 12, kFrames = 10;
  CameraParams c;
  ApplyCameraModel(CameraModel::kThesisK213, &c);
  auto cell_hash = [&](int thread, int cell, LineCamera& cam) {
    Rng rng(DeriveSeed(99, {static_cast<std::uint64_t>(thread), static_cast<std::uint64_t>(cell)}));
    Fnv1a h;
    for (int i = 0; i < kFrames; ++i) {
      const Pose2 robot{rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6), rng.Uniform(-kPi, kPi)};
      const Vec2 ball(rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6));
      const auto substeps = SpinSubsteps(robot, ball, rng.Uniform(-360.0, 360.0), 0.1, 8);
      Frame f;
      cam.RenderMotion(substeps, true, Lighting{}, rng, &f);
      h.Add(f.pixels.data(), f.pixels.size());
    }
    return h.value();
  };
  std::vector<std::uint64_t> want(2 * kCells), got(2 * kCells), handed(2 * kCells);
  for (int t = 0; t < 2; ++t) {
    for (int k = 0; k < kCells; ++k) {
      auto cam = Make(c);
      want[t * kCells + k] = cell_hash(t, k, *cam);
    }
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < kCells; ++k) {
        auto cam = Make(c);
        got[t * kCells + k] = cell_hash(t, k, *cam);
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(got, want);
  // made here; used and destroyed on a worker while the other worker draws
  std::vector<std::unique_ptr<LineCamera>> made(2 * kCells);
  for (auto& m : made) m = Make(c);
  threads.clear();
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < kCells; ++k) {
        handed[t * kCells + k] = cell_hash(t, k, *made[t * kCells + k]);
        made[t * kCells + k].reset();
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(handed, want);
  auto after = Make(c);
  EXPECT_EQ(cell_hash(0, 0, *after), want[0]);
}

// The thesis_k213 model's options, each changing the frame as docs/camera.md describes.
TEST_P(LineCameraTest, ThesisIrisLagsSoTheSameSceneGivesDifferentMeans) {
  // the same scene in ten frames: the idealised iris gives one integration time (one mean up to
  // noise); the lagging iris, adapted to earlier views that differ, a spread of them, while the
  // light sensor's reading stays the same (mean intensity is no function of the reading)
  const Pose2 robot = FacingGoal(0.4);
  const Vec2 ball(0.65, 0.32);
  for (CameraModel model : {CameraModel::kIdealised, CameraModel::kThesisK213}) {
    CameraParams c = Clean();
    c.iris_lag_s = 0.2;
    c.iris_history_sd = 0.5;
    if (model == CameraModel::kIdealised) c.iris_history_sd = 0.0;
    auto cam = Make(c);
    double lo = 1e9, hi = 0.0, mean_lo = 1e9, mean_hi = 0.0;
    for (int i = 0; i < 10; ++i) {
      Rng rng(100 + i);
      Frame f;
      cam->Render(robot, &ball, Lighting{}, rng, &f);
      lo = std::min(lo, f.integration_s);
      hi = std::max(hi, f.integration_s);
      const double mean = std::accumulate(f.pixels.begin(), f.pixels.end(), 0.0) / 64.0;
      mean_lo = std::min(mean_lo, mean);
      mean_hi = std::max(mean_hi, mean);
      Frame again;
      Rng rng2(100 + i);
      cam->Render(robot, &ball, Lighting{}, rng2, &again);
      EXPECT_EQ(f.pixels, again.pixels);  // deterministic in the frame's Rng
      EXPECT_NEAR(f.light_sensor, again.light_sensor, 0.0);
    }
    if (model == CameraModel::kIdealised) {
      EXPECT_EQ(lo, hi);
      EXPECT_EQ(mean_lo, mean_hi);
    } else {
      EXPECT_GT(hi / lo, 1.2);
      EXPECT_GT(mean_hi / mean_lo, 1.2);
    }
  }
}

TEST_P(LineCameraTest, ThesisIrisRangeLetsTheLightLevelThrough) {
  // within the idealised range a light level of 0.4 is compensated; the K213's narrower range
  // (iris.min/max_integration_s) runs out and the image darkens
  const Pose2 robot = FacingGoal(0.45);
  const Vec2 ball(0.6, 0.3);
  Lighting dim;
  dim.level = 0.4;
  for (CameraModel model : {CameraModel::kIdealised, CameraModel::kThesisK213}) {
    CameraParams c = Clean();
    if (model == CameraModel::kThesisK213) {
      c.min_integration_s = 0.025;
      c.max_integration_s = 0.1;
    }
    auto cam = Make(c);
    Frame a, b;
    Rng r1(5), r2(5);
    cam->Render(robot, &ball, Lighting{}, r1, &a);
    cam->Render(robot, &ball, dim, r2, &b);
    const double mean_a = std::accumulate(a.pixels.begin(), a.pixels.end(), 0.0);
    const double mean_b = std::accumulate(b.pixels.begin(), b.pixels.end(), 0.0);
    if (model == CameraModel::kIdealised) {
      EXPECT_NEAR(mean_b / mean_a, 1.0, 0.02) << Dump(a) << "\n" << Dump(b);
    } else {
      EXPECT_EQ(b.integration_s, c.max_integration_s);
      EXPECT_NEAR(mean_b / mean_a, 0.4 * c.max_integration_s / a.integration_s, 0.03)
          << Dump(a) << "\n"
          << Dump(b);
    }
  }
}

TEST_P(LineCameraTest, ThesisResponseKneeCompressesOnlyBrightPixels) {
  const Pose2 robot = FacingGoal(0.45);
  const Vec2 ball(0.55, 0.33);
  CameraParams linear = Clean();
  linear.gain = 4.0;  // the ball near full scale
  CameraParams knee = linear;
  knee.response_knee = 170.0;
  auto a = Make(linear), b = Make(knee);
  Frame fa, fb;
  Rng r1(1), r2(1);
  a->Render(robot, &ball, Lighting{}, r1, &fa);
  b->Render(robot, &ball, Lighting{}, r2, &fb);
  int compressed = 0;
  for (int i = 0; i < 64; ++i) {
    if (fa.pixels[i] <= 170) {
      EXPECT_EQ(fa.pixels[i], fb.pixels[i]) << i;
    } else {
      EXPECT_LE(fb.pixels[i], fa.pixels[i]) << i;
      EXPECT_GE(fb.pixels[i], 170) << i;
    }
    if (fa.pixels[i] >= 200) {
      EXPECT_LT(fb.pixels[i], fa.pixels[i]) << i;
      ++compressed;
    }
  }
  EXPECT_GT(compressed, 2) << Dump(fa);
}

TEST_P(LineCameraTest, FixedPatternGainIsFixedPerCameraSeedAndScalesWithPrnu) {
  const Pose2 robot = FacingGoal(0.3);
  auto frame = [&](std::uint64_t seed, double prnu, int rng_seed) {
    CameraParams c = Clean();
    c.seed = seed;
    c.prnu_sd = prnu;
    Frame f;
    Rng rng(rng_seed);
    Make(c)->Render(robot, nullptr, Lighting{}, rng, &f);
    return f;
  };
  const Frame flat = frame(1, 0.0, 1);
  const Frame a = frame(7, 0.05, 1), b = frame(7, 0.05, 2), other = frame(8, 0.05, 1);
  EXPECT_EQ(a.pixels, b.pixels);  // fixed by the camera seed, not drawn per frame
  EXPECT_NE(a.pixels, other.pixels);
  auto spread = [&](const Frame& f) {
    double s = 0.0;
    for (int i = 0; i < 64; ++i) s += std::abs(f.pixels[i] - flat.pixels[i]);
    return s;
  };
  EXPECT_GT(spread(frame(7, 0.05, 1)), 1.3 * spread(frame(7, 0.03, 1)));
}

TEST_P(LineCameraTest, ThesisGradientBrightensOneEndOfThePitch) {
  CameraParams even = Clean();
  CameraParams graded = even;
  graded.light_gradient = 0.2;  // +x end 10% brighter, -x end 10% darker than the centre
  auto a = Make(even), b = Make(graded);
  const double mid_y = 0.5 * world_.pitch.width_m;
  for (double theta : {0.0, kPi}) {
    // facing the +x wall (the goal's) or the -x wall from the centre
    const Pose2 robot{0.5 * world_.pitch.length_m, mid_y + 0.12, theta};
    Frame fa, fb;
    Rng r1(1), r2(1);
    a->Render(robot, nullptr, Lighting{}, r1, &fa);
    b->Render(robot, nullptr, Lighting{}, r2, &fb);
    const double ratio = fb.irradiance[5] / fa.irradiance[5];
    EXPECT_NEAR(ratio, theta == 0.0 ? 1.1 : 0.9, 0.01) << theta;
  }
}

TEST_P(LineCameraTest, ThesisRobotShadowDarkensACloseBallNotAFarOne) {
  CameraParams plain = Clean();
  plain.iris = false;  // compare irradiance at one exposure
  plain.gl = GetParam();
  CameraParams shadow = plain;
  shadow.robot_shadow_factor = 0.5;
  shadow.robot_shadow_edge_m = 0.15;
  // a camera at the ball's centre height sees the ball's face in every row (the shipped raised
  // turret looks over a ball closer than about 10 cm, thesis 4.2)
  world::WorldParams low = world_;
  low.robot.camera_height_m = 0.035;
  auto a = MakeLineCamera(plain, low, SceneAppearance{});
  auto b = MakeLineCamera(shadow, low, SceneAppearance{});
  const Pose2 robot{0.3, 0.35, 0.0};
  auto ball_ratio = [&](double dist_m) {
    const Vec2 ball = robot.Position() + Vec2(dist_m, 0.0);
    Frame fa, fb;
    Rng r1(1), r2(1);
    a->Render(robot, &ball, Lighting{}, r1, &fa);
    b->Render(robot, &ball, Lighting{}, r2, &fb);
    return fb.irradiance[32] / fa.irradiance[32];
  };
  // both renderers light the ball's impostor at its plane (the tangent circle, r^2/d in front of
  // the centre, d the camera's distance): here 10.3 cm beyond the robot's rim, so 0.5 + 0.5 x
  // 10.3 / 15 = 0.84 of the light
  const double r = world_.ball.radius_m, fwd = world_.robot.camera_forward_m;
  const double d = 0.14 - fwd;
  const double plane = fwd + d - r * r / d;
  const double close = ball_ratio(0.14), far = ball_ratio(0.35);
  EXPECT_NEAR(close, 0.5 + 0.5 * (plane - world_.robot.radius_m) / 0.15, 0.01);
  EXPECT_LT(close, 0.9);
  EXPECT_NEAR(far, 1.0, 1e-9);
}

TEST_P(LineCameraTest, ThesisModelSameSeedSameBytesAndGoldenHash) {
  CameraParams c;
  ApplyCameraModel(CameraModel::kThesisK213, &c);
  auto one = Make(c);
  auto two = Make(c);
  Fnv1a hash_one, hash_two;
  for (LineCamera* cam : {one.get(), two.get()}) {
    Rng rng(2027);
    Fnv1a& h = cam == one.get() ? hash_one : hash_two;
    for (int i = 0; i < 12; ++i) {
      const Pose2 robot{rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6), rng.Uniform(-kPi, kPi)};
      const Vec2 ball(rng.Uniform(0.1, 0.7), rng.Uniform(0.1, 0.6));
      Lighting light;
      light.level = rng.Uniform(0.5, 1.5);
      if (i % 3 == 0) light.patches.push_back({ball, 0.06, 0.5, 0.02});
      Frame f;
      if (i % 2 == 0) {
        cam->Render(robot, &ball, light, rng, &f);
      } else {
        const auto sub = SpinSubsteps(robot, ball, rng.Uniform(-360.0, 360.0), 0.2, 11);
        cam->RenderMotion(sub, true, light, rng, &f);
      }
      h.Add(f.pixels.data(), f.pixels.size());
    }
  }
  EXPECT_EQ(hash_one.value(), hash_two.value());
  const std::uint64_t golden =
      GetParam() == GlBackend::kRaycast ? 0x7c421ecda21965c2ULL : 0x30557048abb6d271ULL;
  EXPECT_EQ(hash_one.value(), golden) << "golden hash changed: 0x" << std::hex << hash_one.value();
}

INSTANTIATE_TEST_SUITE_P(Backends, LineCameraTest,
                         ::testing::Values(GlBackend::kOsMesa, GlBackend::kEgl,
                                           GlBackend::kRaycast),
                         [](const ::testing::TestParamInfo<GlBackend>& param) {
                           return std::string(GlBackendName(param.param));
                         });

TEST(LineCameraFactory, ParsesBackendNames) {
  GlBackend b = GlBackend::kAuto;
  for (GlBackend want : {GlBackend::kAuto, GlBackend::kOsMesa, GlBackend::kEgl}) {
    ASSERT_TRUE(ParseGlBackend(GlBackendName(want), &b));
    EXPECT_EQ(b, want);
  }
  EXPECT_FALSE(ParseGlBackend("opengl", &b));
}

TEST(LineCameraFactory, AutoPicksOsMesaWhenPresentElseEgl) {
  std::string why;
  if (!RenderAvailable(&why)) GTEST_SKIP() << why;
  const world::WorldParams w;
  auto cam = MakeLineCamera(CameraParams{}, w, SceneAppearance{});
  EXPECT_STREQ(cam->name(), RenderAvailable(GlBackend::kOsMesa, &why) ? "osmesa" : "egl");
}

// Bad values are refused where they are read (config::ValidateCamera, tests/config); the
// factory checks the sizes the renderer relies on again, as an invariant.
TEST(LineCameraFactory, UncheckedSizesBreakAnInvariant) {
  world::WorldParams w;
  CameraParams c;
  c.gl = GlBackend::kRaycast;
  w.robot.camera_fov_deg = 0.0;
  EXPECT_THROW(MakeLineCamera(c, w, SceneAppearance{}), InvariantError);
  w = {};
  c.output_pixels = 24;
  EXPECT_THROW(MakeLineCamera(c, w, SceneAppearance{}), InvariantError);
  c = {};
  c.gl = GlBackend::kRaycast;
  w.robot.camera_pixels = 2000;
  EXPECT_THROW(MakeLineCamera(c, w, SceneAppearance{}), InvariantError);
  w = {};
  c.rows = 0;
  EXPECT_THROW(MakeLineCamera(c, w, SceneAppearance{}), InvariantError);
  c = {};
  c.gl = GlBackend::kRaycast;
  EXPECT_NE(MakeLineCamera(c, w, SceneAppearance{}), nullptr);
}

// Without a library each backend says what to install; auto says both.
TEST(LineCameraFactoryDeathTest, MissingLibrariesSayWhatToInstall) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  auto probe = [](const char* env, const char* path, GlBackend backend) {
    setenv(env, path, 1);
    std::string why;
    const bool ok = RenderAvailable(backend, &why);
    std::fputs(why.c_str(), stderr);
    std::exit(ok ? 0 : 3);
  };
  EXPECT_EXIT(probe("EVOBALL_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", GlBackend::kOsMesa),
              ::testing::ExitedWithCode(3), "libosmesa6");
  EXPECT_EXIT(probe("EVOBALL_EGL_LIBRARY", "/nonexistent/libEGL.so.1", GlBackend::kEgl),
              ::testing::ExitedWithCode(3), "libegl-mesa0");
  EXPECT_EXIT(
      {
        setenv("EVOBALL_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", 1);
        probe("EVOBALL_EGL_LIBRARY", "/nonexistent/libEGL.so.1", GlBackend::kAuto);
      },
      ::testing::ExitedWithCode(3), "libosmesa6.*libegl-mesa0");
  // auto without OSMesa falls back to EGL
  if (!RenderAvailable(GlBackend::kEgl, nullptr)) return;
  EXPECT_EXIT(
      {
        setenv("EVOBALL_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", 1);
        const world::WorldParams w;
        auto cam = MakeLineCamera(CameraParams{}, w, SceneAppearance{});
        std::fputs(cam->name(), stderr);
        std::exit(4);
      },
      ::testing::ExitedWithCode(4), "egl");
}

}  // namespace
}  // namespace evoball::render
