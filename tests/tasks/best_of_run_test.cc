// RobotExperiment::SelectBestOfRun: the best-of-run chosen by re-evaluating final candidates.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/backend_setup.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "gp/evolution.h"
#include "tasks/robot_experiment.h"

namespace evoball::tasks {
namespace {

std::unique_ptr<RobotExperiment> SmallHoming(int candidates) {
  config::ConfigReader root =
      config::ConfigReader::FromFile(std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml");
  root.ApplyOverride("gp.generations=6");
  root.ApplyOverride("trials.select_candidates=" + std::to_string(candidates));
  root.ApplyOverride("trials.select_repeats=4");
  auto exp = app::MakeRobotExperimentWith(root, "lut");
  config::ReadRunConfig(root);
  root.Finish();
  return exp;
}

bool InRun(const gp::Individual& x, const gp::Evolution& evo) {
  if (x.SameTrees(evo.Best())) return true;
  for (const gp::Individual& m : evo.Population(0))
    if (x.SameTrees(m)) return true;
  return false;
}

TEST(BestOfRunTest, ReevaluatesCandidatesAndKeepsTheFittest) {
  auto off = SmallHoming(0);
  gp::Evolution evo(off->gp_params(), off->primitives(), off->MakeFitness(1), nullptr, 5);
  evo.Initialise();
  while (!evo.Done()) evo.RunGeneration();
  // off: the plain best
  const gp::Individual plain = off->SelectBestOfRun(evo, 5);
  EXPECT_TRUE(plain.SameTrees(evo.Best()));
  EXPECT_EQ(plain.fitness, evo.Best().fitness);
  // one candidate: the best, its fitness now the re-evaluation's (8 starts x 4 repeats)
  auto one = SmallHoming(1);
  const gp::Individual best_only = one->SelectBestOfRun(evo, 5);
  EXPECT_TRUE(best_only.SameTrees(evo.Best()));
  EXPECT_GE(best_only.fitness, 0.0);
  EXPECT_LE(best_only.fitness, 200.0);
  // eight candidates: a member of the run, at least as fit on re-evaluation as the best, and
  // reproducible
  auto eight = SmallHoming(8);
  const gp::Individual chosen = eight->SelectBestOfRun(evo, 5);
  EXPECT_TRUE(InRun(chosen, evo));
  EXPECT_GE(chosen.fitness, best_only.fitness);
  const gp::Individual again = eight->SelectBestOfRun(evo, 5);
  EXPECT_TRUE(again.SameTrees(chosen));
  EXPECT_EQ(again.fitness, chosen.fitness);
}

}  // namespace
}  // namespace evoball::tasks
