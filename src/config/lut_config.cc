// The `lut:` and `tables:` config sections, the RobotModel builder, and the reference model YAML.

#include "config/lut_config.h"

#include <fmt/format.h>

#include <vector>

#include "core/error.h"

namespace evoball::config {
namespace {

void ReadEight(ConfigReader& r, const char* key, std::array<double, world::kNumIr>* out) {
  if (!r.Has(key)) return;
  std::vector<double> v;
  r.Read(key, &v);
  r.Require(v.size() == out->size(), key, fmt::format("needs {} values", out->size()));
  for (std::size_t i = 0; i < v.size(); ++i) (*out)[i] = v[i];
}

}  // namespace

sim::LutParams ReadLutParams(ConfigReader& section) {
  sim::LutParams p;
  std::string model = "box";
  section.Read("ball_model", &model);
  if (model == "box") {
    p.ball_model = sim::BallModel::kBox;
  } else if (model == "ball") {
    p.ball_model = sim::BallModel::kBall;
  } else if (model == "impossiball") {
    p.ball_model = sim::BallModel::kImpossiball;
  } else {
    section.Fail("ball_model",
                 fmt::format("unknown ball model '{}' (known: box, ball, impossiball)", model));
  }
  section.Read("ir_noise", &p.ir_noise);
  section.Read("odometry_noise", &p.odometry_noise);
  section.Read("end_on_robot_wall", &p.end_on_robot_wall);
  section.Read("end_on_ball_in_goal", &p.end_on_ball_in_goal);
  section.Read("substeps", &p.substeps);
  section.Read("sensor_substeps", &p.sensor_substeps);
  section.Require(p.substeps >= 2 && p.substeps <= sim::kMaxLutSubsteps, "substeps",
                  fmt::format("must be in 2..{}", sim::kMaxLutSubsteps));
  {
    ConfigReader b = section.Child("ball");
    b.ReadNonNegative("deceleration_mps2", &p.ball.deceleration_mps2);
    b.ReadNonNegative("deceleration_sd_mps2", &p.ball.deceleration_sd_mps2);
    b.ReadNonNegative("heading_noise_deg", &p.ball.heading_noise_deg);
    b.ReadNonNegative("push_direction_noise_deg", &p.ball.push_direction_noise_deg);
    b.ReadNonNegative("separation_sd_m", &p.ball.separation_sd_m);
    b.Finish();
  }
  {
    ConfigReader b = section.Child("impossiball");
    b.ReadNonNegative("push_spread_deg", &p.impossiball.push_spread_deg);
    b.Require(p.impossiball.push_spread_deg <= 180.0, "push_spread_deg", "must be <= 180");
    b.ReadNonNegative("speed_factor_min", &p.impossiball.speed_factor_min);
    b.ReadNonNegative("speed_factor_max", &p.impossiball.speed_factor_max);
    b.Require(p.impossiball.speed_factor_max >= p.impossiball.speed_factor_min, "speed_factor_max",
              "must be >= speed_factor_min");
    b.ReadNonNegative("heading_noise_deg", &p.impossiball.heading_noise_deg);
    b.ReadNonNegative("deceleration_mps2", &p.impossiball.deceleration_mps2);
    b.Finish();
  }
  section.Finish();
  return p;
}

TablePaths ReadTablePaths(ConfigReader& section) {
  TablePaths t;
  section.Read("ir_wall", &t.ir_wall);
  section.Read("ir_ball", &t.ir_ball);
  section.Read("ir_noise", &t.ir_noise);
  section.Read("odometry", &t.odometry);
  section.Finish();
  return t;
}

sim::ReferenceModel ReadReferenceModel(ConfigReader& root) {
  sim::ReferenceModel m;
  {
    ConfigReader r = root.Child("ir");
    sim::IrReferenceParams& p = m.ir;
    ReadEight(r, "gain", &p.gain);
    for (double g : p.gain) r.Require(g > 0.0, "gain", "values must be > 0");
    ReadEight(r, "direction_deg", &p.direction_deg);
    r.ReadPositive("wall_decay_m", &p.wall_decay_m);
    r.ReadPositive("wall_shape", &p.wall_shape);
    r.ReadPositive("wall_lobe_deg", &p.wall_lobe_deg);
    r.ReadPositive("ball_gain", &p.ball_gain);
    r.ReadPositive("ball_decay_m", &p.ball_decay_m);
    r.ReadPositive("ball_shape", &p.ball_shape);
    r.ReadPositive("ball_lobe_deg", &p.ball_lobe_deg);
    r.ReadNonNegative("noise_floor", &p.noise_floor);
    r.ReadNonNegative("noise_peak", &p.noise_peak);
    r.ReadNonNegative("quantum", &p.quantum);
    r.Finish();
  }
  {
    ConfigReader r = root.Child("wheels");
    sim::WheelReferenceParams& w = m.wheels;
    r.ReadPositive("left_gain", &w.left_gain);
    r.ReadPositive("right_gain", &w.right_gain);
    r.ReadNonNegative("sd_floor_m", &w.sd_floor_m);
    r.ReadNonNegative("sd_relative", &w.sd_relative);
    r.ReadNonNegative("odometry_unit_m", &w.odometry_unit_m);
    r.Finish();
  }
  return m;
}

sim::ReferenceModel LoadReferenceModel(const std::string& path) {
  ConfigReader root = ConfigReader::FromFile(path);
  sim::ReferenceModel m = ReadReferenceModel(root);
  root.Finish();
  return m;
}

std::string FormatReferenceModel(const sim::ReferenceModel& m, const std::string& provenance) {
  const sim::IrReferenceParams& p = m.ir;
  const sim::WheelReferenceParams& w = m.wheels;
  return fmt::format(
      "# The reference Khepera model of `evoball calibrate` (docs/lut.md).\n# {}\n"
      "ir:\n"
      "  gain: [{:.6g}]            # per-sensor gain, 1\n"
      "  direction_deg: [{:.6g}]   # per-sensor direction, degrees counter-clockwise\n"
      "  wall_decay_m: {:.6g}\n  wall_shape: {:.6g}\n  wall_lobe_deg: {:.6g}\n"
      "  ball_gain: {:.6g}\n  ball_decay_m: {:.6g}\n  ball_shape: {:.6g}\n"
      "  ball_lobe_deg: {:.6g}\n  noise_floor: {:.6g}\n  noise_peak: {:.6g}\n  quantum: {:.9g}\n"
      "wheels:\n  left_gain: {:.6g}\n  right_gain: {:.6g}\n  sd_floor_m: {:.6g}\n"
      "  sd_relative: {:.6g}\n  odometry_unit_m: {:.6g}\n",
      provenance, fmt::join(p.gain, ", "), fmt::join(p.direction_deg, ", "), p.wall_decay_m,
      p.wall_shape, p.wall_lobe_deg, p.ball_gain, p.ball_decay_m, p.ball_shape, p.ball_lobe_deg,
      p.noise_floor, p.noise_peak, p.quantum, w.left_gain, w.right_gain, w.sd_floor_m,
      w.sd_relative, w.odometry_unit_m);
}

}  // namespace evoball::config
