#pragma once
/// @file The fixed physical description of the pitch, the Khepera and the ball (thesis ch. 4).
/// Plain structs with defaults; SI units (metres, kilograms, seconds, radians unless a name
/// says _deg). io parses them from YAML; the defaults and their sources are in docs/world.md.

#include <array>

#include "core/types.h"

namespace evoball::world {

inline constexpr int kNumIr = 8;           ///< Khepera proximity sensors
inline constexpr int kNumSpeedLevels = 8;  ///< 3 bits per wheel (Lee et al.)

/// The pitch (section 4.3). World frame: origin at a corner, x along the 800 mm side, y along
/// the 700 mm side, z up. The goal is centred on the short wall x = length_m.
struct PitchParams {
  double length_m = 0.8;                  ///< extent in x, m
  double width_m = 0.7;                   ///< extent in y, m
  double wall_height_m = 0.10;            ///< sight-screen height, m
  double goal_width_m = 0.30;             ///< striped region along the wall x = length_m, m
  double goal_height_m = 0.10;            ///< striped region height, m
  double goal_stripe_m = 0.015;           ///< width of one black or blue stripe, m
  double centre_spot_from_goal_m = 0.40;  ///< centre spot distance from the goal wall, m

  /// Centre of the goal region on its wall, m.
  Vec2 GoalCentre() const { return {length_m, 0.5 * width_m}; }
  /// The centre spot, m.
  Vec2 CentreSpot() const { return {length_m - centre_spot_from_goal_m, 0.5 * width_m}; }
};

/// The Khepera with raised K213 turret (sections 4.1, 4.2).
struct RobotParams {
  double radius_m = 0.0285;       ///< body radius (57 mm diameter), m
  double height_m = 0.060;        ///< body and turret height, m
  double mass_kg = 0.080;         ///< mass, kg
  double wheel_base_m = 0.053;    ///< distance between wheel contact points, m
  double control_step_s = 0.2;    ///< sense-evaluate-act period, s
  double speed_unit_mps = 0.008;  ///< one Khepera speed unit (0.08 mm / 10 ms), m/s
  /// The 8 wheel speed levels a 3-bit wheel command selects, in Khepera speed units.
  std::array<int, kNumSpeedLevels> speed_levels{-10, -6, -3, 0, 3, 6, 8, 10};
  /// Largest nominal turn rate a command may ask for, degrees/s (0: no limit): a command turning
  /// faster is replaced by world::LimitTurnRate's nearest one that does not (thesis 8.7).
  double max_turn_dps = 0.0;
  /// IR sensor directions relative to the heading, degrees (counter-clockwise positive):
  /// 0 left, 1 front-left 45, 2 and 3 front, 4 front-right 45, 5 right, 6 and 7 back.
  std::array<double, kNumIr> ir_angle_deg{90, 45, 10, -10, -45, -90, -165, 165};
  double camera_height_m = 0.068;           ///< line of sight above the floor (raised turret), m
  double camera_forward_m = 0.010;          ///< camera ahead of the robot's axis, m
  double camera_fov_deg = 36.0;             ///< horizontal field of view, degrees
  int camera_pixels = 64;                   ///< TSL213 pixels
  double camera_vertical_spread_deg = 4.0;  ///< half-width of the vertical point spread, deg
  /// A ball with less than this share of its image height inside the vertical spread counts
  /// as not visible for the image class (section 4.2's close-ball fade; docs/world.md).
  double camera_min_ball_fraction = 0.01;

  /// The largest wheel speed, m/s.
  double MaxWheelSpeed() const;
  /// Speed of a level index (0..7), m/s.
  double LevelSpeed(int level) const { return speed_levels[level] * speed_unit_mps; }
};

/// The tennis ball (section 4.2).
struct BallParams {
  double radius_m = 0.0325;  ///< 65 mm diameter, m
  double mass_kg = 0.057;    ///< mass, kg
};

/// Everything geometric about one scene, shared read-only by every worker.
struct WorldParams {
  PitchParams pitch;  ///< the pitch
  RobotParams robot;  ///< the robot
  BallParams ball;    ///< the ball
};

inline double RobotParams::MaxWheelSpeed() const {
  int m = 0;
  for (int v : speed_levels) m = v < 0 ? (-v > m ? -v : m) : (v > m ? v : m);
  return m * speed_unit_mps;
}

}  // namespace evoball::world
