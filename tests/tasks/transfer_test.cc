#include "tasks/transfer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/visibility.h"

namespace evoball::tasks {
namespace {

TrialRecord Trial(double fitness, double ball_detector) {
  TrialRecord r;
  r.outcome.fitness = fitness;
  r.outcome.steps_run = 1;
  TrajectoryPoint p;
  // robot at (0.2, 0.35) facing +x towards a ball at (0.4, 0.35): the ball is in view.
  p.robot = {0.2, 0.35, 0.0};
  p.ball = {0.4, 0.35};
  p.sensors.ball_detector = ball_detector;
  r.points.push_back(p);
  return r;
}

TEST(TransferTest, ConfusionCountsAgainstGeometry) {
  const world::WorldParams world;
  TrajectoryPoint p;
  p.robot = {0.2, 0.35, 0.0};
  p.ball = {0.4, 0.35};
  ASSERT_TRUE(world::ComputeView(world, p.robot, &p.ball).ball.visible());
  std::vector<TrialRecord> records{Trial(1, 1.0), Trial(1, 0.0), Trial(1, 1.0)};
  const SensorAgreement a = MeasureSensorAgreement(records, world);
  EXPECT_EQ(a.ball.true_positive, 2);
  EXPECT_EQ(a.ball.false_negative, 1);
  EXPECT_NEAR(a.ball.Accuracy(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.ball.MissRate(), 1.0 / 3.0, 1e-12);
}

int Steps(const Confusion& c) {
  return c.true_positive + c.false_positive + c.true_negative + c.false_negative;
}

TEST(TransferTest, GoalAgreementIsSplitByTurningRate) {
  const world::WorldParams world;
  TrialRecord r = Trial(1, 1.0);
  // 0.2 rad in a 0.2 s step is 1 rad/s (turning); 0.1 rad is 0.5 rad/s (steady).
  for (double theta : {0.2, 0.3, 0.3}) {
    TrajectoryPoint p = r.points.back();
    p.robot.theta = theta;
    r.points.push_back(p);
  }
  const SensorAgreement a = MeasureSensorAgreement({r}, world, 0.2);
  EXPECT_EQ(Steps(a.goal), 4);
  EXPECT_EQ(Steps(a.goal_turning), 1);
  EXPECT_EQ(Steps(a.goal_steady), 3);
  // with a 0.1 s step, 0.1 rad is 1 rad/s: two turning steps.
  EXPECT_EQ(Steps(MeasureSensorAgreement({r}, world, 0.1).goal_turning), 2);
}

TEST(TransferTest, GoalMissRateTurningCountsOnlyTurningStepsWithTheGoalInView) {
  const world::WorldParams world;
  // facing the goal (wall x = length) from (0.2, 0.35): turning steps of 1 rad/s that swing the
  // heading between 0 and 0.2 rad keep the goal in view.
  TrialRecord r = Trial(1, 1.0);
  const double thetas[] = {0.2, 0.0, 0.2, 0.0, 0.0};
  const double goal[] = {1.0, 0.0, 0.0, 1.0, 0.0};  // the last step is steady: not counted
  for (int i = 0; i < 5; ++i) {
    TrajectoryPoint p = r.points.back();
    p.robot.theta = thetas[i];
    p.sensors.goal_detector = goal[i];
    r.points.push_back(p);
  }
  for (const TrajectoryPoint& p : r.points)
    ASSERT_TRUE(world::ComputeView(world, p.robot, &p.ball).goal.visible());
  EXPECT_NEAR(GoalMissRateTurning(r, world, 0.2), 0.5, 1e-12);  // 2 of 4 turning steps missed
  EXPECT_EQ(GoalMissRateTurning(r, world, 0.2),
            MeasureSensorAgreement({r}, world, 0.2).goal_turning.MissRate());
  // facing away from the goal it is never in view: NaN.
  TrialRecord away = r;
  for (TrajectoryPoint& p : away.points) p.robot.theta += kPi;
  EXPECT_TRUE(std::isnan(GoalMissRateTurning(away, world, 0.2)));
}

TEST(TransferTest, SameFitnessIsNotSignificantDifferentIs) {
  ControllerTransfer same;
  for (double f : {150.0, 160.0, 170.0, 165.0}) {
    same.from.records.push_back(Trial(f, 1));
    same.to.records.push_back(Trial(f, 1));
  }
  AnalyseTransfer(Task::kHoming, world::WorldParams{}, 0.2, &same);
  EXPECT_NEAR(same.p, 1.0, 1e-12);
  EXPECT_NEAR(same.hedges_g, 0.0, 1e-12);
  EXPECT_NEAR(same.from.mean, 161.25, 1e-12);

  ControllerTransfer gap;
  for (double f : {150.0, 160.0, 170.0, 165.0, 158.0}) gap.from.records.push_back(Trial(f, 1));
  for (double f : {20.0, 0.0, 35.0, 10.0, 5.0}) gap.to.records.push_back(Trial(f, 1));
  AnalyseTransfer(Task::kHoming, world::WorldParams{}, 0.2, &gap);
  EXPECT_LT(gap.p, 1e-4);
  EXPECT_GT(gap.t, 0.0);
  EXPECT_GT(gap.hedges_g, 5.0);
}

TEST(TransferTest, Sim2RealCorrelation) {
  std::vector<ControllerTransfer> ts(4);
  const double from[] = {100, 150, 120, 180}, to[] = {50, 90, 70, 120};
  for (int i = 0; i < 4; ++i) {
    ts[i].from.mean = from[i];
    ts[i].to.mean = to[i];
  }
  const Sim2Real s = Sim2RealCorrelation(ts);
  EXPECT_EQ(s.n, 4);
  EXPECT_GT(s.r, 0.99);
  ts.resize(2);
  EXPECT_TRUE(std::isnan(Sim2RealCorrelation(ts).r));
}

}  // namespace
}  // namespace evoball::tasks
