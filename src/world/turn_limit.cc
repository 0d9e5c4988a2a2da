#include "world/turn_limit.h"

#include <algorithm>
#include <cmath>

namespace evoball::world {

double NominalTurnRateDps(const MotorCommand& command, const RobotParams& robot) noexcept {
  const int l = std::clamp(command.left, 0, kNumSpeedLevels - 1);
  const int r = std::clamp(command.right, 0, kNumSpeedLevels - 1);
  return RadToDeg((robot.LevelSpeed(r) - robot.LevelSpeed(l)) / robot.wheel_base_m);
}

MotorCommand LimitTurnRate(const MotorCommand& command, const RobotParams& robot) noexcept {
  const MotorCommand c{std::clamp(command.left, 0, kNumSpeedLevels - 1),
                       std::clamp(command.right, 0, kNumSpeedLevels - 1)};
  constexpr double kTolerance = 1e-9;
  if (robot.max_turn_dps <= 0.0 ||
      std::abs(NominalTurnRateDps(c, robot)) <= robot.max_turn_dps + kTolerance)
    return c;
  const double vl = robot.LevelSpeed(c.left), vr = robot.LevelSpeed(c.right);
  MotorCommand best = c;
  double best_distance = INFINITY, best_mean = INFINITY;
  for (int l = 0; l < kNumSpeedLevels; ++l)
    for (int r = 0; r < kNumSpeedLevels; ++r) {
      const MotorCommand k{l, r};
      if (std::abs(NominalTurnRateDps(k, robot)) > robot.max_turn_dps + kTolerance) continue;
      const double dl = robot.LevelSpeed(l) - vl, dr = robot.LevelSpeed(r) - vr;
      const double distance = dl * dl + dr * dr, mean = std::abs(dl + dr);
      if (distance < best_distance - 1e-15 ||
          (std::abs(distance - best_distance) <= 1e-15 && mean < best_mean - 1e-15)) {
        best = k;
        best_distance = distance;
        best_mean = mean;
      }
    }
  return best;
}

}  // namespace evoball::world
