// Bullet physics: the ball rolls with the constant-torque deceleration, rebounds with
// the configured restitution, is deflected by an offset push, and a wall stops the robot.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/bullet/bullet_backend.h"
#include "sim/bullet/factory.h"
#include "test_model.h"

namespace evoball::sim {
namespace {

using world::MotorCommand;
using world::Termination;
using world::TrialStart;

constexpr MotorCommand kStop{3, 3};     // both wheels at level 0
constexpr MotorCommand kForward{7, 7};  // both wheels at +10 units (80 mm/s)

// Planar speeds at every substep while the ball rolls freely for steps control steps.
std::vector<double> RollAndRecordSpeeds(BulletBackend& b, int steps, std::vector<Vec2>* dirs) {
  std::vector<double> speeds;
  for (int s = 0; s < steps; ++s) {
    b.Step(kStop);
    const auto v = b.substep_ball_velocities();
    for (std::size_t i = 1; i < v.size(); ++i) {
      speeds.push_back(v[i].norm());
      if (dirs != nullptr) dirs->push_back(v[i]);
    }
  }
  return speeds;
}

// Least-squares slope of y against x.
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

// Measured deceleration of a ball launched rolling at v0 in direction dir.
double MeasureDeceleration(const BulletParams& params, const Vec2& start, const Vec2& v0,
                           double* heading_change_rad) {
  BulletBackend b(params, testing::MakeTestModel());
  TrialStart ts;
  ts.robot = {0.06, 0.64, 0.0};
  ts.ball = start;
  b.Reset(ts, 1);
  b.SetBallVelocity(v0, true);
  std::vector<Vec2> dirs;
  const std::vector<double> speeds = RollAndRecordSpeeds(b, 8, &dirs);
  std::vector<double> t, v;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (speeds[i] < 0.05) break;  // fit while clearly rolling
    t.push_back((i + 1) * b.substep_s());
    v.push_back(speeds[i]);
  }
  EXPECT_GT(t.size(), 100u);
  if (heading_change_rad != nullptr) {
    const Vec2& last = dirs[t.size() - 1];
    *heading_change_rad =
        std::abs(WrapAngle(std::atan2(last.y(), last.x()) - std::atan2(v0.y(), v0.x())));
  }
  return -Slope(t, v);
}

TEST(BulletPhysics, RollingDecelerationMatchesConstantTorqueModel) {
  const BulletParams p;
  const double k = p.ball_inertia_factor;
  const double expected = p.ball_rolling_resistance * 9.81 / (1.0 + k);  // a = Crr g / (1 + k)
  double turn = 0.0;
  const double along_x = MeasureDeceleration(p, {0.15, 0.35}, {0.3, 0.0}, &turn);
  EXPECT_NEAR(along_x, expected, 0.05 * expected);
  EXPECT_LT(turn, DegToRad(0.5));
  // Isotropic: a diagonal roll decelerates the same and keeps its direction.
  const double diagonal = MeasureDeceleration(p, {0.15, 0.15}, {0.2, 0.2}, &turn);
  EXPECT_NEAR(diagonal, expected, 0.05 * expected);
  EXPECT_LT(turn, DegToRad(0.5));
  // The deceleration scales with the configured coefficient.
  BulletParams p2 = p;
  p2.ball_rolling_resistance = 0.04;
  const double doubled = MeasureDeceleration(p2, {0.15, 0.35}, {0.3, 0.0}, nullptr);
  EXPECT_NEAR(doubled, 2.0 * expected, 0.1 * expected);
}

// Ratio of the rebound speed to the impact speed of a ball rolled at the wall x = 0.
double MeasureRestitution(const BulletParams& params, double speed) {
  BulletBackend b(params, testing::MakeTestModel());
  TrialStart ts;
  ts.robot = {0.7, 0.6, 0.0};
  ts.ball = {0.0325 + 0.001, 0.35};
  b.Reset(ts, 2);
  b.SetBallVelocity({-speed, 0.0}, true);
  std::vector<double> vx;
  bool contact = false;
  for (int s = 0; s < 4; ++s) {
    b.Step(kStop);
    contact = contact || b.observation().contacts.ball_wall;
    for (const Vec2& v : b.substep_ball_velocities().subspan(1)) vx.push_back(v.x());
  }
  EXPECT_TRUE(contact);
  std::size_t i = 0;
  while (i < vx.size() && vx[i] < 0.0) ++i;
  if (i == 0 || i == vx.size()) return 0.0;
  const double v_in = -vx[i - 1];
  double v_out = 0.0;
  for (; i < vx.size(); ++i) v_out = std::max(v_out, vx[i]);
  return v_out / v_in;
}

TEST(BulletPhysics, BallReboundsWithConfiguredRestitution) {
  BulletParams p;
  for (double e : {0.75, 0.5}) {
    p.ball_wall_restitution = e;
    for (double speed : {0.3, 0.1, 0.03}) {
      SCOPED_TRACE(::testing::Message() << "e=" << e << " speed=" << speed);
      EXPECT_NEAR(MeasureRestitution(p, speed), e, 0.1 * e);
    }
  }
}

TEST(BulletPhysics, BallWallContactIsReported) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel());
  TrialStart ts;
  ts.robot = {0.7, 0.6, 0.0};
  ts.ball = {0.1, 0.35};
  b.Reset(ts, 3);
  b.SetBallVelocity({-0.2, 0.0}, true);
  bool contact = false;
  for (int s = 0; s < 5; ++s) {
    b.Step(kStop);
    contact = contact || b.observation().contacts.ball_wall;
  }
  EXPECT_TRUE(contact);
  EXPECT_FALSE(b.observation().contacts.ball_in_goal);
}

// Lateral ball displacement after the robot drives straight at a ball offset sideways by dy.
double PushLateral(double dy, bool* touched, const BulletParams& params = BulletParams{}) {
  BulletBackend b(params, testing::MakeTestModel(0.0));
  TrialStart ts;
  ts.robot = {0.15, 0.35, 0.0};
  ts.ball = {0.15 + 0.0285 + 0.0325 + 0.01, 0.35 + dy};
  b.Reset(ts, 4);
  *touched = false;
  for (int s = 0; s < 15; ++s) {
    b.Step(kForward);
    *touched = *touched || b.observation().contacts.robot_ball;
  }
  EXPECT_EQ(b.observation().termination, Termination::kNone);
  EXPECT_NEAR(b.observation().robot.y, 0.35, 0.002);        // the servo keeps the robot on its line
  EXPECT_GT(b.observation().ball.x(), ts.ball.x() + 0.05);  // pushed forward
  return b.observation().ball.y() - ts.ball.y();
}

TEST(BulletPhysics, OffsetPushDeflectsTheBallAwayFromTheAxis) {
  bool touched = false;
  const double left = PushLateral(0.015, &touched);
  EXPECT_TRUE(touched);
  EXPECT_GT(left, 0.005);
  const double right = PushLateral(-0.015, &touched);
  EXPECT_TRUE(touched);
  EXPECT_LT(right, -0.005);
  EXPECT_NEAR(left, -right, 0.002);  // mirror-symmetric
  const double centred = PushLateral(0.0, &touched);
  EXPECT_TRUE(touched);
  EXPECT_NEAR(centred, 0.0, 0.001);  // a centred push stays on the axis
}

TEST(BulletPhysics, CylinderAndSphereProxyPushTheSame) {
  BulletParams cylinder;
  cylinder.robot_shape = RobotShape::kCylinder;
  bool touched = false;
  const double proxy = PushLateral(0.015, &touched);
  const double exact = PushLateral(0.015, &touched, cylinder);
  EXPECT_TRUE(touched);
  EXPECT_GT(exact, 0.005);
  EXPECT_NEAR(proxy, exact, 0.001);
}

TEST(BulletPhysics, RobotDrivenAtAWallStopsThere) {
  for (RobotShape shape : {RobotShape::kSphereProxy, RobotShape::kCylinder}) {
    SCOPED_TRACE(static_cast<int>(shape));
    BulletParams p;
    p.mode = BulletMode::kPhysics;
    p.robot_shape = shape;
    BulletBackend b(p, testing::MakeTestModel(0.0));
    TrialStart ts;
    ts.robot = {0.6, 0.2, 0.0};
    ts.has_ball = false;
    b.Reset(ts, 5);
    const double r = 0.0285, wall = 0.8 - r;
    bool touched = false;
    for (int s = 0; s < 30; ++s) {
      b.Step(kForward);
      touched = touched || b.observation().contacts.robot_wall;
      EXPECT_LT(b.observation().robot.x, wall + 0.001);
    }
    EXPECT_TRUE(touched);
    EXPECT_EQ(b.observation().termination, Termination::kNone);
    EXPECT_NEAR(b.observation().robot.x, wall, 0.001);
    EXPECT_NEAR(b.observation().robot.y, 0.2, 0.002);
    EXPECT_NEAR(b.observation().robot.theta, 0.0, DegToRad(1.0));
    EXPECT_LT(b.stats().max_penetration_m, 0.001);
    // Backing off works after being pinned.
    for (int s = 0; s < 5; ++s) b.Step({0, 0});
    EXPECT_LT(b.observation().robot.x, wall - 0.05);
  }
}

TEST(BulletPhysics, ThesisModeEndsTheTrialAtTheWall) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel(0.0));
  TrialStart ts;
  ts.robot = {0.6, 0.2, 0.0};
  ts.has_ball = false;
  b.Reset(ts, 6);
  int steps = 0;
  while (b.observation().termination == Termination::kNone && steps < 40) {
    b.Step(kForward);
    ++steps;
  }
  EXPECT_EQ(b.observation().termination, Termination::kRobotWall);
  EXPECT_TRUE(b.observation().contacts.robot_wall);
  EXPECT_NEAR(b.observation().robot.x, 0.8 - 0.0285, 0.001);
  const int at = b.observation().step;
  b.Step(kForward);  // nothing happens after termination
  EXPECT_EQ(b.observation().step, at);
}

TEST(BulletPhysics, PinnedBallIsNotLifted) {
  // The robot pushes the ball into a corner at full speed: the force-limited servo neither
  // crushes the ball through the walls nor lifts it off the floor.
  BulletParams p;
  p.mode = BulletMode::kPhysics;
  BulletBackend b(p, testing::MakeTestModel(0.0));
  TrialStart ts;
  ts.robot = {0.62, 0.52, DegToRad(45.0)};
  ts.ball = {0.72, 0.62};
  b.Reset(ts, 7);
  for (int s = 0; s < 40; ++s) b.Step(kForward);
  EXPECT_NE(b.observation().termination, Termination::kNumericError);
  EXPECT_LT(b.stats().max_ball_z_m, 0.0325 + 0.001);
  EXPECT_GT(b.stats().min_ball_z_m, 0.0325 - 0.001);
  EXPECT_LT(b.stats().max_penetration_m, 0.001);
  EXPECT_LT(b.observation().ball.x(), 0.8 - 0.0325 + 0.001);
  EXPECT_LT(b.observation().ball.y(), 0.7 - 0.0325 + 0.001);
}

TEST(BulletPhysics, BallInGoalIsAnEventOrEndsTheTrial) {
  BulletParams p;
  TrialStart ts;
  ts.robot = {0.1, 0.1, 0.0};
  ts.ball = {0.7, 0.35};
  {
    BulletBackend b(p, testing::MakeTestModel());  // default: an event, the trial goes on
    b.Reset(ts, 8);
    b.SetBallVelocity({0.3, 0.0}, true);
    bool goal = false;
    for (int s = 0; s < 10; ++s) {
      b.Step(kStop);
      goal = goal || b.observation().contacts.ball_in_goal;
      EXPECT_EQ(b.observation().termination, Termination::kNone);
    }
    EXPECT_TRUE(goal);
  }
  p.end_on_ball_in_goal = true;
  BulletBackend b(p, testing::MakeTestModel());
  b.Reset(ts, 8);
  b.SetBallVelocity({0.3, 0.0}, true);
  for (int s = 0; s < 10 && b.observation().termination == Termination::kNone; ++s) b.Step(kStop);
  EXPECT_EQ(b.observation().termination, Termination::kBallInGoal);
  EXPECT_TRUE(b.observation().contacts.ball_in_goal);
  // Beside the goal mouth the same roll is only a wall contact.
  ts.ball = {0.7, 0.6};
  b.Reset(ts, 8);
  b.SetBallVelocity({0.3, 0.0}, true);
  bool wall = false;
  for (int s = 0; s < 10; ++s) {
    b.Step(kStop);
    wall = wall || b.observation().contacts.ball_wall;
    EXPECT_FALSE(b.observation().contacts.ball_in_goal);
  }
  EXPECT_TRUE(wall);
}

}  // namespace
}  // namespace evoball::sim
