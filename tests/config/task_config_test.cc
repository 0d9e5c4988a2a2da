#include "config/task_config.h"

#include <gtest/gtest.h>

#include "app/backend_setup.h"
#include "config/run_config.h"
#include "core/error.h"
#include "io/files.h"
#include "io/primitive_file.h"

namespace evoball::config {
namespace {

world::WorldParams W() { return world::WorldParams{}; }

TEST(TaskConfigTest, ReadsTrialsWithStartsRepeatsAndCombination) {
  ConfigReader r = ConfigReader::FromString(
      "trials:\n"
      "  steps: 150\n"
      "  repeats: 3\n"
      "  combination: median\n"
      "  ball_m: [0.5, 0.3]\n"
      "  starts:\n"
      "    - {x_m: 0.1, y_m: 0.2, heading_deg: 90}\n"
      "    - {x_m: 0.3, y_m: 0.3, heading_deg: 0, ball_distance_m: 0.063}\n"
      "    - {x_m: 0.3, y_m: 0.3, ball_x_m: 0.6, ball_y_m: 0.6}\n",
      "t.yaml");
  ConfigReader t = r.Child("trials");
  int steps = 200;
  const tasks::TrialSpec s = ReadTrialSpec(t, W(), &steps);
  EXPECT_EQ(steps, 150);
  EXPECT_EQ(s.repeats, 3);
  EXPECT_EQ(s.combination, tasks::Combination::kMedian);
  ASSERT_EQ(s.starts.size(), 3u);
  EXPECT_NEAR(s.starts[0].robot.theta, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.starts[0].ball.x(), 0.5);
  EXPECT_NEAR(s.starts[1].ball.x(), 0.363, 1e-12);
  EXPECT_NEAR(s.starts[1].ball.y(), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.starts[2].ball.y(), 0.6);
  EXPECT_EQ(s.NumTrials(), 9);
}

void ExpectErrorAt(const std::string& yaml, int line, const std::string& key) {
  ConfigReader r = ConfigReader::FromString(yaml, "bad.yaml");
  try {
    ConfigReader t = r.Child("trials");
    int steps = 200;
    ReadTrialSpec(t, W(), &steps);
    FAIL() << "no error for\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
  }
}

TEST(TaskConfigTest, StartOutsideThePitchNamesFileLineAndKey) {
  ExpectErrorAt("trials:\n  starts:\n    - {x_m: 0.1, y_m: 0.2}\n    - {x_m: 0.9, y_m: 0.2}\n", 4,
                "x_m");
  ExpectErrorAt("trials:\n  starts:\n    - {x_m: 0.1, y_m: 0.69}\n", 3, "y_m");
  ExpectErrorAt("trials:\n  starts:\n    - {x_m: 0.1, y_m: 0.2, ball_x_m: 0.9, ball_y_m: 0.2}\n", 3,
                "ball_x_m");
  ExpectErrorAt("trials:\n  starts:\n    - {x_m: 0.1, y_m: 0.2, ball_distance_m: 0.03}\n", 3,
                "ball_distance_m");
  ExpectErrorAt("trials:\n  starts:\n    - {x_m: 0.1, y_m: 0.2, headng_deg: 3}\n", 3, "headng_deg");
  ExpectErrorAt("trials:\n  combination: max\n  starts:\n    - {x_m: 0.1, y_m: 0.2}\n", 2,
                "combination");
  // a missing key is reported at the first line of its section.
  ExpectErrorAt("trials:\n  steps: 200\n", 2, "starts");
}

TEST(TaskConfigTest, SubsetStartsIsReadAndRefusedAboveTheStartCount) {
  const std::string starts = "  starts:\n    - {x_m: 0.1, y_m: 0.2}\n    - {x_m: 0.3, y_m: 0.2}\n";
  ConfigReader r = ConfigReader::FromString("trials:\n  subset_starts: 2\n" + starts, "t.yaml");
  ConfigReader t = r.Child("trials");
  int steps = 200;
  EXPECT_EQ(ReadTrialSpec(t, W(), &steps).subset_starts, 2);
  ConfigReader d = ConfigReader::FromString("trials:\n" + starts, "t.yaml");
  ConfigReader dt = d.Child("trials");
  EXPECT_EQ(ReadTrialSpec(dt, W(), &steps).subset_starts, 0);
  ExpectErrorAt("trials:\n  subset_starts: 3\n" + starts, 2, "subset_starts");
  ExpectErrorAt("trials:\n  subset_starts: -1\n" + starts, 2, "subset_starts");
  ConfigReader bad = ConfigReader::FromString("trials:\n  subset_starts: 3\n" + starts, "b.yaml");
  try {
    ConfigReader bt = bad.Child("trials");
    ReadTrialSpec(bt, W(), &steps);
    FAIL() << "subset_starts above the start count accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trials.subset_starts"), std::string::npos) << e.what();
  }
}

TEST(TaskConfigTest, FitnessSectionOverDefaults) {
  ConfigReader r = ConfigReader::FromString("fitness:\n  tau_m: 0.05\n  sectors: 12\n", "f.yaml");
  ConfigReader f = r.Child("fitness");
  tasks::FitnessParams d;
  d.task = tasks::Task::kSpiralling;
  const tasks::FitnessParams p = ReadFitnessParams(f, d);
  EXPECT_EQ(p.task, tasks::Task::kSpiralling);
  EXPECT_DOUBLE_EQ(p.tau_m, 0.05);
  EXPECT_EQ(p.sectors, 12);
  EXPECT_DOUBLE_EQ(p.alpha, 0.6);
  ConfigReader bad = ConfigReader::FromString("fitness:\n  sectors: 0\n", "f.yaml");
  ConfigReader b = bad.Child("fitness");
  EXPECT_THROW(ReadFitnessParams(b, d), InputError);
}

TEST(TaskConfigTest, ShippedConfigsParse) {
  const std::string dir = EVOBALL_SOURCE_DIR;
  if (!io::FileExists(dir + "/data/ir_wall.txt")) GTEST_SKIP() << "data/ tables not present";
  for (const char* name : {"ball_homing", "ball_pushing", "ball_spiralling",
                           "push_to_goal_monolithic", "push_to_goal_hierarchical"}) {
    const std::string path = dir + "/configs/" + name + ".yaml";
    if (!io::FileExists(path)) continue;
    ConfigReader root = ConfigReader::FromFile(path);
    auto exp = app::MakeRobotExperimentWith(root, "");
    ReadRunConfig(root);
    EXPECT_NO_THROW(root.Finish());
    EXPECT_EQ(exp->name(), name);
    EXPECT_GE(exp->config().task.trials.NumTrials(), 6);
  }
}

TEST(TaskConfigTest, PrimitiveFileOfTheWrongModuleNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/wrong_module.txt";
  io::WriteFileAtomic(path,
                      "evoball_primitive 1\nmodule homing\ntrees 6\n"
                      "terminals ball ir0 ir1 ir2 ir3 ir4 ir5 ir6 ir7\n"
                      "(ROOT (GE ball 0.5) (GE ball 0.5) (GE ball 0.5) (GE ball 0.5) (GE ball 0.5) "
                      "(GE ball 0.5))\n");
  EXPECT_NO_THROW(io::LoadPrimitiveFile(path, tasks::Module::kHoming));
  try {
    io::LoadPrimitiveFile(path, tasks::Module::kPushing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace evoball::config
