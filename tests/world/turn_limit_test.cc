// Tests of the rotation-speed limit against hand-computed commands.

#include "world/turn_limit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evoball::world {
namespace {

// level indices 0..7 are -10, -6, -3, 0, 3, 6, 8, 10 speed units of 8 mm/s; wheel base 53 mm,
// so one unit of wheel-speed difference turns at 0.008 / 0.053 rad/s = 8.648 degrees/s.
constexpr double kDegPerUnit = 0.008 / 0.053 * 180.0 / kPi;

TEST(TurnLimit, NominalTurnRateComesFromTheLevelsAndTheWheelBase) {
  const RobotParams robot;
  EXPECT_NEAR(NominalTurnRateDps({0, 7}, robot), 20 * kDegPerUnit, 1e-9);  // spin left
  EXPECT_NEAR(NominalTurnRateDps({7, 0}, robot), -20 * kDegPerUnit, 1e-9);
  EXPECT_EQ(NominalTurnRateDps({5, 5}, robot), 0.0);
  EXPECT_NEAR(NominalTurnRateDps({3, 6}, robot), 8 * kDegPerUnit, 1e-9);
}

TEST(TurnLimit, NoLimitOrASlowCommandIsUnchanged) {
  RobotParams robot;
  const MotorCommand spin{0, 7};
  EXPECT_EQ(LimitTurnRate(spin, robot).left, 0);  // max_turn_dps 0: no limit
  EXPECT_EQ(LimitTurnRate(spin, robot).right, 7);
  robot.max_turn_dps = 60.0;
  for (int l = 0; l < kNumSpeedLevels; ++l)
    for (int r = 0; r < kNumSpeedLevels; ++r) {
      const MotorCommand c{l, r};
      const MotorCommand k = LimitTurnRate(c, robot);
      EXPECT_LE(std::abs(NominalTurnRateDps(k, robot)), 60.0 + 1e-9) << l << "," << r;
      if (std::abs(NominalTurnRateDps(c, robot)) <= 60.0) {
        EXPECT_EQ(k.left, l);
        EXPECT_EQ(k.right, r);
      }
    }
}

TEST(TurnLimit, AFastTurnBecomesTheNearestCommandWithinTheLimit) {
  RobotParams robot;
  robot.max_turn_dps = 60.0;  // at most 6.94 units of difference
  // -10/+10: nearest within 6 units is -3/+3 (7^2 + 7^2 = 98 against 116 for -6/0 and 0/+6).
  MotorCommand k = LimitTurnRate({0, 7}, robot);
  EXPECT_EQ(k.left, 2);
  EXPECT_EQ(k.right, 4);
  k = LimitTurnRate({7, 0}, robot);  // and mirrored
  EXPECT_EQ(k.left, 4);
  EXPECT_EQ(k.right, 2);
  // +10 / 0 (turning right while driving, 10 units): nearest within the limit is +8/+3, 5 units
  // apart (2^2 + 3^2 = 13 against 16 for +6/0 and 36 for +10/+6).
  k = LimitTurnRate({7, 3}, robot);
  EXPECT_EQ(k.left, 6);
  EXPECT_EQ(k.right, 4);
  // out-of-range levels are clamped first.
  k = LimitTurnRate({-4, 12}, robot);
  EXPECT_EQ(k.left, 2);
  EXPECT_EQ(k.right, 4);
}

}  // namespace
}  // namespace evoball::world
