#pragma once
/// @file Behaviour metrics of a recorded trial, for reality-gap studies (thesis 8.3.1, 8.4.1,
/// table 8.2, 8.7): steps to reach the ball; ball revolutions, on-the-spot spins and steps per
/// revolution when spiralling; ball path length, straightness and speed when pushing; goals and
/// steps to score when pushing to goal.

#include "tasks/fitness.h"
#include "tasks/trial.h"

namespace evoball::tasks {

/// Metrics of one trial (NaN where a metric does not apply, e.g. no revolution made).
struct BehaviourMetrics {
  int steps = 0;                  ///< control steps run
  double steps_to_ball = 0.0;     ///< homing: step at which the ball was reached (NaN: never)
  double ball_revolutions = 0.0;  ///< robot's turns around the ball (unwrapped bearing / 2 pi)
  double spins = 0.0;             ///< turns of the heading relative to the bearing from the ball
  double spins_per_revolution = 0.0;  ///< spins / ball revolutions (NaN below 0.1 revolution)
  double steps_per_revolution = 0.0;  ///< steps / ball revolutions (NaN below 0.1 revolution)
  double ball_path_m = 0.0;           ///< length of the ball's path, m
  double ball_displacement_m = 0.0;   ///< straight-line start-to-end ball displacement, m
  double straightness = 0.0;          ///< displacement / path length in [0, 1] (NaN if unmoved)
  double ball_speed_mps = 0.0;        ///< ball path length / trial duration, m/s
  bool scored = false;                ///< push-to-goal: a goal was scored
  double steps_to_score = 0.0;        ///< push-to-goal: step of the goal (NaN: none)
  /// Mean absolute turning rate of the heading over the steps, degrees/s (0 with no step).
  double turn_rate_dps = 0.0;
};

/// Computes the metrics from a trial's recorded points (at least the initial point) and
/// outcome; control_step_s is the robot's control period (s).
BehaviourMetrics ComputeBehaviour(const TrialRecord& record, double control_step_s);

}  // namespace evoball::tasks
