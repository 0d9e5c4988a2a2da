#pragma once
/// @file The bullet backend's robustness run: many trials of random controllers from random
/// start poses, checking that the physics never produces a NaN, a body outside the pitch or
/// below the floor, or a penetration beyond a limit. Used by the tests (a small run), bench/bullet
/// and `evoball bench bullet` (the full 10,000 trials). Includes no Bullet header.

#include <cstdint>
#include <memory>

#include "core/rng.h"
#include "sim/bullet/factory.h"
#include "world/backend_types.h"
#include "world/model.h"

namespace evoball::bench {

/// What to run.
struct RobustnessOptions {
  int trials = 10000;      ///< number of trials
  int steps = 50;          ///< control steps per trial (10 s at 200 ms)
  std::uint64_t seed = 1;  ///< run seed; trial i uses Rng::Derive(seed, {i})
  int threads = 1;         ///< worker threads (one backend each); results do not depend on it
  /// Probability per step that the random controller picks a new random command.
  double switch_probability = 0.25;
  double penetration_limit_m = 0.001;  ///< a deeper contact counts as a failure, m
  /// Share of trials whose ball starts just in front of the robot (so that pushes, corner pins
  /// and ball-wall impacts are frequent); the others start uniformly.
  double near_ball_fraction = 0.5;
  /// Share of trials whose ball starts rolling in a random direction (ball-wall impacts).
  double kick_fraction = 0.25;
  /// Largest starting ball speed of a kicked trial, m/s: 0.128 is the fastest the robot can
  /// launch a resting ball, (1 + e_ball_robot) x 80 mm/s. A ball that hits a wall at speed u
  /// penetrates it by up to u / substep_hz for one substep (0.53 mm at 0.128 m/s and 240 Hz).
  double max_kick_mps = 0.128;
};

/// What happened, summed over the trials (identical for any thread count).
struct RobustnessReport {
  int trials = 0;                  ///< trials run
  std::int64_t steps = 0;          ///< control steps run
  std::int64_t substeps = 0;       ///< physics substeps run
  int numeric_errors = 0;          ///< trials ended by Termination::kNumericError
  int outside_pitch = 0;           ///< trials with a body centre outside its free area
  int below_floor = 0;             ///< trials with the ball more than 1 mm into the floor
  int too_deep = 0;                ///< trials with a penetration beyond the limit
  int robot_wall_ends = 0;         ///< trials ended by a robot-wall contact (thesis mode)
  int goals = 0;                   ///< trials in which the ball reached the goal
  int ball_wall_contacts = 0;      ///< trials with a ball-wall contact
  int robot_ball_contacts = 0;     ///< trials with a robot-ball contact
  double max_penetration_m = 0.0;  ///< deepest penetration in any trial, m
  double min_ball_z_m = 0.0;       ///< lowest ball centre height in any trial, m
  double max_ball_z_m = 0.0;       ///< highest ball centre height in any trial, m
  std::uint64_t hash = 0;          ///< FNV-1a over every trial's final observation
  /// True when no trial failed (no NaN, nothing outside or below, nothing too deep).
  bool ok() const {
    return numeric_errors == 0 && outside_pitch == 0 && below_floor == 0 && too_deep == 0;
  }
};

/// A uniformly random legal start: robot and ball clear of the walls and of each other.
world::TrialStart RandomStart(const world::WorldParams& world, Rng& rng);
/// A random legal start with the ball 2-80 mm in front of the robot, within 45 degrees of its
/// heading (falls back to RandomStart when that does not fit in the pitch).
world::TrialStart RandomNearStart(const world::WorldParams& world, Rng& rng);

/// Runs the trials; throws InputError for bad parameters.
RobustnessReport RunRobustness(const sim::BulletParams& params,
                               std::shared_ptr<const world::RobotModel> model,
                               const RobustnessOptions& options);

}  // namespace evoball::bench
