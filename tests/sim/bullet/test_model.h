#pragma once
// The model of the bullet tests: synthetic tables (bench/support/synthetic_model.h), so that the
// tests never depend on ../shared/data or on the measured tables being installed.

#include <memory>

#include "bench/support/synthetic_model.h"
#include "world/model.h"

namespace evoball::sim::testing {

/// The test model; odometry_sd_m is each moving wheel's movement standard deviation per step.
inline std::shared_ptr<world::RobotModel> MakeTestModel(double odometry_sd_m = 0.0001) {
  return bench::MakeSyntheticModel(odometry_sd_m);
}

}  // namespace evoball::sim::testing
