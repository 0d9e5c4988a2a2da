#include "config/bullet_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"

namespace evoball::config {
namespace {

sim::BulletParams Parse(const std::string& yaml) {
  auto root = ConfigReader::FromString(yaml, "b.yaml");
  ConfigReader section = root.Child("bullet");
  return ReadBulletParams(section);
}

// The InputError of parsing yaml, or a failure when it parses.
InputError ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << yaml;
  return InputError("none");
}

TEST(BulletConfig, EmptySectionGivesTheDefaults) {
  const sim::BulletParams p = Parse("bullet: {}\n");
  const sim::BulletParams d;
  EXPECT_EQ(p.mode, sim::BulletMode::kThesis);
  EXPECT_EQ(p.robot_shape, sim::RobotShape::kSphereProxy);
  EXPECT_EQ(p.substep_hz, d.substep_hz);
  EXPECT_EQ(p.ball_rolling_resistance, d.ball_rolling_resistance);
  EXPECT_EQ(p.servo_max_force_n, d.servo_max_force_n);
  EXPECT_FALSE(p.end_on_ball_in_goal);
}

TEST(BulletConfig, ReadsEveryKey) {
  const sim::BulletParams p = Parse(
      "bullet:\n"
      "  mode: physics\n"
      "  robot_shape: cylinder\n"
      "  end_on_ball_in_goal: true\n"
      "  substep_hz: 480\n"
      "  solver_iterations: 20\n"
      "  ball_inertia_factor: 0.4\n"
      "  ball_rolling_resistance: 0.03\n"
      "  ball_spin_resistance_m: 0.002\n"
      "  ball_floor_friction: 0.6\n"
      "  ball_wall_friction: 0.2\n"
      "  ball_robot_friction: 0.1\n"
      "  ball_wall_restitution: 0.7\n"
      "  ball_robot_restitution: 0.5\n"
      "  restitution_threshold_mps: 0.01\n"
      "  split_impulse_threshold_m: -0.00002\n"
      "  servo_max_force_n: 0.8\n"
      "  servo_max_torque_nm: 0.004\n"
      "  servo_tau_s: 0.02\n"
      "  contact_distance_m: 0.0003\n"
      "  rebuild_world_on_reset: true\n");
  EXPECT_EQ(p.mode, sim::BulletMode::kPhysics);
  EXPECT_EQ(p.robot_shape, sim::RobotShape::kCylinder);
  EXPECT_TRUE(p.end_on_ball_in_goal);
  EXPECT_EQ(p.substep_hz, 480.0);
  EXPECT_EQ(p.solver_iterations, 20);
  EXPECT_EQ(p.ball_inertia_factor, 0.4);
  EXPECT_EQ(p.ball_rolling_resistance, 0.03);
  EXPECT_EQ(p.ball_spin_resistance_m, 0.002);
  EXPECT_EQ(p.ball_floor_friction, 0.6);
  EXPECT_EQ(p.ball_wall_friction, 0.2);
  EXPECT_EQ(p.ball_robot_friction, 0.1);
  EXPECT_EQ(p.ball_wall_restitution, 0.7);
  EXPECT_EQ(p.ball_robot_restitution, 0.5);
  EXPECT_EQ(p.restitution_threshold_mps, 0.01);
  EXPECT_EQ(p.split_impulse_threshold_m, -0.00002);
  EXPECT_EQ(p.servo_max_force_n, 0.8);
  EXPECT_EQ(p.servo_max_torque_nm, 0.004);
  EXPECT_EQ(p.servo_tau_s, 0.02);
  EXPECT_EQ(p.contact_distance_m, 0.0003);
  EXPECT_TRUE(p.rebuild_world_on_reset);
}

TEST(BulletConfig, OutOfRangeValuesNameFileLineAndKey) {
  InputError e = ErrorOf("bullet:\n  substep_hz: 0\n");
  EXPECT_EQ(e.file(), "b.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "bullet.substep_hz");
  e = ErrorOf("bullet:\n  mode: physics\n  ball_floor_friction: -0.5\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "bullet.ball_floor_friction");
  e = ErrorOf("bullet:\n  ball_wall_restitution: 1.2\n");
  EXPECT_EQ(e.key(), "bullet.ball_wall_restitution");
  e = ErrorOf("bullet:\n  servo_max_force_n: 0\n");
  EXPECT_EQ(e.key(), "bullet.servo_max_force_n");
  e = ErrorOf("bullet:\n  solver_iterations: 0\n");
  EXPECT_EQ(e.key(), "bullet.solver_iterations");
}

TEST(BulletConfig, TheRangesAreTheFieldLists) {
  EXPECT_EQ(ErrorOf("bullet:\n  substep_hz: 5\n").message(), "must be in [10, 10000], got 5");
  EXPECT_EQ(ErrorOf("bullet:\n  servo_max_torque_nm: 0\n").message(),
            "must be in [1e-09, 10], got 0");
  EXPECT_EQ(ErrorOf("bullet:\n  split_impulse_threshold_m: 0.5\n").message(),
            "must be in [-0.01, 0], got 0.5");
  // values set in code are checked against the same list
  EXPECT_EQ(FirstRangeProblem(sim::BulletParams{}).first, "");
  sim::BulletParams p;
  p.ball_wall_restitution = 1.5;
  EXPECT_EQ(FirstRangeProblem(p), (std::pair<std::string, std::string>{
                                      "ball_wall_restitution", "must be in [0, 1], got 1.5"}));
  p = {};
  p.wheel_slip_sd = std::nan("");
  EXPECT_EQ(FirstRangeProblem(p).first, "wheel_slip_sd");
}

TEST(BulletConfig, UnknownKeysWrongTypesAndModesAreErrors) {
  InputError e = ErrorOf("bullet:\n  substep_hertz: 240\n");
  EXPECT_EQ(e.key(), "bullet.substep_hertz");
  EXPECT_EQ(e.line(), 2);
  e = ErrorOf("bullet:\n  ball_floor_friction: sticky\n");
  EXPECT_EQ(e.key(), "bullet.ball_floor_friction");
  e = ErrorOf("bullet:\n  mode: arcade\n");
  EXPECT_EQ(e.key(), "bullet.mode");
  EXPECT_NE(std::string(e.what()).find("physics"), std::string::npos);
  e = ErrorOf("bullet:\n  robot_shape: cube\n");
  EXPECT_EQ(e.key(), "bullet.robot_shape");
}

TEST(BulletConfig, OverridesApply) {
  auto root = ConfigReader::FromString("bullet:\n  mode: thesis\n", "b.yaml");
  root.ApplyOverride("bullet.mode=physics");
  root.ApplyOverride("bullet.substep_hz=120");
  ConfigReader section = root.Child("bullet");
  const sim::BulletParams p = ReadBulletParams(section);
  EXPECT_EQ(p.mode, sim::BulletMode::kPhysics);
  EXPECT_EQ(p.substep_hz, 120.0);
}

}  // namespace
}  // namespace evoball::config
