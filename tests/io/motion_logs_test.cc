#include "io/motion_logs.h"

#include <gtest/gtest.h>

#include <fstream>

#include "config/bullet_config.h"
#include "config/config_reader.h"
#include "core/error.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

InputError ErrorOf(const std::string& path, const std::string& text, bool ball) {
  Write(path, text);
  try {
    if (ball)
      ReadBallLog(path);
    else
      ReadOdometryLog(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("");
}

TEST(MotionLogs, OdometryLogRoundTripsAndNamesBadLines) {
  TestDir dir;
  std::vector<sim::OdometryLogRow> rows(3);
  rows[0] = {0.0, {0.4, 0.35, 1.2}, 7, 0, 0};
  rows[1] = {0.2, {0.41, 0.351, 1.25}, 3, 6, 0};
  rows[2] = {0.4, {0.42, 0.36, 1.3}, -1, -1, 0};
  Write(dir / "log.csv", "# a comment\n" + FormatOdometryLog(rows));
  const auto back = ReadOdometryLog(dir / "log.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].left, 3);
  EXPECT_EQ(back[1].right, 6);
  EXPECT_EQ(back[2].left, -1);
  EXPECT_DOUBLE_EQ(back[1].pose.theta, 1.25);
  EXPECT_EQ(back[1].line, 4);  // after the comment and the header
  // Columns in another order are fine.
  Write(dir / "swap.csv", "left,right,t_s,x_m,y_m,theta_rad\n1,2,0,0.1,0.2,0.3\n");
  EXPECT_EQ(ReadOdometryLog(dir / "swap.csv")[0].right, 2);
  const std::string f = dir / "bad.csv";
  const std::string head = "t_s,x_m,y_m,theta_rad,left,right\n";
  InputError e = ErrorOf(f, head + "0,0.1,0.2,0.3,8,1\n", false);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "left");
  e = ErrorOf(f, head + "0,0.1,0.2,0.3,1,1\n0,0.1,0.2,0.3,1,1\n", false);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "t_s");
  e = ErrorOf(f, head + "0,0.1,0.2,1,1\n", false);
  EXPECT_NE(e.message().find("ragged"), std::string::npos);
  e = ErrorOf(f, head + "0,0.1,0.2,0.3,-,1\n", false);
  EXPECT_EQ(e.key(), "right");
  e = ErrorOf(f, "t_s,x_m,y_m,theta,left,right\n", false);
  EXPECT_EQ(e.key(), "theta");
  e = ErrorOf(f, head + "0,0.1,nan,0.3,1,1\n", false);
  EXPECT_EQ(e.key(), "y_m");
}

TEST(MotionLogs, BallLogRunsMustBeContiguous) {
  TestDir dir;
  const std::string f = dir / "roll.csv";
  Write(f, "run,t_s,x_m,y_m\na,0,0.1,0.2\na,0.01,0.11,0.2\nb,0,0.5,0.5\n");
  const auto rows = ReadBallLog(f);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].run, 1);
  EXPECT_EQ(rows[2].run_name, "b");
  InputError e = ErrorOf(f, "run,t_s,x_m,y_m\na,0,0.1,0.2\nb,0,0.5,0.5\na,0.02,0.1,0.2\n", true);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "run");
  e = ErrorOf(f, "run,t_s,x_m,y_m\na,0.1,0.1,0.2\na,0.05,0.1,0.2\n", true);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "t_s");
}

TEST(MotionLogs, BallFitYamlIsABulletSectionTheBackendReads) {
  sim::BallFit fit;
  fit.runs = 3;
  fit.rolling_resistance = {0.021, 0.020, 0.022, 6};
  fit.restitution = {0.74, 0.72, 0.76, 8};
  fit.floor_friction = {0.49, 0.47, 0.51, 6};
  const std::string yaml = FormatBallFitYaml(fit, 0.6, "fitted by a test", "roll.csv");
  config::ConfigReader root = config::ConfigReader::FromString(yaml, "ball.yaml");
  config::ConfigReader section = root.Child("bullet", true);
  const sim::BulletParams p = config::ReadBulletParams(section);
  EXPECT_DOUBLE_EQ(p.ball_rolling_resistance, 0.021);
  EXPECT_DOUBLE_EQ(p.ball_wall_restitution, 0.74);
  EXPECT_DOUBLE_EQ(p.ball_floor_friction, 0.49);
  EXPECT_DOUBLE_EQ(p.ball_inertia_factor, 0.6);
  EXPECT_NE(yaml.find("# fitted by a test"), std::string::npos);
  // Without bounces or sliding starts those keys keep the backend's defaults.
  fit.restitution = {};
  fit.floor_friction = {};
  config::ConfigReader root2 =
      config::ConfigReader::FromString(FormatBallFitYaml(fit, 0.6, "p", "r"), "b.yaml");
  config::ConfigReader section2 = root2.Child("bullet", true);
  EXPECT_DOUBLE_EQ(config::ReadBulletParams(section2).ball_wall_restitution,
                   sim::BulletParams{}.ball_wall_restitution);
  fit.restitution = {1.3, 1.2, 1.4, 3};
  EXPECT_THROW(FormatBallFitYaml(fit, 0.6, "p", "r"), InputError);
}

}  // namespace
}  // namespace evoball::io
