#include "tasks/behaviour.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evoball::tasks {
namespace {

TrajectoryPoint Point(int step, double x, double y, double theta, double bx, double by) {
  TrajectoryPoint p;
  p.step = step;
  p.robot = {x, y, theta};
  p.ball = {bx, by};
  return p;
}

TEST(BehaviourTest, OrbitFacingTangentiallyIsRevolutionsWithoutSpins) {
  // two full orbits of radius 0.1 m around a still ball, heading along the tangent.
  TrialRecord r;
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double a = 4.0 * kPi * i / n;
    r.points.push_back(
        Point(i, 0.4 + 0.1 * std::cos(a), 0.35 + 0.1 * std::sin(a), a + kPi / 2, 0.4, 0.35));
  }
  r.outcome.steps_run = n;
  const BehaviourMetrics m = ComputeBehaviour(r, 0.2);
  EXPECT_NEAR(m.ball_revolutions, 2.0, 1e-9);
  EXPECT_NEAR(m.spins, 0.0, 1e-9);
  EXPECT_NEAR(m.spins_per_revolution, 0.0, 1e-9);
  EXPECT_NEAR(m.steps_per_revolution, 100.0, 1e-9);
  EXPECT_NEAR(m.turn_rate_dps, 4.0 * 180.0 / 40.0, 1e-9);  // 4 pi in 200 steps of 0.2 s
  EXPECT_TRUE(std::isnan(m.straightness));                 // the ball never moved
}

TEST(BehaviourTest, SpinningOnTheSpotCountsSpins) {
  // one orbit, with three extra full turns of the heading along the way.
  TrialRecord r;
  const int n = 300;
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * kPi * i / n;
    r.points.push_back(Point(i, 0.4 + 0.1 * std::cos(a), 0.35 + 0.1 * std::sin(a),
                             a + kPi / 2 + 6.0 * kPi * i / n, 0.4, 0.35));
  }
  r.outcome.steps_run = n;
  const BehaviourMetrics m = ComputeBehaviour(r, 0.2);
  EXPECT_NEAR(m.ball_revolutions, 1.0, 1e-9);
  EXPECT_NEAR(m.spins, 3.0, 1e-9);
  EXPECT_NEAR(m.spins_per_revolution, 3.0, 1e-9);
  // the heading turns 8 pi in 300 steps of 0.2 s: 24 degrees/s.
  EXPECT_NEAR(m.turn_rate_dps, 24.0, 1e-9);
}

TEST(BehaviourTest, TurnRateIsTheMeanAbsoluteHeadingRate) {
  // on the spot: +0.2 rad, -0.2 rad, +0.1 rad, 0 in four steps of 0.2 s, and across the wrap at
  // pi (3.1 to -3.1 is 0.083 rad, not 6.2).
  TrialRecord r;
  int step = 0;
  for (double theta : {0.0, 0.2, 0.0, 0.1, 0.1})
    r.points.push_back(Point(step++, 0.3, 0.3, theta, 0.5, 0.3));
  r.outcome.steps_run = 4;
  EXPECT_NEAR(ComputeBehaviour(r, 0.2).turn_rate_dps, 0.5 / 0.8 * 180.0 / kPi, 1e-9);
  TrialRecord w;
  w.points = {Point(0, 0.3, 0.3, 3.1, 0.5, 0.3), Point(1, 0.3, 0.3, -3.1, 0.5, 0.3)};
  w.outcome.steps_run = 1;
  EXPECT_NEAR(ComputeBehaviour(w, 0.1).turn_rate_dps, (2.0 * kPi - 6.2) / 0.1 * 180.0 / kPi, 1e-9);
  TrialRecord still;
  still.points = {Point(0, 0.3, 0.3, 1.0, 0.5, 0.3)};
  EXPECT_EQ(ComputeBehaviour(still, 0.2).turn_rate_dps, 0.0);
}

TEST(BehaviourTest, StraightPushIsStraightAndHasASpeed) {
  TrialRecord r;
  for (int i = 0; i <= 50; ++i)
    r.points.push_back(Point(i, 0.1 + 0.01 * i, 0.35, 0.0, 0.16 + 0.01 * i, 0.35));
  r.outcome.steps_run = 50;
  const BehaviourMetrics m = ComputeBehaviour(r, 0.2);
  EXPECT_NEAR(m.ball_path_m, 0.5, 1e-9);
  EXPECT_NEAR(m.straightness, 1.0, 1e-9);
  EXPECT_NEAR(m.ball_speed_mps, 0.5 / 10.0, 1e-9);
  EXPECT_TRUE(std::isnan(m.spins_per_revolution));
}

TEST(BehaviourTest, VerdictStepsComeFromTheOutcome) {
  TrialRecord r;
  r.points.push_back(Point(0, 0.1, 0.1, 0.0, 0.4, 0.35));
  r.outcome.reached_ball = true;
  r.outcome.reach_step = 37;
  r.outcome.scored = false;
  const BehaviourMetrics m = ComputeBehaviour(r, 0.2);
  EXPECT_EQ(m.steps_to_ball, 37.0);
  EXPECT_TRUE(std::isnan(m.steps_to_score));
}

}  // namespace
}  // namespace evoball::tasks
