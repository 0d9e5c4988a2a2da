// End to end: `evoball dataset import` and `evoball calibrate odometry|ball` on good and bad
// input (bad input exits 2 and writes nothing).

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "core/rng.h"
#include "io/motion_logs.h"
#include "io/tables.h"
#include "sim/lut/calibration.h"
#include "world/odometry_model.h"

namespace evoball::cli {
namespace {

namespace fs = std::filesystem;

// A label-only CSV: per category n strips, a bright pixel 16 on ball images; one grey level
// out of range on line bad_line (0: none).
std::string LabelCsv(int per_category, int bad_line = 0) {
  std::string s = "label";
  for (int k = 0; k < 32; ++k) s += fmt::format(",p{}", k);
  s += "\n";
  int line = 1;
  for (const std::string label : {"ball", "goal", "ball_goal", "background"})
    for (int i = 0; i < per_category; ++i) {
      ++line;
      s += label;
      for (int k = 0; k < 32; ++k) {
        int v = (i * 13 + k * 7) % 120 + (label.rfind("ball", 0) == 0 && k == 16 ? 120 : 0);
        if (line == bad_line && k == 5) v = 300;
        s += fmt::format(",{}", v);
      }
      s += "\n";
    }
  return s;
}

TEST(DatasetImportCli, ImportsTrainsCharacterisesAndRejectsBadRows) {
  TempDir dir;
  { std::ofstream(dir / "bad.csv") << LabelCsv(60, 7); }
  RunResult r = RunEvoball({"dataset", "import", "--csv", dir / "bad.csv", "--out", dir / "ds",
                            "--set", "splits.train=40", "--set", "splits.validation=40"},
                           dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(dir / "bad.csv:7"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("p5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "ds"));
  { std::ofstream(dir / "good.csv") << LabelCsv(60); }
  r = RunEvoball({"dataset", "import", "--csv", dir / "good.csv", "--out", dir / "ds", "--set",
                  "splits.train=40", "--set", "splits.validation=40"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("imported: 240 images"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "ds/checksums.txt"));
  const std::string cfg = std::string(EVOBALL_SOURCE_DIR) + "/configs/sensors/ball_detector.yaml";
  r = RunEvoball({"sensor", "train", cfg, "--dataset", dir / "ds", "--out", dir / "s", "--set",
                  "gp.population=40", "--set", "gp.generations=2", "--set", "baselines=false"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunEvoball({"sensor", "characterise", dir / "s/ball_detector.yaml", "--dataset", dir / "ds",
                  "--out", dir / "t.yaml"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: the dataset has no robot and ball poses"), std::string::npos)
      << r.out;
  // A position sensor cannot be trained without ball_position labels.
  r = RunEvoball(
      {"sensor", "train", std::string(EVOBALL_SOURCE_DIR) + "/configs/sensors/ball_position.yaml",
       "--dataset", dir / "ds", "--out", dir / "p"},
      dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ball_position"), std::string::npos) << r.err;
  // The plain `dataset` command still wants its config.
  EXPECT_EQ(RunEvoball({"dataset", "--out", dir / "x"}, dir.path()).exit_code, 2);
}

TEST(CalibrateCli, OdometryFromATrackerLog) {
  TempDir dir;
  const world::WorldParams world;
  const sim::CalibrationTables t =
      sim::RunCalibration(sim::ReferenceModel{}, world, sim::CalibrationProtocol{}, 1);
  Rng rng(9);
  std::vector<sim::OdometryLogRow> log;
  Pose2 pose{0.4, 0.35, 0.0};
  double time = 0.0;
  for (int rep = 0; rep < 10; ++rep)
    for (int c = 0; c < 64; ++c) {
      sim::OdometryLogRow row;
      row.t_s = time;
      row.pose = pose;
      row.left = c / 8;
      row.right = c % 8;
      log.push_back(row);
      const Pose2 m =
          world::SampleMotion(t.odometry, {row.left, row.right}, world.robot.wheel_base_m, rng);
      const double cs = std::cos(pose.theta), sn = std::sin(pose.theta);
      pose = {pose.x + cs * m.x - sn * m.y, pose.y + sn * m.x + cs * m.y,
              WrapAngle(pose.theta + m.theta)};
      time += 0.2;
    }
  log.push_back({time, pose, -1, -1, 0});
  { std::ofstream(dir / "log.csv") << io::FormatOdometryLog(log); }
  RunResult r = RunEvoball(
      {"calibrate", "odometry", "--log", dir / "log.csv", "--out", dir / "odo.txt"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("640 steps used"), std::string::npos) << r.out;
  const world::OdometryTable fitted = io::ReadOdometryTable(dir / "odo.txt");
  int outside = 0;
  for (int l = 0; l < 8; ++l)
    for (int rr = 0; rr < 8; ++rr) {
      const auto& e = fitted.entries[l][rr];
      const auto& k = t.odometry.entries[l][rr];
      outside += std::abs(e.left_mean_m - k.left_mean_m) > 3 * k.left_sd_m / std::sqrt(10.0) + 1e-9;
      outside +=
          std::abs(e.right_mean_m - k.right_mean_m) > 3 * k.right_sd_m / std::sqrt(10.0) + 1e-9;
    }
  EXPECT_LE(outside, 2);
  // A level out of range: exit 2, the line named, nothing written.
  std::string text = Slurp(dir / "log.csv");
  text.replace(text.find(",7,7\n"), 5, ",9,7\n");
  { std::ofstream(dir / "bad.csv") << text; }
  r = RunEvoball({"calibrate", "odometry", "--log", dir / "bad.csv", "--out", dir / "odo2.txt"},
                 dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("left"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "odo2.txt"));
}

TEST(CalibrateCli, BallLogErrorsExitTwoAndWriteNothing) {
  TempDir dir;
  { std::ofstream(dir / "ragged.csv") << "run,t_s,x_m,y_m\na,0,0.1\n"; }
  RunResult r = RunEvoball(
      {"calibrate", "ball", "--log", dir / "ragged.csv", "--out", dir / "b.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ragged.csv:2"), std::string::npos) << r.err;
  std::string still = "run,t_s,x_m,y_m\n";
  for (int i = 0; i < 30; ++i) still += fmt::format("a,{},0.4,0.35\n", 0.01 * i);
  { std::ofstream(dir / "still.csv") << still; }
  r = RunEvoball({"calibrate", "ball", "--log", dir / "still.csv", "--out", dir / "b.yaml"},
                 dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rolling"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "b.yaml"));
}

}  // namespace
}  // namespace evoball::cli
