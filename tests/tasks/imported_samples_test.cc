// Ball homing evolves on the real measured Khepera IR samples
// (../shared/data/khepera-ir/, imported with the `evoball lut import-nolfi` code path).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/backend_setup.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "gp/evolution.h"
#include "io/files.h"
#include "io/tables.h"
#include "tasks/robot_experiment.h"
#include "tasks/trial.h"

namespace evoball::tasks {
namespace {

std::string SharedDir() { return std::string(EVOBALL_SOURCE_DIR) + "/../shared/data/khepera-ir"; }

TEST(ImportedSamplesTest, HomingEvolvesOnTheMeasuredSamples) {
  if (!std::filesystem::exists(SharedDir()))
    GTEST_SKIP() << "../shared/data/khepera-ir is absent; cannot evolve on the measured samples";
  // import the wall and the cylinder (radius about 25 mm, standing in for the ball) as
  // `evoball lut import-nolfi` does, into temporary table files
  const std::string dir = testing::TempDir() + "evoball_imported_samples";
  std::filesystem::create_directories(dir);
  const std::string wall = dir + "/ir_wall.txt", ball = dir + "/ir_ball.txt";
  for (const auto& [sample, object, out] : {std::tuple{"khepera-wall.sample", "wall", wall},
                                            std::tuple{"khepera-cylinder.sample", "ball", ball}}) {
    const std::string path = SharedDir() + "/" + sample;
    const world::IrObjectTable t = io::ParseNolfiSample(io::ReadFile(path), path);
    ASSERT_EQ(t.num_distances, 20) << sample;
    io::WriteFileAtomic(out, io::FormatIrObjectTable(t, object, path));
  }
  // the shipped homing config on those tables, at a small GP size
  config::ConfigReader root =
      config::ConfigReader::FromFile(std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml");
  root.ApplyOverride("tables.ir_wall=" + wall);
  root.ApplyOverride("tables.ir_ball=" + ball);
  root.ApplyOverride("gp.generations=25");
  auto exp = app::MakeRobotExperimentWith(root, "lut");
  config::ReadRunConfig(root);
  root.Finish();
  gp::Evolution evo(exp->gp_params(), exp->primitives(), exp->MakeFitness(1), nullptr, 3);
  evo.Initialise();
  const double initial_best = evo.Stats().front().best;
  while (!evo.Done()) evo.RunGeneration();
  // evolution improved, and the best reaches the ball from every start
  std::vector<TrialOutcome> outcomes;
  exp->EvaluateRecorded(evo.Best(), 3, nullptr, &outcomes);
  const Verdicts v = Judge(Task::kHoming, outcomes);
  EXPECT_GT(evo.Best().fitness, initial_best);
  EXPECT_GT(evo.Best().fitness, 120.0);
  ASSERT_EQ(v.trials, 24);
  std::vector<int> reached(8, 0);
  for (int t = 0; t < v.trials; ++t) reached[t / 3] += outcomes[t].reached_ball;
  for (int s = 0; s < 8; ++s) EXPECT_GE(reached[s], 1) << "start " << s;
  EXPECT_GE(v.reached_ball, 20) << DescribeVerdicts(Task::kHoming, v, 200);
}

}  // namespace
}  // namespace evoball::tasks
