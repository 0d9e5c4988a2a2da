#pragma once
/// @file Config for the bullet backend: the `bullet:` section (docs/bullet.md). Every key is
/// optional (defaults are sim::BulletParams's); out-of-range values and unknown keys are
/// InputError naming file, line and key; the ranges are the field list's, the one place they
/// are declared (the backend takes its parameters as read here). Masses and geometry come from the
/// `world:` section.

#include "config/archive.h"
#include "config/config_reader.h"
#include "sim/bullet/factory.h"

namespace evoball::config {

/// The fields of `bullet:` (config/archive.h) with their ranges (closed intervals, in the keys'
/// units).
template <class Archive>
void Serialize(Archive* a, sim::BulletParams* p) {
  a->Enum("mode", &p->mode,
          {{"thesis", sim::BulletMode::kThesis}, {"physics", sim::BulletMode::kPhysics}});
  a->Enum(
      "robot_shape", &p->robot_shape,
      {{"sphere_proxy", sim::RobotShape::kSphereProxy}, {"cylinder", sim::RobotShape::kCylinder}});
  a->Field("end_on_ball_in_goal", &p->end_on_ball_in_goal);
  a->Field("substep_hz", &p->substep_hz, Check::InRange(10.0, 10000.0));
  a->Field("solver_iterations", &p->solver_iterations, Check::InRange(1, 1000));
  a->Field("ball_inertia_factor", &p->ball_inertia_factor, Check::InRange(0.1, 1.0));
  a->Field("ball_rolling_resistance", &p->ball_rolling_resistance, Check::InRange(0.0, 1.0));
  a->Field("ball_spin_resistance_m", &p->ball_spin_resistance_m, Check::InRange(0.0, 0.05));
  a->Field("ball_floor_friction", &p->ball_floor_friction, Check::InRange(0.0, 10.0));
  a->Field("ball_wall_friction", &p->ball_wall_friction, Check::InRange(0.0, 10.0));
  a->Field("ball_robot_friction", &p->ball_robot_friction, Check::InRange(0.0, 10.0));
  a->Field("ball_wall_restitution", &p->ball_wall_restitution, Check::InRange(0.0, 1.0));
  a->Field("ball_robot_restitution", &p->ball_robot_restitution, Check::InRange(0.0, 1.0));
  a->Field("restitution_threshold_mps", &p->restitution_threshold_mps, Check::InRange(0.0, 1.0));
  a->Field("split_impulse_threshold_m", &p->split_impulse_threshold_m, Check::InRange(-0.01, 0.0));
  a->Field("servo_max_force_n", &p->servo_max_force_n, Check::InRange(1e-6, 100.0));
  a->Field("servo_max_torque_nm", &p->servo_max_torque_nm, Check::InRange(1e-9, 10.0));
  a->Field("servo_tau_s", &p->servo_tau_s, Check::InRange(0.0, 1.0));
  a->Field("contact_distance_m", &p->contact_distance_m, Check::InRange(0.0, 0.005));
  a->Field("rebuild_world_on_reset", &p->rebuild_world_on_reset);
  a->Enum("ir_source", &p->ir_source,
          {{"tables", sim::IrSource::kTables}, {"samples", sim::IrSource::kSamples}});
  a->Field("ir_samples_dir", &p->ir_samples_dir);
  a->Field("ir_gain", &p->ir_gain, Check::InRange(0.0, 10.0));
  a->Field("ir_noise_scale", &p->ir_noise_scale, Check::InRange(0.0, 100.0));
  a->Enum("wheels", &p->wheels,
          {{"table", sim::WheelSource::kTable}, {"perturbed", sim::WheelSource::kPerturbed}});
  a->Field("wheel_left_gain", &p->wheel_left_gain, Check::InRange(0.0, 2.0));
  a->Field("wheel_right_gain", &p->wheel_right_gain, Check::InRange(0.0, 2.0));
  a->Field("wheel_left_offset_mps", &p->wheel_left_offset_mps, Check::InRange(-0.1, 0.1));
  a->Field("wheel_right_offset_mps", &p->wheel_right_offset_mps, Check::InRange(-0.1, 0.1));
  a->Field("wheel_dead_band_mps", &p->wheel_dead_band_mps, Check::InRange(0.0, 0.1));
  a->Field("wheel_slip_sd", &p->wheel_slip_sd, Check::InRange(0.0, 1.0));
}

/// Reads a `bullet:` mapping over the defaults (mode: thesis|physics, substep_hz, friction,
/// restitution, rolling resistance, servo limits, ...); checks ranges; calls section.Finish().
sim::BulletParams ReadBulletParams(ConfigReader& section);

}  // namespace evoball::config
