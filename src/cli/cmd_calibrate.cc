// `evoball calibrate`: runs the thesis's measurement protocols (sections 5.2, 5.3) against the
// reference Khepera model and writes the four default tables; with --fit-samples, fits the
// reference model's IR parameters to measured Nolfi-format samples instead. `calibrate
// odometry` and `calibrate ball` (fits to logs of real motion) live in cmd_calibrate_logs.cc.

#include <fmt/core.h>

#include <cstdint>
#include <memory>
#include <string>

#include "cli/command.h"
#include "config/lut_config.h"
#include "core/error.h"
#include "io/files.h"
#include "io/tables.h"
#include "sim/lut/calibration.h"

namespace evoball::cli {
namespace {

struct CalibrateOptions {
  std::string out;
  std::uint64_t seed = 1;
  std::string model;
  std::string fit_samples;
  double cylinder_radius_mm = 25.0;
  std::string write_model;
};

void Fit(const CalibrateOptions& o) {
  const std::string wall_path = o.fit_samples + "/khepera-wall.sample";
  const std::string cyl_path = o.fit_samples + "/khepera-cylinder.sample";
  const world::IrObjectTable wall = io::ParseNolfiSample(io::ReadFile(wall_path), wall_path);
  const world::IrObjectTable cyl = io::ParseNolfiSample(io::ReadFile(cyl_path), cyl_path);
  const world::RobotParams robot;
  const sim::IrFitReport rep = sim::FitIrReference(wall, cyl, o.cylinder_radius_mm * 1e-3, robot);
  sim::ReferenceModel model;
  model.ir = rep.params;
  const std::string provenance = fmt::format(
      "IR fitted by `evoball calibrate --fit-samples {}` to khepera-wall.sample (rms {:.4f}, {} "
      "iterations) and khepera-cylinder.sample (radius {:g} mm, rms {:.4f}, {} iterations); "
      "wheels: documented assumptions (docs/lut.md)",
      o.fit_samples, rep.wall_rms, rep.wall_iterations, o.cylinder_radius_mm, rep.ball_rms,
      rep.ball_iterations);
  const std::string yaml = config::FormatReferenceModel(model, provenance);
  fmt::print("{}", yaml);
  fmt::print("# noise sd estimate per 0.1 reading bucket:");
  for (double v : rep.noise_sd_by_bucket) fmt::print(" {:.4f}", v);
  fmt::print("\n");
  if (!o.write_model.empty()) io::WriteFileAtomic(o.write_model, yaml);
}

void Calibrate(const CalibrateOptions& o) {
  if (o.out.empty()) throw InputError("", 0, "--out", "is required (or use --fit-samples)");
  const sim::ReferenceModel model =
      o.model.empty() ? sim::ReferenceModel{} : config::LoadReferenceModel(o.model);
  const world::WorldParams world;
  const sim::CalibrationProtocol protocol;
  const sim::CalibrationTables t = sim::RunCalibration(model, world, protocol, o.seed);
  const std::string source = fmt::format(
      "evoball calibrate --seed {} (reference model: {}; protocols of sections 5.2 "
      "and 5.3)",
      o.seed, o.model.empty() ? "built-in defaults" : o.model);
  io::EnsureDirectory(o.out);
  io::WriteFileAtomic(o.out + "/ir_wall.txt", io::FormatIrObjectTable(t.ir.wall, "wall", source));
  io::WriteFileAtomic(o.out + "/ir_ball.txt", io::FormatIrObjectTable(t.ir.ball, "ball", source));
  io::WriteFileAtomic(o.out + "/ir_noise.txt", io::FormatIrNoiseTable(t.ir.noise, source));
  io::WriteFileAtomic(o.out + "/odometry.txt", io::FormatOdometryTable(t.odometry, source));
  fmt::print(
      "{}: wall {} distances ({:g}..{:g} mm), ball {} distances ({:g}..{:g} mm), {} noise "
      "buckets, 8 x 8 odometry\n",
      o.out, t.ir.wall.num_distances, protocol.first_distance_m * 1e3,
      (protocol.first_distance_m + (t.ir.wall.num_distances - 1) * protocol.distance_step_m) * 1e3,
      t.ir.ball.num_distances, protocol.first_distance_m * 1e3,
      (protocol.first_distance_m + (t.ir.ball.num_distances - 1) * protocol.distance_step_m) * 1e3,
      t.ir.noise.sd_by_bucket.size());
}

EVOBALL_REGISTER_COMMAND(55, [](CLI::App& app, int* exit_status) {
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Measure IR and odometry tables from the reference Khepera model (or fit it)");
  auto o = std::make_shared<CalibrateOptions>();
  sub->add_option("--out", o->out, "directory for ir_wall/ir_ball/ir_noise/odometry.txt")
      ->check(NonEmptyPath());
  sub->add_option("--seed", o->seed, "seed of the simulated measurements")
      ->check(Unsigned64())
      ->capture_default_str();
  sub->add_option("--model", o->model, "reference model YAML (default: built-in fitted values)");
  sub->add_option("--fit-samples", o->fit_samples,
                  "fit the IR model to DIR/khepera-wall.sample and DIR/khepera-cylinder.sample");
  sub->add_option("--cylinder-radius-mm", o->cylinder_radius_mm, "radius of the sampled cylinder")
      ->check(Positive())
      ->capture_default_str();
  sub->add_option("--write-model", o->write_model, "with --fit-samples: write the fitted YAML");
  sub->final_callback([sub, o, exit_status] {
    for (const CLI::App* child : sub->get_subcommands({}))
      if (child->parsed()) return;  // `calibrate odometry` / `calibrate ball` ran
    if (!o->fit_samples.empty())
      Fit(*o);
    else
      Calibrate(*o);
    *exit_status = 0;
  });
});

}  // namespace
}  // namespace evoball::cli
