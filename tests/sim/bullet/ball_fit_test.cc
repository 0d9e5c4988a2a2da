#include "sim/bullet/ball_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "sim/bullet/bullet_backend.h"
#include "test_model.h"

namespace evoball::sim {
namespace {

// Tracked positions of the bullet ball: every `every`-th substep (240 Hz / every) with
// Gaussian noise of sd_m per axis, for `steps` control steps after it is set rolling.
void Record(BulletBackend& b, int run, int steps, int every, double sd_m, Rng& rng,
            std::vector<BallLogRow>* log) {
  double t = 0.0;
  int k = 0;
  for (int s = 0; s < steps; ++s) {
    b.Step({3, 3});
    const auto sub = b.substeps();
    for (std::size_t i = 1; i < sub.size(); ++i, ++k) {
      t = k * b.substep_s();
      if (k % every != 0) continue;
      BallLogRow row;
      row.run = run;
      row.run_name = std::to_string(run);
      row.t_s = t;
      row.position = sub[i].ball + Vec2{sd_m * rng.Normal(0, 1), sd_m * rng.Normal(0, 1)};
      log->push_back(row);
    }
  }
}

constexpr int kEvery = 1;           // tracked at 240 Hz
constexpr double kNoiseM = 0.0001;  // 0.1 mm tracker noise per axis

// Roll-outs of the protocol in docs/bullet.md: free rolls along the pitch and rolls straight at
// the wall x = 0, at a range of speeds, tracked at 120 Hz with 0.3 mm noise.
std::vector<BallLogRow> SimulatedLog(const BulletParams& p, std::uint64_t seed) {
  BulletBackend b(p, testing::MakeTestModel());
  Rng rng = Rng::Derive(seed, {7});
  std::vector<BallLogRow> log;
  int run = 0;
  for (int k = 0; k < 6; ++k) {  // free rolls in +x
    world::TrialStart ts;
    ts.robot = {0.7, 0.6, 0.0};
    ts.ball = {0.12, 0.2 + 0.05 * k};
    b.Reset(ts, seed + run);
    b.SetBallVelocity({0.12 + 0.03 * k, 0.0}, true);
    Record(b, run++, 12, kEvery, kNoiseM, rng, &log);
  }
  for (int k = 0; k < 6; ++k) {  // launched sliding without spin (struck at centre height)
    world::TrialStart ts;
    ts.robot = {0.7, 0.6, 0.0};
    ts.ball = {0.45, 0.15 + 0.08 * k};
    b.Reset(ts, seed + run);
    b.SetBallVelocity({-(0.6 + 0.05 * k), 0.0}, false);
    Record(b, run++, 10, kEvery, kNoiseM, rng, &log);
  }
  for (int k = 0; k < 8; ++k) {  // rolled at the wall x = 0, normal incidence
    world::TrialStart ts;
    ts.robot = {0.7, 0.6, 0.0};
    ts.ball = {0.55, 0.15 + 0.05 * k};
    b.Reset(ts, seed + run);
    b.SetBallVelocity({-(0.45 + 0.03 * k), 0.0}, true);
    Record(b, run++, 12, kEvery, kNoiseM, rng, &log);
  }
  return log;
}

void ExpectRecovered(const BulletParams& p, std::uint64_t seed) {
  SCOPED_TRACE(::testing::Message() << "Crr " << p.ball_rolling_resistance << " e "
                                    << p.ball_wall_restitution << " mu " << p.ball_floor_friction);
  const auto log = SimulatedLog(p, seed);
  BallFitOptions o;
  o.inertia_factor = p.ball_inertia_factor;
  const BallFit fit = FitBallLog(log, o, "sim");
  EXPECT_EQ(fit.rolling_resistance.pieces, 20);
  EXPECT_EQ(fit.floor_friction.pieces, 6);
  EXPECT_GE(fit.restitution.pieces, 5);  // the bounces at 0.25 m/s or faster
  const auto covers = [](const FitEstimate& e, double truth, double tolerance) {
    EXPECT_LE(e.lo, truth) << e.value;
    EXPECT_GE(e.hi, truth) << e.value;
    EXPECT_NEAR(e.value, truth, tolerance * truth);
  };
  covers(fit.rolling_resistance, p.ball_rolling_resistance, 0.05);
  covers(fit.restitution, p.ball_wall_restitution, 0.05);
  covers(fit.floor_friction, p.ball_floor_friction, 0.10);
}

TEST(BallFit, RecoversTheBulletBallsParameters) {
  ExpectRecovered(BulletParams{}, 1);
  BulletParams p;
  p.ball_rolling_resistance = 0.04;
  p.ball_wall_restitution = 0.6;
  p.ball_floor_friction = 0.3;
  ExpectRecovered(p, 2);
}

TEST(BallFit, PoolingAndErrors) {
  const std::vector<double> v{1.0, 2.0, 3.0};
  const FitEstimate e = PoolEstimates(v);
  EXPECT_DOUBLE_EQ(e.value, 2.0);
  EXPECT_NEAR(e.hi - e.value, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(e.pieces, 3);
  std::vector<BallLogRow> still;
  for (int i = 0; i < 20; ++i) still.push_back({0, "a", 0.01 * i, {0.4, 0.35}, i + 2});
  EXPECT_THROW(FitBallLog(still, BallFitOptions{}, "still.csv"), InputError);
}

}  // namespace
}  // namespace evoball::sim
