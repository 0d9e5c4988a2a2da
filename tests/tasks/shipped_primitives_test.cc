// The evolved primitives shipped in configs/primitives/ still do their task in the lut backend
// on fresh trials (seed 99, not the seeds they were evolved with): a model change that breaks
// them shows here, before the hierarchical experiment's results move.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "app/backend_setup.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "io/primitive_file.h"
#include "tasks/robot_experiment.h"
#include "tasks/trial.h"

namespace evoball::tasks {
namespace {

struct Evaluated {
  Verdicts verdicts;
  int steps = 0;
  int contact_steps = 0;  // steps in which the robot touched the ball
};

Evaluated EvaluateShipped(const std::string& config, const std::string& primitive, int repeats) {
  const std::string root_dir = std::string(EVOBALL_SOURCE_DIR) + "/configs/";
  config::ConfigReader root = config::ConfigReader::FromFile(root_dir + config);
  root.ApplyOverride("trials.repeats=" + std::to_string(repeats));
  auto exp = app::MakeRobotExperimentWith(root, "lut");
  config::ReadRunConfig(root);
  root.Finish();
  const Primitive prim = io::LoadPrimitiveFile(root_dir + primitive, std::nullopt, kMotorTrees);
  std::vector<TrialRecord> records;
  std::vector<TrialOutcome> outcomes;
  exp->EvaluateRecorded(*prim.individual, 99, &records, &outcomes);
  Evaluated e;
  e.verdicts = Judge(exp->config().task.fitness.task, outcomes);
  for (const TrialRecord& r : records) {
    e.steps += static_cast<int>(r.points.size());
    for (const TrajectoryPoint& p : r.points) e.contact_steps += p.contacts.robot_ball;
  }
  return e;
}

TEST(ShippedPrimitivesTest, SpirallingVisitsAllSectorsWithoutPushingTheBall) {
  const Evaluated e =
      EvaluateShipped("ball_spiralling.yaml", "primitives/spiralling_s6.txt", /*repeats=*/10);
  ASSERT_EQ(e.verdicts.trials, 60);
  // measured 54 of 60 when shipped (docs/experiments.md)
  EXPECT_GE(e.verdicts.all_sectors, 45);
  EXPECT_EQ(e.verdicts.robot_hit_wall, 0);
  ASSERT_GT(e.steps, 0);
  // it circles the ball rather than rubbing it round: touches in under 1 % of the steps
  EXPECT_LT(e.contact_steps * 100, e.steps);
}

TEST(ShippedPrimitivesTest, PushingPushesTheBallForwardsIntoAWall) {
  const Evaluated e = EvaluateShipped("ball_pushing.yaml", "primitives/pushing_s4.txt", 3);
  ASSERT_EQ(e.verdicts.trials, 18);
  EXPECT_EQ(e.verdicts.pushed_into_wall, 18);
}

}  // namespace
}  // namespace evoball::tasks
