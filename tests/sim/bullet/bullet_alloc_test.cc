// Step allocates nothing once the backend is warm: neither operator new nor Bullet's aligned
// allocator is called while a trial with pushes and wall impacts runs (Reset may allocate).

#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/rng.h"
#include "sim/bullet/bullet_backend.h"
#include "test_model.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};
std::atomic<long> g_bullet_allocs{0};

void* CountingBulletAlloc(std::size_t size) {
  if (g_counting) ++g_bullet_allocs;
  return std::malloc(size);
}
void CountingBulletFree(void* p) { std::free(p); }

}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_news;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace evoball::sim {
namespace {

// A trial that pushes the ball into the corner and bounces it off walls.
void RunContactTrial(BulletBackend& b, std::uint64_t seed) {
  world::TrialStart ts;
  ts.robot = {0.62, 0.52, DegToRad(45.0)};
  ts.ball = {0.70, 0.60};
  b.Reset(ts, seed);
  b.SetBallVelocity({0.15, 0.1}, true);
  Rng rng(seed);
  for (int s = 0; s < 60; ++s) {
    world::MotorCommand cmd{7, 7};
    if (s > 30) cmd = {rng.UniformInt(0, 7), rng.UniformInt(0, 7)};
    b.Step(cmd);
  }
}

TEST(BulletAllocation, StepDoesNotAllocateAfterWarmUp) {
  btAlignedAllocSetCustom(&CountingBulletAlloc, &CountingBulletFree);
  BulletParams p;
  p.mode = BulletMode::kPhysics;
  BulletBackend b(p, testing::MakeTestModel());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) RunContactTrial(b, seed);  // warm-up
  world::TrialStart ts;
  ts.robot = {0.62, 0.52, DegToRad(45.0)};
  ts.ball = {0.70, 0.60};
  b.Reset(ts, 9);
  b.SetBallVelocity({0.15, 0.1}, true);
  Rng rng(9);
  bool robot_ball = false, ball_wall = false;
  g_counting = true;
  for (int s = 0; s < 60; ++s) {
    world::MotorCommand cmd{7, 7};
    if (s > 30) cmd = {rng.UniformInt(0, 7), rng.UniformInt(0, 7)};
    b.Step(cmd);
    robot_ball = robot_ball || b.observation().contacts.robot_ball;
    ball_wall = ball_wall || b.observation().contacts.ball_wall;
  }
  g_counting = false;
  btAlignedAllocSetCustom(nullptr, nullptr);
  EXPECT_TRUE(robot_ball);
  EXPECT_TRUE(ball_wall);
  EXPECT_EQ(g_news.load(), 0);
  EXPECT_EQ(g_bullet_allocs.load(), 0);
}

}  // namespace
}  // namespace evoball::sim
