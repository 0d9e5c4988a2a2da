// The overrides and the interface of the bullet backend: the robot follows the measured
// odometry, IR readings come from the measured tables, substeps and virtual sensors are wired,
// and bad parameters or starts are rejected.

#include "sim/bullet/bullet_backend.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/error.h"
#include "core/fast_normal.h"
#include "core/rng.h"
#include "sim/bullet/factory.h"
#include "test_model.h"
#include "world/ir_model.h"
#include "world/odometry_model.h"

namespace evoball::sim {
namespace {

using world::MotorCommand;
using world::TrialStart;

TEST(BulletBackend, RobotFollowsTheSampledOdometry) {
  auto model = testing::MakeTestModel(0.0005);  // noisy wheels: the samples matter
  BulletBackend b(BulletParams{}, model);
  TrialStart ts;
  ts.robot = {0.3, 0.3, 0.4};
  ts.has_ball = false;
  const std::uint64_t seed = 42;
  b.Reset(ts, seed);
  Rng motion = world::TrialRng(seed, world::TrialStream::kMotion);  // the backend's motion stream
  const double D = model->params.robot.wheel_base_m;
  Pose2 expected = ts.robot;
  for (MotorCommand c : {MotorCommand{7, 7}, MotorCommand{5, 7}, MotorCommand{7, 2},
                         MotorCommand{0, 7}, MotorCommand{1, 1}}) {
    const Pose2 before = b.observation().robot;
    b.Step(c);
    const Pose2 want = before.Compose(world::SampleMotion(*model->odometry, c, D, motion));
    const Pose2& got = b.observation().robot;
    EXPECT_NEAR(got.x, want.x, 0.0003);
    EXPECT_NEAR(got.y, want.y, 0.0003);
    EXPECT_NEAR(WrapAngle(got.theta - want.theta), 0.0, DegToRad(0.3));
    expected = want;
  }
  EXPECT_NEAR(b.observation().robot.x, expected.x, 0.0003);
}

TEST(BulletBackend, PerturbedWheelsReplaceTheTable) {
  auto model = testing::MakeTestModel(0.0005);
  BulletParams p;
  p.wheels = WheelSource::kPerturbed;
  p.wheel_left_gain = 1.04;
  p.wheel_right_gain = 0.97;
  p.wheel_left_offset_mps = 0.0004;
  p.wheel_dead_band_mps = 0.025;
  p.wheel_slip_sd = 0.05;
  BulletBackend b(p, model);
  TrialStart ts;
  ts.robot = {0.3, 0.3, 0.4};
  ts.has_ball = false;
  const std::uint64_t seed = 42;
  b.Reset(ts, seed);
  Rng motion = world::TrialRng(seed, world::TrialStream::kMotion);
  const world::WheelErrors e{1.04, 0.97, 0.0004, 0.0, 0.025, 0.05};
  for (MotorCommand c : {MotorCommand{7, 7}, MotorCommand{5, 7}, MotorCommand{4, 7},
                         MotorCommand{0, 7}, MotorCommand{7, 7}}) {
    const Pose2 before = b.observation().robot;
    b.Step(c);
    const Pose2 want = before.Compose(world::PerturbedMotion(e, model->params.robot, c, motion));
    const Pose2& got = b.observation().robot;
    EXPECT_NEAR(got.x, want.x, 0.0003);
    EXPECT_NEAR(got.y, want.y, 0.0003);
    EXPECT_NEAR(WrapAngle(got.theta - want.theta), 0.0, DegToRad(0.3));
  }
  // the perturbation matters: the same commands with the table go elsewhere.
  BulletBackend table(BulletParams{}, model);
  table.Reset(ts, seed);
  for (int i = 0; i < 5; ++i) table.Step({7, 7});
  b.Reset(ts, seed);
  for (int i = 0; i < 5; ++i) b.Step({7, 7});
  EXPECT_GT((table.observation().robot.Position() - b.observation().robot.Position()).norm(),
            0.001);
}

TEST(BulletBackend, WheelAndIrGainsScaleTheTables) {
  auto model = testing::MakeTestModel(0.0005);
  BulletParams p;
  p.wheel_left_gain = 0.9;
  p.ir_gain = 0.5;
  p.ir_noise_scale = 0.0;
  BulletBackend b(p, model);
  TrialStart ts;
  ts.robot = {0.05, 0.3, kPi};
  ts.ball = {0.3, 0.3};
  b.Reset(ts, 9);
  std::array<double, world::kNumIr> want{};
  world::ComputeIr(*model->ir, model->params, ts.robot, &ts.ball, nullptr, &want, 0.5);
  EXPECT_EQ(b.observation().ir, want);
  Rng motion = world::TrialRng(9, world::TrialStream::kMotion);
  const world::WheelStats& s = model->odometry->entries[6][6];
  const double dl = 0.9 * (s.left_mean_m + s.left_sd_m * FastNormal(motion));
  const double dr = s.right_mean_m + s.right_sd_m * FastNormal(motion);
  b.Step({6, 6});
  const Pose2 want_pose =
      ts.robot.Compose(world::ArcMotion(dl, dr, model->params.robot.wheel_base_m));
  EXPECT_NEAR(b.observation().robot.x, want_pose.x, 0.0003);
  EXPECT_NEAR(WrapAngle(b.observation().robot.theta - want_pose.theta), 0.0, DegToRad(0.3));
}

TEST(BulletBackend, IrReadingsComeFromTheMeasuredTables) {
  auto model = testing::MakeTestModel();
  BulletBackend b(BulletParams{}, model);
  TrialStart ts;
  ts.robot = {0.05, 0.3, kPi};  // facing the wall x = 0 at 21.5 mm
  ts.ball = {0.3, 0.3};
  const std::uint64_t seed = 9;
  b.Reset(ts, seed);
  Rng ir = world::TrialRng(seed, world::TrialStream::kIr);  // the backend's IR noise stream
  std::array<double, world::kNumIr> want{};
  world::ComputeIr(*model->ir, model->params, ts.robot, &ts.ball, &ir, &want);
  EXPECT_EQ(b.observation().ir, want);
  EXPECT_GT(b.observation().ir[2], 0.3);  // front sensors see the wall
  EXPECT_GT(b.observation().ir[3], 0.3);
  // After a step: the readings for the pose the physics produced.
  b.Step({3, 3});
  const Vec2 ball = b.observation().ball;
  world::ComputeIr(*model->ir, model->params, b.observation().robot, &ball, &ir, &want);
  EXPECT_EQ(b.observation().ir, want);
}

TEST(BulletBackend, SubstepsCoverTheStep) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel());
  EXPECT_EQ(b.substeps_per_step(), 48);
  EXPECT_DOUBLE_EQ(b.substep_s(), 0.2 / 48);
  TrialStart ts;
  ts.robot = {0.3, 0.3, 0.0};
  ts.ball = {0.6, 0.5};
  b.Reset(ts, 1);
  ASSERT_EQ(b.substeps().size(), 1u);
  EXPECT_EQ(b.substeps()[0].robot.x, 0.3);
  b.Step({7, 7});
  const auto subs = b.substeps();
  ASSERT_EQ(subs.size(), 49u);
  EXPECT_EQ(subs[0].t_s, 0.0);
  EXPECT_NEAR(subs.back().t_s, 0.2, 1e-12);
  for (std::size_t i = 1; i < subs.size(); ++i) {
    EXPECT_GT(subs[i].t_s, subs[i - 1].t_s);
    EXPECT_GE(subs[i].robot.x, subs[i - 1].robot.x);  // driving forward
  }
  EXPECT_EQ(subs.back().robot.x, b.observation().robot.x);
  EXPECT_EQ(subs.back().ball.x(), b.observation().ball.x());
  EXPECT_EQ(b.observation().step, 1);
  EXPECT_EQ(b.observation().command.left, 7);
  EXPECT_EQ(b.name(), "bullet");
}

// Counts calls and reports what it was given.
class FakeSensors final : public world::VirtualSensorModel {
 public:
  explicit FakeSensors(int* calls, std::size_t* substeps) : calls_(calls), substeps_(substeps) {}
  world::VirtualReadings Sense(const world::SenseContext& c, Rng& rng) noexcept override {
    ++*calls_;
    *substeps_ = c.substeps.size();
    world::VirtualReadings r;
    r.ball_detector = c.has_ball ? 1.0 : 0.0;
    r.ball_position = rng.Uniform();
    return r;
  }

 private:
  int* calls_;
  std::size_t* substeps_;
};

TEST(BulletBackend, VirtualSensorsAreCalledEveryStepWithTheSubsteps) {
  auto model = testing::MakeTestModel();
  int calls = 0, made = 0;
  std::size_t subs = 0;
  model->sensors = [&] {
    ++made;
    return std::make_unique<FakeSensors>(&calls, &subs);
  };
  BulletBackend b(BulletParams{}, model);
  EXPECT_EQ(made, 1);  // one sensor model per backend
  TrialStart ts;
  ts.robot = {0.3, 0.3, 0.0};
  b.Reset(ts, 3);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(b.observation().sensors.ball_detector, 1.0);
  b.Step({5, 5});
  b.Step({5, 5});
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(subs, 49u);
  const double first = b.observation().sensors.ball_position;
  b.Reset(ts, 3);
  b.Step({5, 5});
  b.Step({5, 5});
  EXPECT_EQ(b.observation().sensors.ball_position, first);  // the sensor stream is the trial's
}

TEST(BulletBackend, NoBallScene) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel());
  TrialStart ts;
  ts.robot = {0.3, 0.3, 0.0};
  ts.has_ball = false;
  b.Reset(ts, 1);
  for (int i = 0; i < 5; ++i) b.Step({7, 7});
  EXPECT_FALSE(b.observation().has_ball);
  EXPECT_FALSE(b.observation().contacts.robot_ball);
  EXPECT_GT(b.observation().robot.x, 0.37);
}

TEST(BulletBackend, BadMassesAreRejected) {
  auto heavy = testing::MakeTestModel();
  heavy->params.ball.mass_kg = -0.057;
  EXPECT_THROW(MakeBulletBackend(BulletParams{}, heavy), InputError);
}

TEST(BulletBackend, BadStartsAreRejected) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel());
  TrialStart ts;
  ts.robot = {0.01, 0.3, 0.0};  // overlaps the wall x = 0
  EXPECT_THROW(b.Reset(ts, 1), InputError);
  ts.robot = {0.3, 0.3, 0.0};
  ts.ball = {0.9, 0.3};  // outside the pitch
  EXPECT_THROW(b.Reset(ts, 1), InputError);
  ts.ball = {0.33, 0.3};  // inside the robot
  EXPECT_THROW(b.Reset(ts, 1), InputError);
  ts.ball = {0.5, 0.3};
  EXPECT_NO_THROW(b.Reset(ts, 1));
}

}  // namespace
}  // namespace evoball::sim
