// The renderer draws the geometry world::ComputeView computes: for
// 1,000 random poses the ball's and the goal's pixel extents, rendered alone over the vertical
// spread, agree with the geometric angular extents within one pixel.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/factory.h"
#include "world/visibility.h"

namespace evoball::render {
namespace {

struct Extent {
  bool any = false;
  int first = 0;  // first pixel with at least half its width covered
  int last = 0;   // last such pixel
};

Extent Covered(const std::vector<double>& coverage) {
  Extent e;
  for (int i = 0; i < static_cast<int>(coverage.size()); ++i) {
    if (coverage[i] < 0.5) continue;
    if (!e.any) e.first = i;
    e.any = true;
    e.last = i;
  }
  return e;
}

class VisibilityAgreement : public ::testing::TestWithParam<GlBackend> {};

TEST_P(VisibilityAgreement, RenderedExtentsMatchComputeViewOn1000Poses) {
  std::string why;
  if (!RenderAvailable(GetParam(), &why)) GTEST_SKIP() << why;
  const world::WorldParams world;
  CameraParams params;
  params.gl = GetParam();
  auto cam = MakeLineCamera(params, world, SceneAppearance{});
  const double fov = world.robot.camera_fov_deg;
  const int n = world.robot.camera_pixels;
  const double spread = world.robot.camera_vertical_spread_deg;
  Rng rng(20261213);
  int ball_checked = 0, goal_checked = 0, worst_ball = 0, worst_goal = 0;
  std::vector<double> coverage;
  for (int trial = 0; trial < 1000; ++trial) {
    const double margin = world.robot.radius_m + 0.005;
    const Pose2 robot{rng.Uniform(margin, world.pitch.length_m - margin),
                      rng.Uniform(margin, world.pitch.width_m - margin), rng.Uniform(-kPi, kPi)};
    // half the balls in front of the robot (so that many are seen), half anywhere.
    Vec2 ball;
    for (int attempt = 0;; ++attempt) {
      if (trial % 2 == 0 && attempt < 20) {
        const double d = rng.Uniform(0.07, 0.6), a = robot.theta + DegToRad(rng.Uniform(-22, 22));
        ball = robot.Position() + d * Vec2(std::cos(a), std::sin(a));
      } else {
        ball = {rng.Uniform(0.0, world.pitch.length_m), rng.Uniform(0.0, world.pitch.width_m)};
      }
      const double r = world.ball.radius_m;
      const bool inside = ball.x() > r && ball.y() > r && ball.x() < world.pitch.length_m - r &&
                          ball.y() < world.pitch.width_m - r;
      if (inside && (ball - robot.Position()).norm() > world.robot.radius_m + r + 0.001) break;
    }
    const world::CameraView view = world::ComputeView(world, robot, &ball);
    const std::string where = "trial " + std::to_string(trial) + " robot " +
                              std::to_string(robot.x) + "," + std::to_string(robot.y) + "," +
                              std::to_string(robot.theta) + " ball " + std::to_string(ball.x()) +
                              "," + std::to_string(ball.y());
    for (SceneObject object : {SceneObject::kBall, SceneObject::kGoal}) {
      const world::ObjectView& v = object == SceneObject::kBall ? view.ball : view.goal;
      cam->Coverage(robot, &ball, object, spread, &coverage);
      const Extent e = Covered(coverage);
      const double left = PixelOfAngle(v.clipped_left_deg, fov, n);
      const double right = PixelOfAngle(v.clipped_right_deg, fov, n);
      const bool wide = v.visible() && right - left >= 1.5;
      if (!v.visible()) {
        EXPECT_FALSE(e.any && e.last - e.first >= 1) << where << " object " << int(object);
        continue;
      }
      if (!wide) continue;  // slivers: half-pixel coverage is not defined well enough
      ASSERT_TRUE(e.any) << where << " object " << int(object);
      const int err = static_cast<int>(
          std::ceil(std::max(std::abs(e.first - left), std::abs(e.last + 1 - right)) - 1e-9));
      EXPECT_LE(std::abs(e.first - left), 1.0) << where << " object " << int(object);
      EXPECT_LE(std::abs(e.last + 1 - right), 1.0) << where << " object " << int(object);
      if (object == SceneObject::kBall) {
        ++ball_checked;
        worst_ball = std::max(worst_ball, err);
      } else {
        ++goal_checked;
        worst_goal = std::max(worst_goal, err);
      }
    }
  }
  EXPECT_GE(ball_checked, 300);
  EXPECT_GE(goal_checked, 150);
  std::printf("compared %d ball and %d goal extents; worst edge error %d and %d pixels\n",
              ball_checked, goal_checked, worst_ball, worst_goal);
}

INSTANTIATE_TEST_SUITE_P(Backends, VisibilityAgreement,
                         ::testing::Values(GlBackend::kOsMesa, GlBackend::kEgl,
                                           GlBackend::kRaycast),
                         [](const ::testing::TestParamInfo<GlBackend>& param) {
                           return std::string(GlBackendName(param.param));
                         });

}  // namespace
}  // namespace evoball::render
