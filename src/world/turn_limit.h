#pragma once
/// @file A limit on the robot's rotation speed (thesis 8.7: "re-evolve ball spiralling with an
/// additional constraint on the rotational velocity"): a motor command whose nominal turn rate
/// (v_right - v_left) / wheel_base exceeds RobotParams::max_turn_dps is replaced by the command,
/// among those within the limit, nearest to it in wheel speeds. Both backends apply it in Step.

#include "world/backend_types.h"
#include "world/params.h"

namespace evoball::world {

/// Nominal turn rate of a command from the wheel speed levels and the wheel base, degrees/s
/// (counter-clockwise positive).
double NominalTurnRateDps(const MotorCommand& command, const RobotParams& robot) noexcept;

/// The command itself when robot.max_turn_dps is 0 or its nominal turn rate is within it (with
/// a 1e-9 tolerance); else the command within the limit whose wheel speeds are nearest
/// (Euclidean, in m/s) to the command's, ties to the one nearest in mean speed, then the lowest
/// left and right level indices. Level indices are clamped to 0..7 first.
MotorCommand LimitTurnRate(const MotorCommand& command, const RobotParams& robot) noexcept;

}  // namespace evoball::world
