// Synthetic tables for tests and benchmarks (see synthetic_model.h).

#include "bench/support/synthetic_model.h"

#include <cmath>

#include "core/types.h"
#include "world/odometry_model.h"

namespace evoball::bench {

world::IrObjectTable SyntheticIrTable(const world::RobotParams& robot, int num_distances) {
  world::IrObjectTable t;
  t.num_distances = num_distances;
  t.readings.assign(static_cast<std::size_t>(num_distances) * t.num_angles * world::kNumIr, 0.f);
  const double range = t.first_distance_m + num_distances * t.distance_step_m;
  for (int d = 0; d < num_distances; ++d) {
    const double dist = t.first_distance_m + d * t.distance_step_m;
    for (int a = 0; a < t.num_angles; ++a) {
      const double bearing = DegToRad(a * 360.0 / t.num_angles);
      for (int s = 0; s < world::kNumIr; ++s) {
        const double c = std::cos(bearing - DegToRad(robot.ir_angle_deg[s]));
        const double v = c > 0 ? c * c * (1.0 - dist / range) : 0.0;
        t.readings[(static_cast<std::size_t>(d) * t.num_angles + a) * world::kNumIr + s] =
            static_cast<float>(v);
      }
    }
  }
  return t;
}

std::shared_ptr<world::RobotModel> MakeSyntheticModel(double odometry_sd_m) {
  auto model = std::make_shared<world::RobotModel>();
  auto ir = std::make_shared<world::IrTables>();
  ir->wall = SyntheticIrTable(model->params.robot, 24);  // visible to 48 mm (section 5.2)
  ir->ball = SyntheticIrTable(model->params.robot, 14);  // visible to 28 mm
  ir->noise.sd_by_bucket = {0.002f, 0.01f, 0.02f, 0.02f, 0.01f};
  auto odo = std::make_shared<world::OdometryTable>();
  const auto& rp = model->params.robot;
  odo->step_s = rp.control_step_s;
  for (int l = 0; l < world::kNumSpeedLevels; ++l)
    for (int r = 0; r < world::kNumSpeedLevels; ++r) {
      world::WheelStats& e = odo->entries[l][r];
      e.left_mean_m = rp.LevelSpeed(l) * rp.control_step_s;
      e.right_mean_m = rp.LevelSpeed(r) * rp.control_step_s;
      const bool still_l = rp.speed_levels[l] == 0, still_r = rp.speed_levels[r] == 0;
      e.left_sd_m = still_l ? 0.0 : odometry_sd_m;
      e.right_sd_m = still_r ? 0.0 : odometry_sd_m;
    }
  model->ir = ir;
  model->odometry = odo;
  return model;
}

}  // namespace evoball::bench
