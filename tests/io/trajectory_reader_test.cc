#include "io/trajectory_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "io/trajectory.h"

namespace evoball::io {
namespace {

std::vector<tasks::TrialRecord> Records() {
  std::vector<tasks::TrialRecord> records(2);
  for (int t = 0; t < 2; ++t) {
    tasks::TrialRecord& r = records[t];
    r.trial = t;
    r.start = t;
    r.repeat = 1 - t;
    for (int s = 0; s <= 4 + t; ++s) {
      tasks::TrajectoryPoint p;
      p.step = s;
      p.robot = {0.1 + 0.01 * s, 0.2 + 0.001 * t, 0.5 - 0.1 * s};
      p.ball = {0.4, 0.35 + 0.002 * s};
      p.ir[2] = 0.25 * s;
      p.ir[7] = 0.125;
      p.sensors.ball_detector = s % 2;
      p.sensors.goal_detector = 1 - s % 2;
      p.sensors.ball_position = 0.125 * s;
      p.command = {7, s % 8};
      p.contacts.robot_ball = s == 3;
      p.contacts.ball_in_goal = s == 4;
      p.primitive = t;
      p.fitness = 2.5 * s;
      r.points.push_back(p);
    }
  }
  return records;
}

TrajectoryMeta Meta() {
  TrajectoryMeta m;
  m.task = "ball_homing";
  m.backend = "bullet";
  m.controller = "runs/a b/best.sexpr";  // a space in the controller path
  m.seed = 18446744073709551615ULL;
  m.steps = 200;
  m.fitness = 151.25;
  return m;
}

void ExpectSame(const std::vector<tasks::TrialRecord>& want, const TrajectoryFile& got) {
  ASSERT_EQ(got.trials.size(), want.size());
  for (std::size_t t = 0; t < want.size(); ++t) {
    EXPECT_EQ(got.trials[t].trial, want[t].trial);
    EXPECT_EQ(got.trials[t].start, want[t].start);
    EXPECT_EQ(got.trials[t].repeat, want[t].repeat);
    ASSERT_EQ(got.trials[t].points.size(), want[t].points.size());
    for (std::size_t i = 0; i < want[t].points.size(); ++i) {
      const auto& a = want[t].points[i];
      const auto& b = got.trials[t].points[i];
      EXPECT_EQ(b.step, a.step);
      EXPECT_NEAR(b.robot.x, a.robot.x, 1e-6);
      EXPECT_NEAR(b.robot.y, a.robot.y, 1e-6);
      EXPECT_NEAR(b.robot.theta, a.robot.theta, 1e-6);
      EXPECT_NEAR(b.ball.x(), a.ball.x(), 1e-6);
      EXPECT_NEAR(b.ball.y(), a.ball.y(), 1e-6);
      for (int k = 0; k < world::kNumIr; ++k) EXPECT_NEAR(b.ir[k], a.ir[k], 1e-5);
      EXPECT_EQ(b.sensors.ball_detector, a.sensors.ball_detector);
      EXPECT_EQ(b.sensors.goal_detector, a.sensors.goal_detector);
      EXPECT_NEAR(b.sensors.ball_position, a.sensors.ball_position, 1e-5);
      EXPECT_EQ(b.command.left, a.command.left);
      EXPECT_EQ(b.command.right, a.command.right);
      EXPECT_EQ(b.contacts.robot_ball, a.contacts.robot_ball);
      EXPECT_EQ(b.contacts.ball_in_goal, a.contacts.ball_in_goal);
      EXPECT_EQ(b.primitive, a.primitive);
      EXPECT_NEAR(b.fitness, a.fitness, 1e-6);
    }
  }
}

TEST(TrajectoryReaderTest, CsvRoundTrip) {
  const auto records = Records();
  const TrajectoryFile f = ParseTrajectory(FormatTrajectoryCsv(records, Meta()), "t.csv");
  EXPECT_EQ(f.name, "t.csv");
  EXPECT_EQ(f.meta.task, "ball_homing");
  EXPECT_EQ(f.meta.backend, "bullet");
  EXPECT_EQ(f.meta.controller, "runs/a b/best.sexpr");
  EXPECT_EQ(f.meta.seed, 18446744073709551615ULL);
  EXPECT_EQ(f.meta.steps, 200);
  EXPECT_DOUBLE_EQ(f.meta.fitness, 151.25);
  ExpectSame(records, f);
}

TEST(TrajectoryReaderTest, JsonRoundTrip) {
  const auto records = Records();
  const TrajectoryFile f =
      ParseTrajectory(FormatTrajectoryJson(records, tasks::Task::kHoming, Meta(), true), "t.json");
  EXPECT_EQ(f.meta.backend, "bullet");
  EXPECT_EQ(f.meta.seed, 18446744073709551615ULL);
  ExpectSame(records, f);
}

// The line with its field k (0-based, comma-separated) replaced.
std::string ReplaceField(const std::string& line, int k, const std::string& value) {
  std::size_t a = 0;
  for (int i = 0; i < k; ++i) a = line.find(',', a) + 1;
  const std::size_t b = line.find(',', a);
  return line.substr(0, a) + value + (b == std::string::npos ? "" : line.substr(b));
}

InputError Error(const std::string& text, const std::string& name = "bad.csv") {
  try {
    ParseTrajectory(text, name);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << text.substr(0, 80);
  return InputError("");
}

TEST(TrajectoryReaderTest, RejectsAnotherVersionWithFileAndLine) {
  std::string csv = FormatTrajectoryCsv(Records(), Meta());
  csv.replace(0, csv.find('\n'), "# evoball_trajectory_csv 0");
  const InputError e = Error(csv, "old.csv");
  EXPECT_EQ(e.file(), "old.csv");
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("version"), std::string::npos) << e.message();

  std::string json = FormatTrajectoryJson(Records(), tasks::Task::kHoming, Meta(), true);
  const std::size_t v = json.find("\"version\": 1");
  ASSERT_NE(v, std::string::npos);
  json.replace(v, 12, "\"version\": 2");
  const InputError j = Error(json, "old.json");
  EXPECT_EQ(j.file(), "old.json");
  EXPECT_EQ(j.key(), "version");
  EXPECT_GT(j.line(), 1);
  EXPECT_NE(j.message().find("version 2"), std::string::npos) << j.message();
}

TEST(TrajectoryReaderTest, RejectsOtherFilesAndBadRows) {
  // A trials summary is not a trajectory.
  EXPECT_EQ(Error(FormatTrialSummaryCsv(Records(), tasks::Task::kHoming, Meta())).line(), 1);
  EXPECT_NE(Error(FormatTrajectoryJson(Records(), tasks::Task::kHoming, Meta(), false))
                .message()
                .find("no points"),
            std::string::npos);
  const std::string csv = FormatTrajectoryCsv(Records(), Meta());
  // A bad number on line 5 (the second data row), column robot_y_m.
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    lines.push_back(csv.substr(start, end - start));
    start = end + 1;
  }
  auto join = [&](const std::vector<std::string>& ls) {
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  };
  {
    auto ls = lines;
    ls[4] = ReplaceField(ls[4], 5, "nan");
    const InputError e = Error(join(ls));
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "robot_y_m");
  }
  {
    auto ls = lines;
    ls[5] += ",1";  // one field too many
    EXPECT_EQ(Error(join(ls)).line(), 6);
  }
  {
    auto ls = lines;
    ls.erase(ls.begin() + 5);  // step 2 missing: step 1 followed by 3
    const InputError e = Error(join(ls));
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.key(), "step");
  }
  {
    auto ls = lines;
    ls[2].replace(ls[2].find("robot_theta_rad"), 15, "robot_phi");
    const InputError e = Error(join(ls));
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "robot_theta_rad");
  }
  {
    auto ls = lines;
    ls.resize(3);  // header only
    EXPECT_NE(Error(join(ls)).message().find("no steps"), std::string::npos);
  }
  {
    auto ls = lines;
    ls[1] = "# task ball_homing";
    EXPECT_EQ(Error(join(ls)).line(), 2);
  }
  EXPECT_EQ(Error("{\"format\": \"evoball_trajectory_json\", \n \"version\": ").line(), 2);
}

}  // namespace
}  // namespace evoball::io
