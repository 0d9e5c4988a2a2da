// `evoball sensor blur-response` end to end: a small run writes the documented CSV, one row per
// light level and turn rate, with misses rising with the turn rate; bad flags are errors (exit
// status 2) before anything is written.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_runner.h"

namespace evoball::cli {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) fields.push_back(f);
  return fields;
}

class BlurResponseCommandTest : public ::testing::Test {
 protected:
  RunResult Run(std::vector<std::string> extra) {
    std::vector<std::string> args{"sensor",
                                  "blur-response",
                                  "goal_detector",
                                  "--dataset-config",
                                  "configs/datasets/default.yaml",
                                  "--set",
                                  "camera.renderer=raycast",
                                  "--out",
                                  out_};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunEvoball(args, captures_.path());
  }
  TempDir dir_, captures_;
  std::string out_ = dir_ / "response.csv";
};

TEST_F(BlurResponseCommandTest, WritesOneRowPerLightAndTurnRate) {
  const RunResult r =
      Run({"--frames", "300", "--spin-dps", "0,360", "--light", "1,0.5", "--bootstrap", "200"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(Slurp(out_));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = Split(line);
  ASSERT_EQ(header.size(), 20u) << line;
  EXPECT_EQ(header[0], "light_level");
  EXPECT_EQ(header[1], "spin_dps");
  EXPECT_EQ(header[6], "miss_rate");
  EXPECT_EQ(header[9], "miss_cluster_lo");
  EXPECT_EQ(header[14], "false_alarm_rate");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(Split(line));
  ASSERT_EQ(rows.size(), 4u);  // light-major: (1, 0), (1, 360), (0.5, 0), (0.5, 360)
  EXPECT_EQ(rows[0][0], "1");
  EXPECT_EQ(rows[1][1], "360");
  EXPECT_EQ(rows[2][0], "0.5");
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 20u);
    EXPECT_GT(std::stoi(row[4]), 50) << "frames with the goal in view";
    EXPECT_LE(std::stod(row[9]), std::stod(row[6]));
    EXPECT_GE(std::stod(row[10]), std::stod(row[6]));
  }
  // the shipped goal detector misses more turning at 360 degrees/s, and more in half the light
  EXPECT_GT(std::stod(rows[1][6]), std::stod(rows[0][6]) + 0.2);
  EXPECT_GT(std::stod(rows[3][6]), std::stod(rows[1][6]));
  EXPECT_NEAR(std::stod(rows[2][2]) / std::stod(rows[0][2]), 2.0, 0.2) << "integration time";
  EXPECT_NE(r.out.find("wrote " + out_), std::string::npos) << r.out;
}

TEST_F(BlurResponseCommandTest, BadFlagsAreErrorsBeforeAnythingIsWritten) {
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--spin-dps", "-10"},
                                              {"--light", "0"},
                                              {"--frames", "-1"},
                                              {"--bootstrap", "10"},
                                              {"--split", "nonesuch"}}) {
    const RunResult r = Run(bad);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1] << ": " << r.err;
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out_)) << bad[0];
  }
  // a position sensor is not a detector
  std::vector<std::string> args{"sensor",
                                "blur-response",
                                "ball_position",
                                "--dataset-config",
                                "configs/datasets/default.yaml",
                                "--out",
                                out_};
  const RunResult r = RunEvoball(args, captures_.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a detector"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evoball::cli
