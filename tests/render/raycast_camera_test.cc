// The ray caster's two column loops (one column at a time, and eight at a time in AVX-512) give
// the same bits: every frame's irradiance, pixels, integration time and sub-frame count, over
// random poses (ball near and far, in view and out, goal in view, spinning up to 400 degrees/s)
// on camera variants that take each of the vector loop's paths (table look-ups by permute and by
// gather, column counts that are and are not multiples of 8, one row, shifted samples).

#include "render/raycast_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "render/camera_model.h"
#include "render/factory.h"
#include "render/line_camera.h"

namespace evoball::render {
namespace {

struct Variant {
  std::string name;
  CameraParams camera;
  world::WorldParams world;
  Vec2 shift{0.0, 0.0};
};

std::vector<Variant> Variants() {
  std::vector<Variant> out;
  out.push_back({"idealised", {}, {}, {}});
  Variant thesis{"thesis_k213", {}, {}, {}};
  ApplyCameraModel(CameraModel::kThesisK213, &thesis.camera);
  out.push_back(thesis);
  Variant one{"oversample 1, 1 row", {}, {}, {}};
  one.camera.oversample = 1;
  one.camera.rows = 1;
  out.push_back(one);
  Variant three{"oversample 3 (not a multiple of 8), 5 rows", {}, {}, {}};
  three.camera.oversample = 3;
  three.camera.rows = 5;
  three.world.robot.camera_pixels = 36;
  three.camera.output_pixels = 36;
  out.push_back(three);
  Variant tall{"20 rows over 9 degrees (look-up by gather), goal as high as the wall", {}, {}, {}};
  tall.camera.rows = 20;
  tall.world.robot.camera_vertical_spread_deg = 9.0;
  tall.world.pitch.goal_height_m = tall.world.pitch.wall_height_m;
  tall.camera.noise_sd = 0.0;
  out.push_back(tall);
  Variant narrow{"narrow stripes (18 of them), low camera", {}, {}, {}};
  narrow.world.pitch.goal_stripe_m = narrow.world.pitch.goal_width_m / 18.0;
  narrow.world.robot.camera_height_m = 0.03;
  out.push_back(narrow);
  out.push_back({"shifted samples", {}, {}, Vec2(0.3, -0.2)});
  return out;
}

// Bits of a frame, for exact comparison (doubles by their representation).
std::vector<std::uint64_t> Bits(const Frame& f) {
  std::vector<std::uint64_t> out;
  for (double e : f.irradiance) {
    std::uint64_t b = 0;
    std::memcpy(&b, &e, sizeof b);
    out.push_back(b);
  }
  for (std::uint8_t p : f.pixels) out.push_back(p);
  std::uint64_t t = 0;
  std::memcpy(&t, &f.integration_s, sizeof t);
  out.push_back(t);
  out.push_back(static_cast<std::uint64_t>(f.subframes));
  return out;
}

TEST(RaycastCamera, VectorAndScalarColumnLoopsGiveTheSameBits) {
  if (!RaycastIsaSupported(RaycastIsa::kAvx512))
    GTEST_SKIP() << "this machine has no AVX-512F and DQ: the scalar loop is the only one";
  constexpr int kFrames = 3000;
  for (const Variant& v : Variants()) {
    auto scalar =
        MakeRaycastCamera(v.camera, v.world, SceneAppearance{}, v.shift, RaycastIsa::kBaseline);
    auto vector =
        MakeRaycastCamera(v.camera, v.world, SceneAppearance{}, v.shift, RaycastIsa::kAvx512);
    Rng poses(17);
    Rng rng_a(5), rng_b(5);
    Frame a, b;
    int with_ball = 0, differing = 0;
    const double length = v.world.pitch.length_m, width = v.world.pitch.width_m;
    for (int i = 0; i < kFrames; ++i) {
      const Pose2 robot{poses.Uniform(0.04, length - 0.04), poses.Uniform(0.04, width - 0.04),
                        poses.Uniform(-kPi, kPi)};
      // the ball ahead (3 cm to 60 cm from the body, within +-30 degrees) on most frames,
      // anywhere on the others and when ahead is off the pitch
      const double turn = robot.theta + DegToRad(poses.Uniform(-30.0, 30.0));
      const double ahead =
          v.world.robot.radius_m + v.world.ball.radius_m + poses.Uniform(0.03, 0.6);
      Vec2 ball = robot.Position() + ahead * Vec2(std::cos(turn), std::sin(turn));
      const double r = v.world.ball.radius_m;
      const bool on_pitch =
          ball.x() > r && ball.x() < length - r && ball.y() > r && ball.y() < width - r;
      if (i % 5 == 0 || !on_pitch)
        ball = {poses.Uniform(r, length - r), poses.Uniform(r, width - r)};
      const bool has_ball = i % 7 != 3;
      with_ball += has_ball;
      if (i % 2 == 0) {
        scalar->Render(robot, has_ball ? &ball : nullptr, Lighting{}, rng_a, &a);
        vector->Render(robot, has_ball ? &ball : nullptr, Lighting{}, rng_b, &b);
      } else {
        const double spin = poses.Uniform(-400.0, 400.0);
        const auto substeps = SpinSubsteps(robot, ball, spin, v.world.robot.control_step_s, 21);
        scalar->RenderMotion(substeps, has_ball, Lighting{}, rng_a, &a);
        vector->RenderMotion(substeps, has_ball, Lighting{}, rng_b, &b);
      }
      if (Bits(a) != Bits(b)) {
        if (++differing <= 3)
          ADD_FAILURE() << v.name << ": frame " << i << " differs (robot " << robot.x << ", "
                        << robot.y << ", " << robot.theta << "; ball " << ball.x() << ", "
                        << ball.y() << (has_ball ? "" : ", not drawn") << ")";
      }
    }
    EXPECT_EQ(differing, 0) << v.name;
    EXPECT_GT(with_ball, kFrames / 2) << v.name;
  }
}

}  // namespace
}  // namespace evoball::render
