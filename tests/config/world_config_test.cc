#include "config/world_config.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "support/test_dir.h"

namespace evoball::config {
namespace {

world::WorldParams Parse(const std::string& text) {
  ConfigReader root = ConfigReader::FromString(text, "w.yaml");
  ConfigReader section = root.Child("world");
  return ReadWorldParams(section);
}

InputError ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("none");
}

// assets/world.yaml restates the defaults of world/params.h: they must not drift apart.
TEST(WorldConfigTest, AssetsRestateTheDefaults) {
  const world::WorldParams a = LoadWorldParams("assets/world.yaml");
  const world::WorldParams d;
  EXPECT_EQ(a.pitch.length_m, d.pitch.length_m);
  EXPECT_EQ(a.pitch.width_m, d.pitch.width_m);
  EXPECT_EQ(a.pitch.wall_height_m, d.pitch.wall_height_m);
  EXPECT_EQ(a.pitch.goal_width_m, d.pitch.goal_width_m);
  EXPECT_EQ(a.pitch.goal_height_m, d.pitch.goal_height_m);
  EXPECT_EQ(a.pitch.goal_stripe_m, d.pitch.goal_stripe_m);
  EXPECT_EQ(a.pitch.centre_spot_from_goal_m, d.pitch.centre_spot_from_goal_m);
  EXPECT_EQ(a.robot.radius_m, d.robot.radius_m);
  EXPECT_EQ(a.robot.height_m, d.robot.height_m);
  EXPECT_EQ(a.robot.mass_kg, d.robot.mass_kg);
  EXPECT_EQ(a.robot.wheel_base_m, d.robot.wheel_base_m);
  EXPECT_EQ(a.robot.control_step_s, d.robot.control_step_s);
  EXPECT_EQ(a.robot.speed_unit_mps, d.robot.speed_unit_mps);
  EXPECT_EQ(a.robot.speed_levels, d.robot.speed_levels);
  EXPECT_EQ(a.robot.ir_angle_deg, d.robot.ir_angle_deg);
  EXPECT_EQ(a.robot.camera_height_m, d.robot.camera_height_m);
  EXPECT_EQ(a.robot.camera_forward_m, d.robot.camera_forward_m);
  EXPECT_EQ(a.robot.camera_fov_deg, d.robot.camera_fov_deg);
  EXPECT_EQ(a.robot.camera_pixels, d.robot.camera_pixels);
  EXPECT_EQ(a.robot.camera_vertical_spread_deg, d.robot.camera_vertical_spread_deg);
  EXPECT_EQ(a.robot.camera_min_ball_fraction, d.robot.camera_min_ball_fraction);
  EXPECT_EQ(a.ball.radius_m, d.ball.radius_m);
  EXPECT_EQ(a.ball.mass_kg, d.ball.mass_kg);
}

TEST(WorldConfigTest, OverridesAndDefaults) {
  const world::WorldParams w = Parse(
      "world:\n  pitch:\n    length_m: 1.2\n  robot:\n    speed_levels: [-8, -4, -2, 0, 2, 4, 6, "
      "8]\n    camera_fov_deg: 60\n");
  EXPECT_EQ(w.pitch.length_m, 1.2);
  EXPECT_EQ(w.pitch.width_m, world::PitchParams{}.width_m);
  EXPECT_EQ(w.robot.speed_levels[0], -8);
  EXPECT_EQ(w.robot.speed_levels[7], 8);
  EXPECT_EQ(w.robot.camera_fov_deg, 60.0);
  EXPECT_EQ(w.ball.radius_m, world::BallParams{}.radius_m);
  // an empty or absent section gives the defaults
  EXPECT_EQ(Parse("other: 1\n").robot.camera_fov_deg, world::RobotParams{}.camera_fov_deg);
  // --set style overrides reach the section
  ConfigReader root = ConfigReader::FromString("world:\n  ball:\n    mass_kg: 0.05\n", "w.yaml");
  root.ApplyOverride("world.ball.radius_m=0.03");
  ConfigReader section = root.Child("world");
  const world::WorldParams o = ReadWorldParams(section);
  EXPECT_EQ(o.ball.radius_m, 0.03);
  EXPECT_EQ(o.ball.mass_kg, 0.05);
}

TEST(WorldConfigTest, RangeErrorsNameTheKeyAndLine) {
  struct Case {
    std::string text;
    int line;
    std::string key;
    std::string part;
  };
  const Case cases[] = {
      {"world:\n  pitch:\n    length_m: -0.8\n", 3, "world.pitch.length_m",
       "must be > 0, got -0.8"},
      {"world:\n  pitch:\n    goal_width_m: 0.9\n", 3, "world.pitch.goal_width_m", "width_m"},
      {"world:\n  robot:\n    camera_fov_deg: 180\n", 3, "world.robot.camera_fov_deg", "(0, 180)"},
      {"world:\n  robot:\n    camera_fov_deg: 0\n", 3, "world.robot.camera_fov_deg", "(0, 180)"},
      {"world:\n  robot:\n    speed_levels: [0, 1, 2]\n", 3, "world.robot.speed_levels",
       "needs 8 values, got"},
      {"world:\n  robot:\n    speed_levels: [0, 1, 2, 3, 4, 5, 6, 21]\n", 3,
       "world.robot.speed_levels", "[-20, 20]"},
      {"world:\n  robot:\n    ir_angle_deg: [0, 1]\n", 3, "world.robot.ir_angle_deg",
       "needs 8 values, got"},
      {"world:\n  robot:\n    camera_forward_m: 0.05\n", 3, "world.robot.camera_forward_m",
       "radius_m"},
      {"world:\n  robot:\n    camera_min_ball_fraction: 1.5\n", 3,
       "world.robot.camera_min_ball_fraction", "[0, 1]"},
      {"world:\n  robot:\n    wheel_base_m: 0.1\n", 3, "world.robot.wheel_base_m", "diameter"},
      {"world:\n  ball:\n    radius_m: 0.5\n", 3, "world.ball.radius_m", "does not fit"},
      {"world:\n  ball:\n    mass_kg: heavy\n", 3, "world.ball.mass_kg", ""},
      {"world:\n  robot:\n    camera_fov: 36\n", 3, "world.robot.camera_fov", "unknown key"},
      {"world:\n  pitch: {}\n  grass: true\n", 3, "world.grass", "unknown key"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError e = ErrorOf(c.text);
    EXPECT_EQ(e.file(), "w.yaml");
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.key(), c.key);
    EXPECT_NE(e.message().find(c.part), std::string::npos) << e.message();
  }
}

TEST(WorldConfigTest, MissingFileIsAnInputError) {
  io::TestDir dir;
  EXPECT_THROW(LoadWorldParams(dir / "absent.yaml"), InputError);
}

}  // namespace
}  // namespace evoball::config
