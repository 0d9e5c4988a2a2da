// The GL-free half of the camera: optics weights, interpolation, patches, iris, response.

#include "render/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "render/factory.h"

namespace evoball::render {
namespace {

TEST(CameraModel, WeightsSumToOneAndFollowTheAperture) {
  CameraParams c;
  c.oversample = 4;
  world::RobotParams robot;
  const Optics o = MakeOptics(c, robot);
  ASSERT_EQ(o.columns, 64 * c.oversample);
  EXPECT_NEAR(std::accumulate(o.row_weight.begin(), o.row_weight.end(), 0.0), 1.0, 1e-12);
  // the point spread peaks at the line of sight and is symmetric
  EXPECT_GT(o.row_weight[o.rows / 2], o.row_weight[0]);
  EXPECT_NEAR(o.row_weight[0], o.row_weight[o.rows - 1], 1e-12);
  for (int p = 0; p < 64; ++p) {
    double sum = 0.0;
    for (int k = 0; k < c.oversample; ++k) sum += o.column_weight[p * c.oversample + k];
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // 0.96 fill factor: the outer columns see less of the pixel than the inner ones
  EXPECT_LT(o.column_weight[0], o.column_weight[1]);
  EXPECT_NEAR(o.column_tan.front(), -o.column_tan.back(), 1e-12);
}

TEST(CameraModel, PixelOfAngleIsAPinhole) {
  EXPECT_DOUBLE_EQ(PixelOfAngle(0.0, 36.0, 64), 32.0);
  EXPECT_NEAR(PixelOfAngle(18.0, 36.0, 64), 0.0, 1e-12);
  EXPECT_NEAR(PixelOfAngle(-18.0, 36.0, 64), 64.0, 1e-12);
  EXPECT_NEAR(PixelOfAngle(9.0, 36.0, 64),
              32.0 * (1.0 - std::tan(DegToRad(9)) / std::tan(DegToRad(18))), 1e-12);
}

TEST(CameraModel, InterpolatesSubstepsTheShortWayRound) {
  std::vector<world::Substep> s = {{0.0, {0.1, 0.2, 3.0}, {0.5, 0.5}},
                                   {0.2, {0.3, 0.2, -3.0}, {0.7, 0.5}}};
  const Pose2 mid = RobotAt(s, 0.1);
  EXPECT_NEAR(mid.x, 0.2, 1e-12);
  EXPECT_NEAR(std::abs(mid.theta), kPi, 1e-9);  // through pi, not through 0
  EXPECT_NEAR(BallAt(s, 0.05).x(), 0.55, 1e-12);
  EXPECT_NEAR(RobotAt(s, -1.0).x, 0.1, 1e-12);
  EXPECT_NEAR(RobotAt(s, 5.0).x, 0.3, 1e-12);
}

TEST(CameraModel, SubstepAtGivesRobotAtAndBallAtFromAnyStartingSubstep) {
  // 21 substeps with a repeated time, a heading across +-pi and a moving ball
  std::vector<world::Substep> s;
  for (int i = 0; i < 21; ++i) {
    const double t = 0.01 * (i == 7 ? 6 : i);
    s.push_back(
        {t, {0.1 + 0.01 * i, 0.2 - 0.003 * i, WrapAngle(2.9 + 0.05 * i)}, {0.5 + 0.002 * i, 0.4}});
  }
  const auto same = [&](double t, std::size_t* from) {
    Pose2 robot;
    Vec2 ball;
    SubstepAt(s, t, from, &robot, &ball);
    const Pose2 r = RobotAt(s, t);
    const Vec2 b = BallAt(s, t);
    return robot.x == r.x && robot.y == r.y && robot.theta == r.theta && ball == b;
  };
  Rng rng(3);
  std::size_t increasing = 0;
  for (int k = 0; k < 400; ++k) {
    // increasing times (before, inside and after the substeps), each search from the last
    const double t = -0.02 + 0.25 * k / 400.0;
    EXPECT_TRUE(same(t, &increasing)) << "t " << t;
    // any time from any starting substep (later ones than t included)
    std::size_t from = rng.UniformInt(0, 20);
    const double u = rng.Uniform(-0.01, 0.21);
    EXPECT_TRUE(same(u, &from)) << "t " << u;
    EXPECT_LE(from, 19u);
  }
  EXPECT_GT(increasing, 0u);
  const std::vector<world::Substep> one = {{0.0, {0.1, 0.2, 1.0}, {0.5, 0.5}}};
  std::size_t from = 0;
  Pose2 robot;
  Vec2 ball;
  SubstepAt(one, 0.3, &from, &robot, &ball);
  EXPECT_EQ(robot.theta, 1.0);
  EXPECT_EQ(ball, Vec2(0.5, 0.5));
}

TEST(CameraModel, PatchesAndIris) {
  Lighting l;
  l.patches.push_back({Vec2(0.0, 0.0), 0.1, 0.5, 0.1});
  EXPECT_DOUBLE_EQ(PatchFactor(l, {0.05, 0.0}), 0.5);
  EXPECT_NEAR(PatchFactor(l, {0.15, 0.0}), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(PatchFactor(l, {0.3, 0.0}), 1.0);
  CameraParams c;
  EXPECT_NEAR(IntegrationTime(c, 1.0), c.reference_integration_s, 1e-15);
  EXPECT_NEAR(IntegrationTime(c, 0.5), 2.0 * c.reference_integration_s, 1e-15);
  EXPECT_EQ(IntegrationTime(c, 1e-6), c.max_integration_s);
  EXPECT_EQ(IntegrationTime(c, 1e6), c.min_integration_s);
  c.iris = false;
  EXPECT_EQ(IntegrationTime(c, 0.1), c.reference_integration_s);
}

TEST(CameraModel, SubframesFollowTheMotion) {
  CameraParams c;
  world::RobotParams robot;
  const auto spin = SpinSubsteps({0.4, 0.35, 0.0}, {0.6, 0.35}, 360.0, 0.2, 21);
  const double px = MotionPixels(c, robot, spin, false, 0.15, 0.2);
  // 18 degrees of turn = 32 pixels, plus the camera's 10 mm lever arm
  EXPECT_GT(px, 32.0);
  EXPECT_LT(px, 36.0);
  EXPECT_EQ(SubframeCount(c, px), static_cast<int>(std::ceil(px)));
  EXPECT_EQ(SubframeCount(c, 0.0), 1);
  c.motion_blur = false;
  EXPECT_EQ(SubframeCount(c, px), 1);
}

TEST(CameraModel, SubsamplingPicksTheCentreMostPixel) {
  EXPECT_EQ(SubsampledSource(0, 64, 32), 1);
  EXPECT_EQ(SubsampledSource(31, 64, 32), 63);
  EXPECT_EQ(SubsampledSource(0, 64, 16), 2);
  EXPECT_EQ(SubsampledSource(15, 64, 16), 62);
  EXPECT_EQ(SubsampledSource(5, 64, 64), 5);
}

TEST(CameraModel, ResponseQuantisesAndSaturates) {
  CameraParams c;
  c.noise_sd = 0.0;
  Frame f;
  f.irradiance = {0.0, 0.1, 10.0, 0.5};
  const std::vector<double> prnu(4, 1.0);
  Rng rng(1);
  c.output_pixels = 4;
  ApplyResponse(c, Lighting{}, prnu, c.reference_integration_s, rng, &f);
  ASSERT_EQ(f.pixels.size(), 4u);
  EXPECT_EQ(f.pixels[0], 0);
  EXPECT_EQ(f.pixels[1], static_cast<int>(std::nearbyint(255.0 * c.gain * 0.1)));
  EXPECT_EQ(f.pixels[2], 255);
}

TEST(CameraModel, KneeIsTheIdentityBelowItAndSaturatesSoftlyAbove) {
  CameraParams c;
  for (double v : {0.0, 100.0, 254.0, 300.0}) EXPECT_EQ(ResponseCurve(c, v), v);  // idealised
  c.response_knee = 170.0;
  EXPECT_EQ(ResponseCurve(c, 100.0), 100.0);
  EXPECT_EQ(ResponseCurve(c, 170.0), 170.0);
  // slope 1 at the knee, then less; never beyond 255
  EXPECT_NEAR(ResponseCurve(c, 171.0) - 170.0, 1.0, 0.01);
  EXPECT_LT(ResponseCurve(c, 220.0), 220.0);
  EXPECT_GT(ResponseCurve(c, 220.0), ResponseCurve(c, 200.0));
  EXPECT_LT(ResponseCurve(c, 1000.0), 255.0);
  EXPECT_NEAR(ResponseCurve(c, 255.0), 170.0 + 85.0 * (1.0 - std::exp(-1.0)), 1e-12);
}

TEST(CameraModel, LaggingIrisScalesTheReadingByItsHistory) {
  CameraParams c;
  EXPECT_FALSE(IrisHasHistory(c));
  EXPECT_EQ(IrisAdaptedReading(c, 0.8, 2.0), 0.8);
  c.iris_lag_s = 0.2;
  c.iris_frame_interval_s = 0.2;
  EXPECT_FALSE(IrisHasHistory(c));  // a lag without a history spread changes nothing
  c.iris_history_sd = 0.5;
  ASSERT_TRUE(IrisHasHistory(c));
  EXPECT_NEAR(IrisLagWeight(c), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(IrisAdaptedReading(c, 0.8, 1.0), 0.8 * std::exp(0.5 * std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(IrisAdaptedReading(c, 0.8, -1.0), 0.8 * std::exp(-0.5 * std::exp(-1.0)), 1e-12);
  c.iris = false;  // no iris, nothing adapts
  EXPECT_FALSE(IrisHasHistory(c));
}

TEST(CameraModel, GradientAndRobotShadowShapeTheLight) {
  const world::WorldParams world;
  CameraParams c;
  Lighting in, out;
  in.level = 0.7;
  in.patches.push_back({Vec2(0.1, 0.1), 0.05, 0.5, 0.01});
  CameraLighting(c, world, in, &out);  // idealised: the frame's light as it is
  EXPECT_TRUE(out.gradient_per_m.isZero());
  EXPECT_EQ(out.patches.size(), 1u);
  EXPECT_EQ(out.level, 0.7);
  c.light_gradient = 0.2;
  CameraLighting(c, world, in, &out);
  const double l = world.pitch.length_m, w = world.pitch.width_m;
  EXPECT_NEAR(PatchFactor(out, {0.5 * l, 0.5 * w}), 1.0, 1e-12);
  EXPECT_NEAR(PatchFactor(out, {l, 0.3}), 1.1, 1e-12);
  EXPECT_NEAR(PatchFactor(out, {0.0, 0.3}), 0.9, 1e-12);
  EXPECT_NEAR(PatchFactor(out, {0.1, 0.1}), 0.5 * (1.0 + 0.2 * (0.1 - 0.5 * l) / l), 1e-12);
  c.light_gradient_deg = 90.0;  // along +y
  CameraLighting(c, world, in, &out);
  EXPECT_NEAR(PatchFactor(out, {0.3, w}), 1.0 + 0.2 * 0.5 * w / l, 1e-12);

  const Pose2 robot{0.4, 0.35, 1.0};
  Lighting shadow;
  AddRobotShadow(c, world.robot, robot, &shadow);  // factor 1: no shadow
  EXPECT_TRUE(shadow.patches.empty());
  c.robot_shadow_factor = 0.5;
  c.robot_shadow_edge_m = 0.06;
  AddRobotShadow(c, world.robot, robot, &shadow);
  ASSERT_EQ(shadow.patches.size(), 1u);
  const double rim = world.robot.radius_m;
  EXPECT_NEAR(PatchFactor(shadow, robot.Position() + Vec2(rim, 0.0)), 0.5, 1e-12);
  EXPECT_NEAR(PatchFactor(shadow, robot.Position() + Vec2(rim + 0.03, 0.0)), 0.75, 1e-12);
  EXPECT_EQ(PatchFactor(shadow, robot.Position() + Vec2(rim + 0.07, 0.0)), 1.0);
}

TEST(CameraModel, ThesisModelSetsItsValuesAndIdealisedRestoresTheDefaults) {
  CameraParams c;
  c.gain = 2.0;  // not part of a model: kept
  ApplyCameraModel(CameraModel::kThesisK213, &c);
  EXPECT_EQ(c.model, CameraModel::kThesisK213);
  EXPECT_EQ(c.gain, 2.0);
  EXPECT_LT(c.max_integration_s / c.min_integration_s, 40.0);  // narrower than the idealised
  EXPECT_GT(c.iris_lag_s, 0.0);
  EXPECT_GT(c.iris_history_sd, 0.0);
  EXPECT_LT(c.response_knee, 255.0);
  EXPECT_GT(c.prnu_sd, CameraParams{}.prnu_sd);
  EXPECT_GT(c.light_gradient, 0.0);
  EXPECT_LT(c.robot_shadow_factor, 1.0);
  ApplyCameraModel(CameraModel::kIdealised, &c);
  CameraParams want;
  want.gain = 2.0;
  EXPECT_EQ(c.min_integration_s, want.min_integration_s);
  EXPECT_EQ(c.max_integration_s, want.max_integration_s);
  EXPECT_EQ(c.iris_lag_s, want.iris_lag_s);
  EXPECT_EQ(c.iris_history_sd, want.iris_history_sd);
  EXPECT_EQ(c.response_knee, want.response_knee);
  EXPECT_EQ(c.prnu_sd, want.prnu_sd);
  EXPECT_EQ(c.light_gradient, want.light_gradient);
  EXPECT_EQ(c.robot_shadow_factor, want.robot_shadow_factor);
  EXPECT_EQ(c.robot_shadow_edge_m, want.robot_shadow_edge_m);
  EXPECT_EQ(c.model, CameraModel::kIdealised);
}

}  // namespace
}  // namespace evoball::render
