#include "bench/support/plain_scene.h"

#include <gtest/gtest.h>

#include "bench/support/synthetic_model.h"
#include "sim/bullet/factory.h"

namespace evoball::bench {
namespace {

TEST(ReactiveControllerTest, AheadWhenClearAwayFromTheBrighterSide) {
  ReactiveController controller;
  world::Observation o;
  o.ir.fill(0.0);
  EXPECT_EQ(controller.Act(o).left, 7);
  EXPECT_EQ(controller.Act(o).right, 7);
  o.ir[1] = 0.5;  // left side reads more: turn right (left wheel faster)
  EXPECT_EQ(controller.Act(o).left, 7);
  EXPECT_EQ(controller.Act(o).right, 2);
  o.ir[4] = 0.9;  // now the right side reads more: turn left
  EXPECT_EQ(controller.Act(o).left, 2);
  EXPECT_EQ(controller.Act(o).right, 7);
}

TEST(ReactiveControllerTest, TheControllerAndTheSceneGiveTheSameCommand) {
  world::Observation o;
  o.ir.fill(0.0);
  o.ir[3] = 0.3;
  ReactiveController controller;
  EXPECT_EQ(controller.Act(o).left, ReactiveCommand(o).left);
  EXPECT_EQ(controller.Act(o).right, ReactiveCommand(o).right);
  EXPECT_EQ(ReactiveCommand(o).left, 2);
}

TEST(PlainSceneTest, RunSceneIsDeterministicInTheSeed) {
  auto backend = sim::MakeBulletBackend(sim::BulletParams{}, MakeSyntheticModel());
  const double a = RunScene(*backend, 500, 3);
  EXPECT_EQ(RunScene(*backend, 500, 3), a);
  EXPECT_GT(a, 0.0);
}

}  // namespace
}  // namespace evoball::bench
