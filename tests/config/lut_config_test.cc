// Tests of the lut config sections, the RobotModel builder, the reference-model YAML, the
// shipped default tables (byte-identical to `evoball calibrate --seed 1`) and the fit to the
// measured samples.

#include "config/lut_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/backend_setup.h"
#include "core/error.h"
#include "io/files.h"
#include "io/tables.h"
#include "sim/lut/calibration.h"

namespace evoball::config {
namespace {

TEST(LutConfig, ReadsValuesOverDefaults) {
  ConfigReader root = ConfigReader::FromString(
      "lut:\n  ball_model: ball\n  ir_noise: false\n  substeps: 3\n"
      "  ball:\n    heading_noise_deg: 10\n    deceleration_mps2: 0.3\n"
      "  impossiball:\n    push_spread_deg: 90\n",
      "c.yaml");
  ConfigReader lut = root.Child("lut");
  const sim::LutParams p = ReadLutParams(lut);
  EXPECT_EQ(p.ball_model, sim::BallModel::kBall);
  EXPECT_FALSE(p.ir_noise);
  EXPECT_TRUE(p.odometry_noise);
  EXPECT_EQ(p.substeps, 3);
  EXPECT_DOUBLE_EQ(p.ball.heading_noise_deg, 10.0);
  EXPECT_DOUBLE_EQ(p.ball.deceleration_mps2, 0.3);
  EXPECT_DOUBLE_EQ(p.ball.push_direction_noise_deg, 5.0);  // default (section 8.4.1)
  EXPECT_DOUBLE_EQ(p.impossiball.push_spread_deg, 90.0);
}

TEST(LutConfig, ErrorsNameLineAndKey) {
  auto fails = [](const std::string& yaml, int line, const std::string& key_part) {
    ConfigReader root = ConfigReader::FromString(yaml, "c.yaml");
    ConfigReader lut = root.Child("lut");
    try {
      ReadLutParams(lut);
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "c.yaml");
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.key().find(key_part), std::string::npos) << e.what();
    }
  };
  fails("lut:\n  ball_model: sphere\n", 2, "ball_model");
  fails("lut:\n  ball_modle: box\n", 2, "ball_modle");
  fails("lut:\n  ball:\n    heading_noise_deg: -1\n", 3, "heading_noise_deg");
  fails("lut:\n  substeps: 100\n", 2, "substeps");
}

TEST(LutConfig, TablePathsAndRobotModelFromData) {
  ConfigReader root =
      ConfigReader::FromString("tables:\n  ir_noise: data/ir_noise.txt\n", "c.yaml");
  ConfigReader t = root.Child("tables");
  const TablePaths paths = ReadTablePaths(t);
  EXPECT_EQ(paths.ir_wall, "data/ir_wall.txt");
  const auto model = app::MakeRobotModel(world::WorldParams{}, paths, {});
  ASSERT_NE(model->ir, nullptr);
  EXPECT_EQ(model->ir->wall.num_angles, 180);
  EXPECT_GT(model->ir->ball.num_distances, 5);
  EXPECT_EQ(model->ir->noise.sd_by_bucket.size(), 20u);
  EXPECT_NEAR(model->odometry->entries[7][7].left_mean_m, 0.016, 2e-4);
  TablePaths bad = paths;
  bad.ir_ball = "data/odometry.txt";
  try {
    app::MakeRobotModel(world::WorldParams{}, bad, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "data/odometry.txt");
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(Calibration, ShippedTablesAreTheSeed1OutputByteForByte) {
  const world::WorldParams w;
  const sim::CalibrationProtocol pr;
  const std::string source =
      "evoball calibrate --seed 1 (reference model: built-in defaults; protocols of sections "
      "5.2 and 5.3)";
  const sim::CalibrationTables a = sim::RunCalibration(sim::ReferenceModel{}, w, pr, 1);
  const sim::CalibrationTables b = sim::RunCalibration(sim::ReferenceModel{}, w, pr, 1);
  const std::string wall = io::FormatIrObjectTable(a.ir.wall, "wall", source);
  const std::string ball = io::FormatIrObjectTable(a.ir.ball, "ball", source);
  const std::string noise = io::FormatIrNoiseTable(a.ir.noise, source);
  const std::string odo = io::FormatOdometryTable(a.odometry, source);
  EXPECT_EQ(wall, io::FormatIrObjectTable(b.ir.wall, "wall", source));
  EXPECT_EQ(ball, io::FormatIrObjectTable(b.ir.ball, "ball", source));
  EXPECT_EQ(noise, io::FormatIrNoiseTable(b.ir.noise, source));
  EXPECT_EQ(odo, io::FormatOdometryTable(b.odometry, source));
  EXPECT_EQ(wall, io::ReadFile("data/ir_wall.txt"));
  EXPECT_EQ(ball, io::ReadFile("data/ir_ball.txt"));
  EXPECT_EQ(noise, io::ReadFile("data/ir_noise.txt"));
  EXPECT_EQ(odo, io::ReadFile("data/odometry.txt"));
}

TEST(ReferenceModelYaml, RoundTripsAndIsTheDefault) {
  const sim::ReferenceModel m = LoadReferenceModel("data/reference_model.yaml");
  const sim::ReferenceModel d;
  for (int s = 0; s < world::kNumIr; ++s) {
    EXPECT_DOUBLE_EQ(m.ir.gain[s], d.ir.gain[s]);
    EXPECT_DOUBLE_EQ(m.ir.direction_deg[s], d.ir.direction_deg[s]);
  }
  EXPECT_DOUBLE_EQ(m.ir.wall_decay_m, d.ir.wall_decay_m);
  EXPECT_DOUBLE_EQ(m.ir.noise_peak, d.ir.noise_peak);
  EXPECT_DOUBLE_EQ(m.wheels.right_gain, d.wheels.right_gain);
  ConfigReader bad = ConfigReader::FromString("ir:\n  gain: [1, 2]\n", "m.yaml");
  EXPECT_THROW(ReadReferenceModel(bad), InputError);
}

TEST(IrFit, FitsTheMeasuredSamples) {
  const std::string dir = std::string(EVOBALL_SOURCE_DIR) + "/../shared/data/khepera-ir";
  if (!std::filesystem::exists(dir))
    GTEST_SKIP() << "../shared/data/khepera-ir is absent; cannot fit the measured samples";
  const auto wall = io::ParseNolfiSample(io::ReadFile(dir + "/khepera-wall.sample"), "wall");
  const auto cyl = io::ParseNolfiSample(io::ReadFile(dir + "/khepera-cylinder.sample"), "cyl");
  const sim::IrFitReport rep = sim::FitIrReference(wall, cyl, 0.025, world::RobotParams{});
  EXPECT_LT(rep.wall_rms, 0.04);
  EXPECT_LT(rep.ball_rms, 0.05);
  // The shipped defaults are this fit's result.
  const sim::IrReferenceParams d = sim::IrReferenceParams::Default();
  for (int s = 0; s < world::kNumIr; ++s) {
    EXPECT_NEAR(rep.params.gain[s], d.gain[s], 1e-3 * d.gain[s]) << s;
    EXPECT_NEAR(rep.params.direction_deg[s], d.direction_deg[s], 1e-2) << s;
  }
  EXPECT_NEAR(rep.params.wall_decay_m, d.wall_decay_m, 1e-7);
  EXPECT_NEAR(rep.params.noise_peak, d.noise_peak, 1e-6);
}

}  // namespace
}  // namespace evoball::config
