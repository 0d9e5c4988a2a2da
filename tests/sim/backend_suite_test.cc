// The shared backend suite (declared in backend_suite.h), instantiated here for lut.

#include "backend_suite.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "sim/lut/factory.h"

namespace evoball::testing {
namespace {

using world::MotorCommand;
using world::TrialStart;

constexpr MotorCommand kFullAhead{7, 7};  // +10 units both wheels
constexpr MotorCommand kSpinLeft{0, 7};   // -10 / +10

TrialStart Start(double x, double y, double heading_deg, Vec2 ball = {0.2, 0.2},
                 bool has_ball = true) {
  TrialStart s;
  s.robot = {x, y, DegToRad(heading_deg)};
  s.ball = ball;
  s.has_ball = has_ball;
  return s;
}

std::vector<double> RunTrial(world::Backend& b, const TrialStart& start, std::uint64_t seed,
                             int n) {
  b.Reset(start, seed);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    b.Step({(i / 7) % 8, (i / 3) % 8});
    const world::Observation& o = b.observation();
    out.insert(out.end(), {o.robot.x, o.robot.y, o.robot.theta, o.ball.x(), o.ball.y()});
    out.insert(out.end(), o.ir.begin(), o.ir.end());
  }
  return out;
}

TEST_P(BackendSuite, SameSeedSameTrajectory) {
  auto a = Make();
  auto b = Make();
  const TrialStart s = Start(0.3, 0.3, 20.0, {0.5, 0.4});
  const std::vector<double> ra = RunTrial(*a, s, 42, 60);
  EXPECT_EQ(ra, RunTrial(*b, s, 42, 60));
  EXPECT_EQ(ra, RunTrial(*a, s, 42, 60));  // the same instance after another Reset
  EXPECT_NE(ra, RunTrial(*a, s, 43, 60));  // another seed: other noise
}

TEST_P(BackendSuite, DrivingIntoAWallEndsOrStopsThere) {
  auto b = Make();
  const world::WorldParams& w = SuiteModel()->params;
  b->Reset(Start(0.4, 0.35, 0.0, {0.15, 0.15}, false), 1);
  bool touched = false;
  for (int i = 0; i < 200 && b->observation().termination == world::Termination::kNone; ++i) {
    b->Step(kFullAhead);
    touched = touched || b->observation().contacts.robot_wall;
  }
  const world::Observation& o = b->observation();
  EXPECT_TRUE(touched);
  EXPECT_TRUE(o.termination == world::Termination::kRobotWall ||
              o.termination == world::Termination::kNone);
  EXPECT_LE(o.robot.x, w.pitch.length_m - w.robot.radius_m + 1e-3);
  EXPECT_GT(o.robot.x, w.pitch.length_m - w.robot.radius_m - 0.02);
}

TEST_P(BackendSuite, SpinningOnTheSpotKeepsPosition) {
  auto b = Make();
  b->Reset(Start(0.4, 0.35, 0.0, {0.15, 0.15}), 3);
  double turned = 0.0, last = b->observation().robot.theta;
  for (int i = 0; i < 50; ++i) {
    b->Step(kSpinLeft);
    turned += WrapAngle(b->observation().robot.theta - last);
    last = b->observation().robot.theta;
  }
  const world::Observation& o = b->observation();
  EXPECT_LT(std::hypot(o.robot.x - 0.4, o.robot.y - 0.35), 0.01);
  EXPECT_GT(turned, 2.0 * kPi);  // several turns: 32 mm of wheel travel per step
}

TEST_P(BackendSuite, TurnRateLimitReplacesFastTurnsWithTheNearestSlowerCommand) {
  auto limited_model = std::make_shared<world::RobotModel>(*SuiteModel());
  limited_model->params.robot.max_turn_dps = 60.0;  // -10/+10 units turn at 173 degrees/s
  auto limited = GetParam().make(limited_model);
  auto free = Make();
  auto reference = Make();
  const TrialStart s = Start(0.4, 0.35, 0.0, {0.15, 0.15});
  for (world::Backend* b : {limited.get(), free.get(), reference.get()}) b->Reset(s, 5);
  const MotorCommand slow{2, 4};  // -3 / +3 units: 52 degrees/s, the nearest within 60
  double turned_limited = 0.0, turned_free = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double before_limited = limited->observation().robot.theta;
    const double before_free = free->observation().robot.theta;
    limited->Step(kSpinLeft);
    free->Step(kSpinLeft);
    reference->Step(slow);
    EXPECT_EQ(limited->observation().command.left, slow.left);
    EXPECT_EQ(limited->observation().command.right, slow.right);
    EXPECT_EQ(limited->observation().robot.theta, reference->observation().robot.theta);
    EXPECT_EQ(limited->observation().robot.x, reference->observation().robot.x);
    turned_limited += std::abs(WrapAngle(limited->observation().robot.theta - before_limited));
    turned_free += std::abs(WrapAngle(free->observation().robot.theta - before_free));
  }
  EXPECT_LT(turned_limited, 0.5 * turned_free);
  EXPECT_GT(turned_limited, 0.0);
}
TEST_P(BackendSuite, IrRisesNearWallsAndTheBall) {
  auto b = Make();
  const world::WorldParams& w = SuiteModel()->params;
  const double r = w.robot.radius_m;
  auto front = [&](const TrialStart& s) {
    double sum = 0.0;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      b->Reset(s, seed);
      sum += 0.5 * (b->observation().ir[2] + b->observation().ir[3]);
    }
    return sum / 10;
  };
  const double open = front(Start(0.4, 0.35, 0.0, {0.15, 0.15}));
  const double wall = front(Start(w.pitch.length_m - r - 0.008, 0.35, 0.0, {0.15, 0.15}));
  const double ball = front(Start(0.4, 0.35, 0.0, {0.4 + r + w.ball.radius_m + 0.005, 0.35}));
  EXPECT_LT(open, 0.05);
  EXPECT_GT(wall, 0.4);
  EXPECT_GT(ball, 0.2);
  // The side sensor sees a wall to the left.
  b->Reset(Start(0.4, w.pitch.width_m - r - 0.008, 0.0, {0.15, 0.15}), 1);
  EXPECT_GT(b->observation().ir[0], 0.3);
  EXPECT_LT(b->observation().ir[5], 0.05);
}

TEST_P(BackendSuite, PushingTheBallMovesIt) {
  auto b = Make();
  const world::WorldParams& w = SuiteModel()->params;
  const double gap = w.robot.radius_m + w.ball.radius_m + 0.01;
  b->Reset(Start(0.2, 0.35, 0.0, {0.2 + gap, 0.35}), 5);
  bool pushed = false;
  for (int i = 0; i < 20; ++i) {
    b->Step({6, 6});
    pushed = pushed || b->observation().contacts.robot_ball;
  }
  EXPECT_TRUE(pushed);
  EXPECT_GT(b->observation().ball.x(), 0.2 + gap + 0.05);
  EXPECT_NEAR(b->observation().ball.y(), 0.35, 0.05);
}

TEST_P(BackendSuite, NoNaNAndEverythingStaysInThePitch) {
  auto b = Make();
  const world::WorldParams& w = SuiteModel()->params;
  Rng rng(11);
  const double r = w.robot.radius_m, br = w.ball.radius_m;
  for (int trial = 0; trial < 10; ++trial) {
    b->Reset(Start(0.2 + 0.04 * trial, 0.3, 36.0 * trial, {0.5, 0.4}), trial);
    for (int i = 0; i < 300; ++i) {
      b->Step({rng.UniformInt(0, 7), rng.UniformInt(0, 7)});
      const world::Observation& o = b->observation();
      ASSERT_NE(o.termination, world::Termination::kNumericError);
      ASSERT_TRUE(std::isfinite(o.robot.x) && std::isfinite(o.robot.y) &&
                  std::isfinite(o.robot.theta));
      ASSERT_GE(o.robot.x, r - 1e-6);
      ASSERT_LE(o.robot.x, w.pitch.length_m - r + 1e-6);
      ASSERT_GE(o.robot.y, r - 1e-6);
      ASSERT_LE(o.robot.y, w.pitch.width_m - r + 1e-6);
      ASSERT_GE(o.ball.x(), br - 1e-6);
      ASSERT_LE(o.ball.x(), w.pitch.length_m - br + 1e-6);
      ASSERT_GE(o.ball.y(), br - 1e-6);
      ASSERT_LE(o.ball.y(), w.pitch.width_m - br + 1e-6);
      for (double v : o.ir) {
        ASSERT_GE(v, 0.0);
        ASSERT_LE(v, 1.0);
      }
      if (o.termination != world::Termination::kNone) break;
    }
  }
}

TEST_P(BackendSuite, ResetRejectsBadStarts) {
  auto b = Make();
  EXPECT_THROW(b->Reset(Start(0.01, 0.35, 0.0), 1), InputError);  // overlaps the wall x = 0
  EXPECT_THROW(b->Reset(Start(0.4, 0.9, 0.0), 1), InputError);    // outside the pitch
  EXPECT_THROW(b->Reset(Start(0.4, 0.35, 0.0, {0.43, 0.35}), 1), InputError);  // on the ball
  EXPECT_THROW(b->Reset(Start(0.4, 0.35, 0.0, {0.8, 0.35}), 1), InputError);   // ball in wall
  EXPECT_NO_THROW(b->Reset(Start(0.4, 0.35, 0.0, {0.6, 0.35}), 1));
}

TEST_P(BackendSuite, SubstepsSpanTheStep) {
  auto b = Make();
  b->Reset(Start(0.4, 0.35, 0.0, {0.15, 0.15}), 1);
  ASSERT_GE(b->substeps().size(), 1u);
  const Pose2 before = b->observation().robot;
  b->Step({7, 5});
  const auto sub = b->substeps();
  ASSERT_GE(sub.size(), 2u);
  EXPECT_NEAR(sub.front().robot.x, before.x, 1e-9);
  EXPECT_NEAR(sub.back().robot.x, b->observation().robot.x, 1e-9);
  EXPECT_NEAR(sub.back().robot.y, b->observation().robot.y, 1e-9);
  EXPECT_NEAR(sub.back().t_s, SuiteModel()->params.robot.control_step_s, 1e-9);
  for (std::size_t i = 1; i < sub.size(); ++i) EXPECT_GT(sub[i].t_s, sub[i - 1].t_s);
}

TEST_P(BackendSuite, NothingHappensAfterTermination) {
  auto b = Make();
  b->Reset(Start(0.4, 0.35, 0.0, {0.15, 0.15}, false), 1);
  for (int i = 0; i < 200 && b->observation().termination == world::Termination::kNone; ++i)
    b->Step(kFullAhead);
  if (b->observation().termination == world::Termination::kNone) GTEST_SKIP() << "no termination";
  const world::Observation before = b->observation();
  b->Step({0, 0});
  EXPECT_EQ(b->observation().step, before.step);
  EXPECT_EQ(b->observation().robot.x, before.robot.x);
}

// Records the first number of the stream each Sense call gets, and reads nothing.
class StreamRecorder final : public world::VirtualSensorModel {
 public:
  explicit StreamRecorder(std::vector<std::uint64_t>* draws) : draws_(draws) {}
  world::VirtualReadings Sense(const world::SenseContext&, Rng& rng) noexcept override {
    draws_->push_back(rng.Next());
    return {};
  }

 private:
  std::vector<std::uint64_t>* draws_;
};

TEST_P(BackendSuite, VirtualSensorsDrawFromTheSensorStream) {
  // Every backend hands the sensor model the trial's TrialStream::kSensor stream, so that the
  // same trial seed gives the same sensor noise in lut and bullet.
  std::vector<std::uint64_t> draws;
  auto model = std::make_shared<world::RobotModel>(*SuiteModel());
  model->sensors = [&draws] { return std::make_unique<StreamRecorder>(&draws); };
  auto b = GetParam().make(model);
  b->Reset(Start(0.4, 0.35, 0.0), 42);
  b->Step(kFullAhead);
  ASSERT_FALSE(draws.empty()) << "the sensor model was never asked";
  EXPECT_EQ(draws[0], world::TrialRng(42, world::TrialStream::kSensor).Next())
      << "the sensor model's stream is not TrialRng(seed, TrialStream::kSensor)";
}

INSTANTIATE_TEST_SUITE_P(Lut, BackendSuite,
                         ::testing::Values(BackendCase{
                             "lut",
                             [](std::shared_ptr<const world::RobotModel> m) {
                               return sim::MakeLutBackend(sim::LutParams{}, std::move(m));
                             }}),
                         BackendCaseName);

}  // namespace
}  // namespace evoball::testing
