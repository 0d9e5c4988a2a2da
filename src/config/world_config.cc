#include "config/world_config.h"

#include <string>

namespace evoball::config {

world::WorldParams ReadWorldParams(ConfigReader& section) {
  world::WorldParams w;
  ConfigReader pitch = section.Child("pitch");
  ReadSection(pitch, &w.pitch);
  ConfigReader robot = section.Child("robot");
  ReadSection(robot, &w.robot);
  ConfigReader ball = section.Child("ball");
  ReadSection(ball, &w.ball);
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
