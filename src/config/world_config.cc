#include "config/world_config.h"

#include <cstddef>
#include <string>
#include <vector>

namespace evoball::config {
namespace {

void ReadPitch(ConfigReader& r, world::PitchParams* p) {
  r.ReadPositive("length_m", &p->length_m);
  r.ReadPositive("width_m", &p->width_m);
  r.ReadPositive("wall_height_m", &p->wall_height_m);
  r.ReadPositive("goal_width_m", &p->goal_width_m);
  r.Require(p->goal_width_m <= p->width_m, "goal_width_m", "must not exceed width_m");
  r.ReadPositive("goal_height_m", &p->goal_height_m);
  r.ReadPositive("goal_stripe_m", &p->goal_stripe_m);
  r.Require(p->goal_stripe_m <= p->goal_width_m, "goal_stripe_m", "must not exceed goal_width_m");
  r.ReadPositive("centre_spot_from_goal_m", &p->centre_spot_from_goal_m);
  r.Require(p->centre_spot_from_goal_m < p->length_m, "centre_spot_from_goal_m",
            "must be less than length_m");
  r.Finish();
}

void ReadRobot(ConfigReader& r, world::RobotParams* p) {
  r.ReadPositive("radius_m", &p->radius_m);
  r.ReadPositive("height_m", &p->height_m);
  r.ReadPositive("mass_kg", &p->mass_kg);
  r.ReadPositive("wheel_base_m", &p->wheel_base_m);
  r.Require(p->wheel_base_m <= 2.0 * p->radius_m, "wheel_base_m",
            "must not exceed the body diameter (2 radius_m)");
  r.ReadPositive("control_step_s", &p->control_step_s);
  r.ReadPositive("speed_unit_mps", &p->speed_unit_mps);
  if (r.Has("speed_levels")) {
    std::vector<int> levels;
    r.Read("speed_levels", &levels);
    r.Require(levels.size() == p->speed_levels.size(), "speed_levels",
              "must list exactly " + std::to_string(p->speed_levels.size()) + " levels, got " +
                  std::to_string(levels.size()));
    for (std::size_t i = 0; i < levels.size(); ++i) {
      r.Require(levels[i] >= -20 && levels[i] <= 20, "speed_levels",
                "level " + std::to_string(i) + " must be in [-20, 20] speed units, got " +
                    std::to_string(levels[i]));
      p->speed_levels[i] = levels[i];
    }
  }
  if (r.Has("ir_angle_deg")) {
    std::vector<double> angles;
    r.Read("ir_angle_deg", &angles);
    r.Require(angles.size() == p->ir_angle_deg.size(), "ir_angle_deg",
              "must list exactly " + std::to_string(p->ir_angle_deg.size()) + " angles, got " +
                  std::to_string(angles.size()));
    for (std::size_t i = 0; i < angles.size(); ++i) {
      r.Require(angles[i] >= -180.0 && angles[i] <= 180.0, "ir_angle_deg",
                "angle " + std::to_string(i) + " must be in [-180, 180] degrees");
      p->ir_angle_deg[i] = angles[i];
    }
  }
  r.ReadPositive("camera_height_m", &p->camera_height_m);
  r.Read("camera_forward_m", &p->camera_forward_m);
  r.Require(p->camera_forward_m >= 0.0 && p->camera_forward_m < p->radius_m, "camera_forward_m",
            "must be in [0, radius_m)");
  r.Read("camera_fov_deg", &p->camera_fov_deg);
  r.Require(p->camera_fov_deg > 0.0 && p->camera_fov_deg < 180.0, "camera_fov_deg",
            "must be in (0, 180) degrees, got " + std::to_string(p->camera_fov_deg));
  r.Read("camera_pixels", &p->camera_pixels);
  r.Require(p->camera_pixels >= 1 && p->camera_pixels <= 4096, "camera_pixels",
            "must be in [1, 4096]");
  r.Read("camera_vertical_spread_deg", &p->camera_vertical_spread_deg);
  r.Require(p->camera_vertical_spread_deg > 0.0 && p->camera_vertical_spread_deg < 90.0,
            "camera_vertical_spread_deg", "must be in (0, 90) degrees");
  r.ReadInRange("camera_min_ball_fraction", &p->camera_min_ball_fraction, 0.0, 1.0);
  r.Finish();
}

void ReadBall(ConfigReader& r, world::BallParams* p) {
  r.ReadPositive("radius_m", &p->radius_m);
  r.ReadPositive("mass_kg", &p->mass_kg);
  r.Finish();
}

}  // namespace

world::WorldParams ReadWorldParams(ConfigReader& section) {
  world::WorldParams w;
  ConfigReader pitch = section.Child("pitch");
  ReadPitch(pitch, &w.pitch);
  ConfigReader robot = section.Child("robot");
  ReadRobot(robot, &w.robot);
  ConfigReader ball = section.Child("ball");
  ReadBall(ball, &w.ball);
  // things must fit on the pitch
  const double smaller_side =
      w.pitch.length_m < w.pitch.width_m ? w.pitch.length_m : w.pitch.width_m;
  robot.Require(2.0 * w.robot.radius_m < smaller_side, "radius_m",
                "the robot does not fit on the pitch");
  ball.Require(2.0 * w.ball.radius_m < smaller_side, "radius_m",
               "the ball does not fit on the pitch");
  section.Finish();
  return w;
}

world::WorldParams LoadWorldParams(const std::string& path) {
  ConfigReader root = ConfigReader::FromFile(path);
  ConfigReader section = root.Child("world");
  return ReadWorldParams(section);
}

}  // namespace evoball::config
