#include "tasks/reactive_controller.h"

#include <gtest/gtest.h>

namespace evoball::tasks {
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

}  // namespace
}  // namespace evoball::tasks
