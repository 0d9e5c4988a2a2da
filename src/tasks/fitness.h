#pragma once
/// @file The fitness functions of chapter 8 (equations 8.1-8.4) as one per-trial scorer, plus
/// the behavioural verdicts the experiments are judged by (reached the ball, pushed it forwards
/// into a wall, visited all sectors, scored). Plain data, noexcept, no allocation.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "world/backend_types.h"
#include "world/params.h"

namespace evoball::tasks {

/// The robot tasks of chapter 8.
enum class Task : int {
  kHoming = 0,      ///< ball homing, equation 8.1
  kPushing = 1,     ///< ball pushing, equation 8.2 with section 8.4's wall bonus
  kSpiralling = 2,  ///< ball spiralling, equation 8.3
  kPushToGoal = 3,  ///< pushing to goal, equation 8.4
};

/// Stable name of a task ("homing", "pushing", "spiralling", "push_to_goal").
std::string_view TaskName(Task task) noexcept;
/// Parses a task name; nullopt when unknown.
std::optional<Task> ParseTask(std::string_view name) noexcept;

/// Parameters of the fitness functions; defaults are the thesis's values (docs/experiments.md).
struct FitnessParams {
  Task task = Task::kHoming;  ///< which equation
  int steps = 200;            ///< T, the maximum number of control steps of a trial
  double tau_m = 0.066;       ///< homing: centre-to-centre robot-ball separation to reach, m
  double alpha = 0.6;         ///< pushing: weight of the front IR term a(t)
  double beta = 0.2;          ///< pushing: weight of the speed term b(t)
  double gamma = 0.2;         ///< pushing: weight of the straightness term 1 - c(t)
  bool wall_bonus = true;     ///< pushing: full score per remaining step once the ball hits a wall
  int sectors = 8;            ///< spiralling: S (1..64), sectors of the direction from the ball
  double limit_threshold = 0.5;  ///< spiralling: front IR activation that marks a visit, [0, 1]
  /// spiralling: a visit also needs the robot centre within this distance of the ball centre
  /// (so that a wall in front of the robot does not count), m; <= 0 disables the check.
  double visit_max_distance_m = 0.12;
  double goal_scale_m = 0.5;  ///< push-to-goal: D = goal-robot centre separation / this, m
};

/// Everything a finished trial tells: its fitness and the verdicts.
struct TrialOutcome {
  double fitness = 0.0;                                        ///< the trial's fitness, in [0, T]
  int steps_run = 0;                                           ///< control steps executed
  world::Termination termination = world::Termination::kNone;  ///< backend's reason, if any
  bool robot_hit_wall = false;    ///< the robot touched a wall (the trial ended)
  bool reached_ball = false;      ///< homing verdict: separation fell below tau
  int reach_step = -1;            ///< step at which the ball was reached, or -1
  bool ball_hit_wall = false;     ///< the ball touched a wall
  bool pushed_into_wall = false;  ///< pushing verdict: ball pushed forwards into a wall
  int wall_step = -1;             ///< step of the first ball-wall contact, or -1
  int sectors_visited = 0;        ///< spiralling: s_v
  bool all_sectors = false;       ///< spiralling verdict: s_v == S within T
  int all_sectors_step = -1;      ///< step at which the last sector was visited, or -1
  bool scored = false;            ///< push-to-goal verdict: the ball reached the goal
  int score_step = -1;            ///< step of the goal, or -1
  double goal_distance_m = 0.0;   ///< goal-robot centre separation at termination, m
};

/// Accumulates one trial's fitness step by step. Reset at the trial's start, then Step after
/// every control step until it returns true (the trial is over), then Outcome.
class Scorer {
 public:
  /// Starts a trial from its initial observation.
  void Begin(const FitnessParams& params, const world::WorldParams& world,
             const world::Observation& initial) noexcept;
  /// Scores the observation after control step t (1-based, obs.step need not match); returns
  /// true when the trial must stop (task done, robot hit a wall, backend terminated, t == T).
  bool Step(int t, const world::Observation& observation) noexcept;
  /// The outcome so far (final once Step returned true).
  const TrialOutcome& outcome() const noexcept { return outcome_; }

 private:
  int SectorOf(const world::Observation& observation) const noexcept;
  bool CheckHoming(int t, const world::Observation& observation) noexcept;

  const FitnessParams* params_ = nullptr;
  const world::WorldParams* world_ = nullptr;
  double v_max_ = 1.0;
  std::uint64_t visited_mask_ = 0;
  TrialOutcome outcome_;
};

/// Mean of the two front IRs (sensors 2 and 3), the a(t) of equation 8.2.
double FrontIr(const world::Observation& observation) noexcept;

/// One pushing step's score alpha a + beta b + gamma (1 - c) (equation 8.2), with
/// c = |v_l - v_r| / (2 v_max): the absolute difference, so turning either way costs the same.
double PushingStepScore(const FitnessParams& params, const world::RobotParams& robot,
                        const world::Observation& observation) noexcept;

}  // namespace evoball::tasks
