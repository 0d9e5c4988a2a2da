// The `lut:` and `tables:` config sections, the RobotModel builder, and the reference model YAML.

#include "config/lut_config.h"

#include <fmt/format.h>

#include "core/error.h"

namespace evoball::config {

sim::LutParams ReadLutParams(ConfigReader& section) {
  sim::LutParams p;
  ReadSection(section, &p);
  return p;
}

TablePaths ReadTablePaths(ConfigReader& section) {
  TablePaths t;
  ReadSection(section, &t);
  return t;
}

sim::ReferenceModel ReadReferenceModel(ConfigReader& root) {
  sim::ReferenceModel m;
  ReadArchive a(&root);
  Serialize(&a, &m);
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
