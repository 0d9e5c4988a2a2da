// Robustness and determinism of the bullet backend: random controllers from random starts never
// break the physics (a small version of the 10,000-trial run), and the same trial seed gives a
// byte-identical trajectory across runs, after resets, with a rebuilt world and on two threads; a
// golden hash pins it.

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>
#include <vector>

#include "bench/support/bullet_robustness.h"
#include "core/hash.h"
#include "core/rng.h"
#include "sim/bullet/bullet_backend.h"
#include "sim/bullet/factory.h"
#include "test_model.h"

namespace evoball::sim {
namespace {

using bench::RandomNearStart;
using bench::RobustnessOptions;
using bench::RobustnessReport;
using bench::RunRobustness;

// Hash of a whole trial: every substep pose and every observation field, bit for bit.
std::uint64_t TrialHash(world::Backend& b, std::uint64_t seed, int steps,
                        const world::TrialStart* start = nullptr, int forward_steps = 0) {
  const auto model = testing::MakeTestModel();
  Rng rng = Rng::Derive(seed, {77});
  const world::TrialStart random_start = RandomNearStart(model->params, rng);
  b.Reset(start != nullptr ? *start : random_start, seed);
  Fnv1a h;
  auto add_obs = [&](const world::Observation& o) {
    h.Add(static_cast<std::uint64_t>(o.step));
    for (double v : o.ir) h.Add(v);
    h.Add(o.robot.x);
    h.Add(o.robot.y);
    h.Add(o.robot.theta);
    h.Add(o.ball.x());
    h.Add(o.ball.y());
    h.Add(o.ball_velocity.x());
    h.Add(o.ball_velocity.y());
    h.Add(static_cast<std::uint64_t>(o.contacts.robot_wall | o.contacts.robot_ball << 1 |
                                     o.contacts.ball_wall << 2 | o.contacts.ball_in_goal << 3));
    h.Add(static_cast<std::uint64_t>(o.termination));
  };
  add_obs(b.observation());
  world::MotorCommand cmd{7, 6};
  for (int s = 0; s < steps; ++s) {
    if (rng.Bernoulli(0.3)) cmd = {rng.UniformInt(0, 7), rng.UniformInt(0, 7)};
    b.Step(s < forward_steps ? world::MotorCommand{7, 7} : cmd);
    for (const world::Substep& sub : b.substeps()) {
      h.Add(sub.t_s);
      h.Add(sub.robot.x);
      h.Add(sub.robot.y);
      h.Add(sub.robot.theta);
      h.Add(sub.ball.x());
      h.Add(sub.ball.y());
    }
    add_obs(b.observation());
  }
  return h.value();
}

BulletParams PhysicsMode() {
  BulletParams p;
  p.mode = BulletMode::kPhysics;  // trials run to the end, walls included
  return p;
}

constexpr int kSteps = 40;

TEST(BulletDeterminism, SameSeedTwiceGivesTheSameTrajectory) {
  auto model = testing::MakeTestModel();
  auto a = MakeBulletBackend(PhysicsMode(), model);
  auto b = MakeBulletBackend(PhysicsMode(), model);
  EXPECT_EQ(TrialHash(*a, 11, kSteps), TrialHash(*b, 11, kSteps));
  EXPECT_NE(TrialHash(*a, 11, kSteps), TrialHash(*a, 12, kSteps));  // and seeds matter
}

TEST(BulletDeterminism, ResetGivesTheSameTrajectoryInAnyOrder) {
  auto model = testing::MakeTestModel();
  auto b = MakeBulletBackend(PhysicsMode(), model);
  const std::uint64_t first = TrialHash(*b, 21, kSteps);
  TrialHash(*b, 22, kSteps);
  TrialHash(*b, 23, kSteps);
  EXPECT_EQ(TrialHash(*b, 21, kSteps), first);
  // A backend that rebuilds its world on each reset gives the same bits as one that reuses it.
  BulletParams rebuild = PhysicsMode();
  rebuild.rebuild_world_on_reset = true;
  auto c = MakeBulletBackend(rebuild, model);
  TrialHash(*c, 23, kSteps);
  EXPECT_EQ(TrialHash(*c, 21, kSteps), first);
}

TEST(BulletDeterminism, OneAndTwoThreadsGiveTheSameTrajectories) {
  auto model = testing::MakeTestModel();
  constexpr int kTrials = 8;
  std::vector<std::uint64_t> serial(kTrials), parallel(kTrials);
  {
    auto b = MakeBulletBackend(PhysicsMode(), model);
    for (int i = 0; i < kTrials; ++i) serial[i] = TrialHash(*b, 100 + i, kSteps);
  }
  // Two backends on two threads, each taking the trials in a different order.
  auto worker = [&](int parity, bool reverse) {
    auto b = MakeBulletBackend(PhysicsMode(), model);
    for (int k = 0; k < kTrials; ++k) {
      const int i = reverse ? kTrials - 1 - k : k;
      if (i % 2 == parity) parallel[i] = TrialHash(*b, 100 + i, kSteps);
    }
  };
  std::thread t0(worker, 0, true), t1(worker, 1, false);
  t0.join();
  t1.join();
  EXPECT_EQ(serial, parallel);
}

TEST(BulletDeterminism, GoldenHash) {
  // Pins the whole pipeline (test tables, servo, contacts, rolling resistance, IR noise) on this
  // platform: a change here means every bullet result changes; update it deliberately.
  auto model = testing::MakeTestModel();
  auto b = MakeBulletBackend(PhysicsMode(), model);
  Fnv1a h;
  for (int i = 0; i < 4; ++i) h.Add(TrialHash(*b, 1000 + i, kSteps));
  world::TrialStart corner;  // the robot pins the ball in a corner, then drives at random
  corner.robot = {0.62, 0.52, DegToRad(45.0)};
  corner.ball = {0.70, 0.60};
  h.Add(TrialHash(*b, 1004, kSteps, &corner, 25));
  EXPECT_EQ(h.value(), 0x1fc077cba166d182ULL) << std::hex << h.value();
}

TEST(BulletRobustness, RandomControllersNeverBreakThePhysics) {
  RobustnessOptions o;
  o.trials = 200;
  o.steps = 50;
  o.seed = 5;
  o.threads = 2;
  o.kick_fraction = 0.75;  // more ball-wall impacts than the default mix
  const RobustnessReport r = RunRobustness(BulletParams{}, testing::MakeTestModel(), o);
  EXPECT_EQ(r.trials, 200);
  EXPECT_EQ(r.numeric_errors, 0);
  EXPECT_EQ(r.outside_pitch, 0);
  EXPECT_EQ(r.below_floor, 0);
  EXPECT_EQ(r.too_deep, 0);
  EXPECT_LT(r.max_penetration_m, 0.001);
  EXPECT_GT(r.min_ball_z_m, 0.0325 - 0.001);
  EXPECT_TRUE(r.ok());
  // The run exercised what it should: walls, pushes, both modes.
  EXPECT_GT(r.robot_wall_ends, 10);
  EXPECT_GT(r.robot_ball_contacts, 10);
  EXPECT_GE(r.ball_wall_contacts, 5);
  // And it is itself deterministic, whatever the thread count.
  o.threads = 1;
  EXPECT_EQ(RunRobustness(BulletParams{}, testing::MakeTestModel(), o).hash, r.hash);
}

TEST(BulletRobustness, NumericErrorsEndTheTrialAndAreRecorded) {
  BulletBackend b(BulletParams{}, testing::MakeTestModel());
  world::TrialStart ts;
  ts.robot = {0.2, 0.2, 0.0};
  ts.ball = {0.5, 0.35};
  b.Reset(ts, 1);
  b.SetBallVelocity({std::nan(""), 0.0}, false);
  b.Step({3, 3});
  EXPECT_EQ(b.observation().termination, world::Termination::kNumericError);
  EXPECT_EQ(b.stats().fault, NumericFault::kNotFinite);
  EXPECT_TRUE(std::isfinite(b.observation().ball.x()));  // the last good state is kept
  // A ball shot through the wall at 200 m/s leaves the pitch: an error, not a crash.
  b.Reset(ts, 1);
  b.SetBallVelocity({200.0, 0.0}, false);
  b.Step({3, 3});
  EXPECT_EQ(b.observation().termination, world::Termination::kNumericError);
  EXPECT_EQ(b.stats().fault, NumericFault::kOutsidePitch);
  // Reset recovers.
  b.Reset(ts, 1);
  b.Step({3, 3});
  EXPECT_EQ(b.observation().termination, world::Termination::kNone);
}

}  // namespace
}  // namespace evoball::sim
