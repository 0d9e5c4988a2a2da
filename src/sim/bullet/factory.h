#pragma once
/// @file The bullet backend's only public header: its parameters and its factory. No Bullet
/// header is included here; the rigid-body world lives in bullet_backend.cc. The model, every
/// parameter and its source are described in docs/bullet.md.

#include <cstdint>
#include <memory>
#include <string>

#include "world/backend.h"
#include "world/model.h"

namespace evoball::sim {

/// What a robot-wall contact does.
enum class BulletMode : std::uint8_t {
  kThesis = 0,   ///< a robot-wall contact ends the trial (Termination::kRobotWall), as in lut
  kPhysics = 1,  ///< the wall stops the robot; the trial goes on
};

/// The robot's collision shape.
enum class RobotShape : std::uint8_t {
  /// A sphere of the body's radius centred at the ball-centre height: for a robot that only
  /// moves in the plane, against vertical walls and a ball on the floor, it gives the same
  /// contacts as the cylinder (horizontal normals, same distances) at a fraction of the cost.
  kSphereProxy = 0,
  kCylinder = 1,  ///< the body's cylinder (57 mm x 60 mm), general convex-convex contacts
};

/// Where the wheel movement of a step comes from.
enum class WheelSource : std::uint8_t {
  kTable = 0,      ///< drawn from the odometry table (as lut)
  kPerturbed = 1,  ///< the commanded speed with per-wheel errors (world::PerturbedMotion)
};

/// Where the IR readings' mean values come from.
enum class IrSource : std::uint8_t {
  kTables = 0,   ///< the model's IR tables (as lut)
  kSamples = 1,  ///< the raw Khepera samples in ir_samples_dir (loaded by the app layer)
};

/// Physical and numerical parameters of the bullet backend (geometry and masses come from the
/// RobotModel's WorldParams). SI units; defaults and their sources in docs/bullet.md.
struct BulletParams {
  double substep_hz = 240.0;  ///< physics rate; substeps per control step = round(step * hz), Hz
  BulletMode mode = BulletMode::kThesis;  ///< robot-wall contact handling
  /// The ball reaching the goal ends the trial (Termination::kBallInGoal); else only an event
  /// (Contacts::ball_in_goal), as lut's default.
  bool end_on_ball_in_goal = false;
  int solver_iterations = 10;                         ///< sequential-impulse iterations per substep
  RobotShape robot_shape = RobotShape::kSphereProxy;  ///< the robot's collision shape

  /// Ball moment of inertia over m r^2 (2/3: thin hollow shell).
  double ball_inertia_factor = 2.0 / 3.0;
  /// Rolling-resistance coefficient Crr of the ball on the floor (resisting torque Crr r N).
  double ball_rolling_resistance = 0.02;
  /// Lever arm of the torque resisting the ball's spin about the vertical (torque c N), m.
  double ball_spin_resistance_m = 0.0015;
  double ball_floor_friction = 0.5;     ///< Coulomb friction ball-floor
  double ball_wall_friction = 0.3;      ///< Coulomb friction ball-wall
  double ball_robot_friction = 0.3;     ///< Coulomb friction ball-robot
  double ball_wall_restitution = 0.75;  ///< coefficient of restitution ball-wall
  double ball_robot_restitution = 0.6;  ///< coefficient of restitution ball-robot
  /// Approach speeds below this give no rebound (Bullet's default 0.2 m/s kills slow ones), m/s.
  double restitution_threshold_mps = 0.005;
  /// Penetration deeper than this is corrected by split impulse (negative), m.
  double split_impulse_threshold_m = -0.00001;

  double servo_max_force_n = 0.5;      ///< force limit of the robot's velocity servo, N
  double servo_max_torque_nm = 0.005;  ///< torque limit of the robot's velocity servo, N m
  /// Time constant pulling the robot back onto the sampled arc within a step, s.
  double servo_tau_s = 0.01;

  /// A contact point closer than this counts as a contact event (robot-wall, ball-wall...), m.
  double contact_distance_m = 0.0002;
  /// The IR readings' source. kSamples is resolved when the config is read: the model handed to
  /// MakeBulletBackend then carries the samples as its IR tables.
  IrSource ir_source = IrSource::kTables;
  /// Folder of khepera-wall.sample and khepera-cylinder.sample, relative to the project root.
  std::string ir_samples_dir = "../shared/data/khepera-ir";
  double ir_gain = 1.0;         ///< factor on every mean IR reading before saturation
  double ir_noise_scale = 1.0;  ///< factor on the noise table's standard deviation

  WheelSource wheels = WheelSource::kTable;  ///< where wheel movements come from
  /// Factor on the left wheel's movement: on the table's sample (table) or on the commanded
  /// movement (perturbed).
  double wheel_left_gain = 1.0;
  double wheel_right_gain = 1.0;        ///< the same for the right wheel
  double wheel_left_offset_mps = 0.0;   ///< perturbed: left wheel speed offset while turning, m/s
  double wheel_right_offset_mps = 0.0;  ///< perturbed: right wheel speed offset, m/s
  double wheel_dead_band_mps = 0.0;     ///< perturbed: |commanded speed| <= this: no motion, m/s
  double wheel_slip_sd = 0.0;           ///< perturbed: lost fraction |N(0, sd)| per wheel-step

  /// Rebuild the Bullet world on every Reset instead of emptying and reusing it (same results;
  /// reuse keeps Bullet's arrays warm so that Step does not allocate).
  bool rebuild_world_on_reset = false;
};

/// Builds one bullet backend (one Bullet world; one per worker thread) from parameters read by
/// config::ReadBulletParams, which checks their ranges. Throws InputError when the model's
/// masses and geometry are out of range.
std::unique_ptr<world::Backend> MakeBulletBackend(const BulletParams& params,
                                                  std::shared_ptr<const world::RobotModel> model);

}  // namespace evoball::sim
