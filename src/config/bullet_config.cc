// The `bullet:` config section.

#include "config/bullet_config.h"

#include <fmt/format.h>

#include <string>

namespace evoball::config {

sim::BulletParams ReadBulletParams(ConfigReader& section) {
  sim::BulletParams p;
  std::string mode = "thesis";
  section.Read("mode", &mode);
  if (mode == "thesis") {
    p.mode = sim::BulletMode::kThesis;
  } else if (mode == "physics") {
    p.mode = sim::BulletMode::kPhysics;
  } else {
    section.Fail("mode", fmt::format("unknown mode '{}' (known: thesis, physics)", mode));
  }
  std::string shape = "sphere_proxy";
  section.Read("robot_shape", &shape);
  if (shape == "sphere_proxy") {
    p.robot_shape = sim::RobotShape::kSphereProxy;
  } else if (shape == "cylinder") {
    p.robot_shape = sim::RobotShape::kCylinder;
  } else {
    section.Fail("robot_shape",
                 fmt::format("unknown robot shape '{}' (known: sphere_proxy, cylinder)", shape));
  }
  section.Read("end_on_ball_in_goal", &p.end_on_ball_in_goal);
  section.Read("substep_hz", &p.substep_hz);
  section.Read("solver_iterations", &p.solver_iterations);
  section.Read("ball_inertia_factor", &p.ball_inertia_factor);
  section.Read("ball_rolling_resistance", &p.ball_rolling_resistance);
  section.Read("ball_spin_resistance_m", &p.ball_spin_resistance_m);
  section.Read("ball_floor_friction", &p.ball_floor_friction);
  section.Read("ball_wall_friction", &p.ball_wall_friction);
  section.Read("ball_robot_friction", &p.ball_robot_friction);
  section.Read("ball_wall_restitution", &p.ball_wall_restitution);
  section.Read("ball_robot_restitution", &p.ball_robot_restitution);
  section.Read("restitution_threshold_mps", &p.restitution_threshold_mps);
  section.Read("split_impulse_threshold_m", &p.split_impulse_threshold_m);
  section.Read("servo_max_force_n", &p.servo_max_force_n);
  section.Read("servo_max_torque_nm", &p.servo_max_torque_nm);
  section.Read("servo_tau_s", &p.servo_tau_s);
  section.Read("contact_distance_m", &p.contact_distance_m);
  section.Read("rebuild_world_on_reset", &p.rebuild_world_on_reset);
  const sim::BulletParamsError err = sim::ValidateBulletParams(p);
  if (!err.key.empty()) section.Fail(err.key, err.message);
  section.Finish();
  return p;
}

}  // namespace evoball::config
