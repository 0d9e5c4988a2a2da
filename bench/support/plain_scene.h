#pragma once
/// @file The plain scene of the speed benchmarks (bench/lut, bench/tasks, `evoball bench lut`,
/// `evoball bench tasks`): one robot, the ball and the walls, IR only, driven by one trivial
/// reactive controller; a trial restarts when it ends.

#include <cstdint>

#include "tasks/controller.h"
#include "world/backend.h"

namespace evoball::bench {

/// The plain scene's reactive controller: forward at level 7 while IR 0-5 sum below 0.2, else
/// turn (7, 2) or (2, 7) away from the side (IR 0-2 left, IR 3-5 right) that reads more.
inline world::MotorCommand ReactiveCommand(const world::Observation& o) noexcept {
  const double l = o.ir[0] + o.ir[1] + o.ir[2], r = o.ir[3] + o.ir[4] + o.ir[5];
  if (l + r < 0.2) return {7, 7};
  return l > r ? world::MotorCommand{7, 2} : world::MotorCommand{2, 7};
}

/// ReactiveCommand as a tasks::Controller (for the robot-task benchmarks' trial loops).
class ReactiveController final : public tasks::Controller {
 public:
  /// The command for this step's IR readings.
  world::MotorCommand Act(const world::Observation& o) noexcept override {
    return ReactiveCommand(o);
  }
};

/// Runs `steps` control steps of the plain scene on backend with ReactiveCommand, restarting
/// trials (200 steps at most, or on termination) from a fixed rotation of starts with seeds
/// seed, seed + 1, ...; returns a checksum of the final poses (so that the work cannot be
/// optimised away).
double RunScene(world::Backend& backend, std::int64_t steps, std::uint64_t seed);

}  // namespace evoball::bench
