#pragma once
/// @file A self-contained RobotModel with synthetic tables, for the bullet tests, bench/bullet
/// and `evoball bench bullet` when the measured tables are not at hand: the IR reading of sensor s
/// for an object at distance d and bearing b is cos^2(b - direction_s) (front half only) times
/// (1 - d / range), ranges 48 mm (wall) and 28 mm (ball) as in section 5.2; the odometry table
/// holds the nominal wheel movements of each speed level. Never a substitute for the measured
/// tables in experiments (docs/bullet.md).

#include <memory>

#include "world/ir_model.h"
#include "world/model.h"
#include "world/params.h"

namespace evoball::bench {

/// A synthetic IR table with num_distances rows of 2 mm.
world::IrObjectTable SyntheticIrTable(const world::RobotParams& robot, int num_distances);

/// The synthetic model with default geometry; odometry_sd_m is each moving wheel's standard
/// deviation of movement per step, m (a stopped wheel has none).
std::shared_ptr<world::RobotModel> MakeSyntheticModel(double odometry_sd_m = 0.0001);

}  // namespace evoball::bench
