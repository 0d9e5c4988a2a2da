#pragma once
/// @file The trivial reactive controller of the plain-scene speed benchmark (issue 3: one
/// robot, ball and walls, IR only): full speed ahead, turning away from the side whose front
/// IRs read more. `evoball bench tasks` and bench/tasks time the same controller.

#include "tasks/controller.h"

namespace evoball::tasks {

/// Forward at level 7 while IR 0-5 sum below 0.2, else turn (7, 2) or (2, 7) away from the
/// side (IR 0-2 left, IR 3-5 right) that reads more.
class ReactiveController final : public Controller {
 public:
  /// The command for this step's IR readings.
  world::MotorCommand Act(const world::Observation& o) noexcept override {
    const double l = o.ir[0] + o.ir[1] + o.ir[2], r = o.ir[3] + o.ir[4] + o.ir[5];
    if (l + r < 0.2) return {7, 7};
    return l > r ? world::MotorCommand{7, 2} : world::MotorCommand{2, 7};
  }
};

}  // namespace evoball::tasks
