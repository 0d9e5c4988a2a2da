#include "sim/lut/odometry_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "sim/lut/calibration.h"
#include "sim/lut/lut_backend.h"

namespace evoball::sim {
namespace {

constexpr int kN = world::kNumSpeedLevels;

std::shared_ptr<const world::RobotModel> KnownModel() {
  static const std::shared_ptr<const world::RobotModel> model = [] {
    auto m = std::make_shared<world::RobotModel>();
    const CalibrationTables t =
        RunCalibration(ReferenceModel{}, m->params, CalibrationProtocol{}, 1);
    m->ir = std::make_shared<const world::IrTables>(t.ir);
    m->odometry = std::make_shared<const world::OdometryTable>(t.odometry);
    return std::shared_ptr<const world::RobotModel>(m);
  }();
  return model;
}

// A tracker log of the lut backend driving the known table: episodes of a few random commands
// from the pitch centre (so that no wall is reached), every command `repeats` times in all;
// tracked poses carry Gaussian noise (sd_m per axis, sd_rad on the heading).
std::vector<OdometryLogRow> SimulatedLog(int repeats, double sd_m, double sd_rad,
                                         std::uint64_t seed) {
  LutParams p;
  p.end_on_robot_wall = false;
  LutBackend b(p, KnownModel());
  Rng rng = Rng::Derive(seed, {1});
  std::vector<int> commands;
  for (int k = 0; k < repeats; ++k)
    for (int c = 0; c < kN * kN; ++c) commands.push_back(c);
  for (std::size_t i = commands.size(); i > 1; --i)
    std::swap(commands[i - 1], commands[rng.UniformInt(i)]);
  std::vector<OdometryLogRow> log;
  double t = 0.0;
  constexpr int kEpisode = 6;
  for (std::size_t c = 0; c < commands.size(); c += kEpisode) {
    world::TrialStart start;
    start.robot = {0.4, 0.35, rng.Uniform(-kPi, kPi)};
    start.has_ball = false;
    b.Reset(start, seed * 1000 + c);
    for (std::size_t k = c; k <= std::min(c + kEpisode, commands.size()); ++k) {
      const Pose2& r = b.observation().robot;
      OdometryLogRow row;
      row.t_s = t;
      row.pose = {r.x + sd_m * rng.Normal(0, 1), r.y + sd_m * rng.Normal(0, 1),
                  WrapAngle(r.theta + sd_rad * rng.Normal(0, 1))};
      const bool last = k == std::min(c + kEpisode, commands.size());
      if (!last) {
        row.left = commands[k] / kN;
        row.right = commands[k] % kN;
      }
      log.push_back(row);
      t += 0.2;
      if (!last) b.Step({row.left, row.right});
    }
    t += 5.0;  // the robot is carried back to the centre
  }
  return log;
}

TEST(OdometryFit, ArcInversionIsExact) {
  const double b = 0.053;
  for (double dl : {-0.016, 0.0, 0.0064, 0.016})
    for (double dr : {-0.016, 0.0024, 0.016}) {
      const Pose2 start{0.3, 0.2, 0.7};
      const Pose2 m = world::ArcMotion(dl, dr, b);
      const double c = std::cos(start.theta), s = std::sin(start.theta);
      const Pose2 end{start.x + c * m.x - s * m.y, start.y + s * m.x + c * m.y,
                      start.theta + m.theta};
      double l, r, arc, turn;
      WheelMovementsFromPoses(start, end, b, &l, &r, &arc, &turn);
      EXPECT_NEAR(l, dl, 1e-12);
      EXPECT_NEAR(r, dr, 1e-12);
    }
}

// Noise-free tracking: each cell's mean is the known mean within 3 standard errors, and the
// spreads pooled over the moving cells match the table's within 10%.
TEST(OdometryFit, RecoversTheKnownTableFromTheLutBackend) {
  const auto log = SimulatedLog(30, 0.0, 0.0, 3);
  const OdometryFit fit = FitOdometryTable(log, OdometryFitOptions{}, "sim");
  const world::OdometryTable& truth = *KnownModel()->odometry;
  EXPECT_EQ(fit.steps_skipped, 0);
  EXPECT_EQ(fit.steps_used, 30 * kN * kN);
  double var_fit = 0, var_true = 0;
  int outside = 0;
  for (int l = 0; l < kN; ++l)
    for (int r = 0; r < kN; ++r) {
      const auto& e = fit.table.entries[l][r];
      const auto& t = truth.entries[l][r];
      EXPECT_EQ(fit.cells[l][r].samples, 30);
      const double se_l = t.left_sd_m / std::sqrt(30.0), se_r = t.right_sd_m / std::sqrt(30.0);
      outside += std::abs(e.left_mean_m - t.left_mean_m) > 3 * se_l + 1e-12;
      outside += std::abs(e.right_mean_m - t.right_mean_m) > 3 * se_r + 1e-12;
      var_fit += e.left_sd_m * e.left_sd_m + e.right_sd_m * e.right_sd_m;
      var_true += t.left_sd_m * t.left_sd_m + t.right_sd_m * t.right_sd_m;
    }
  EXPECT_LE(outside, 2);  // of 128 means, 0.35 expected outside 3 standard errors
  EXPECT_NEAR(std::sqrt(var_fit / var_true), 1.0, 0.1);
  EXPECT_TRUE(fit.warnings.empty());
}

// Tracker noise of 0.1 mm and 0.1 degrees: each mean within 4 standard errors (table spread and
// tracker noise together) and, with the noise's variance removed, the pooled spread within 20%
// of the table's.
TEST(OdometryFit, RemovesKnownTrackerNoise) {
  const double sd_m = 0.0001, sd_rad = DegToRad(0.1);
  const auto log = SimulatedLog(30, sd_m, sd_rad, 4);
  OdometryFitOptions o;
  o.tracker_sd_m = sd_m;
  o.tracker_sd_rad = sd_rad;
  const OdometryFit fit = FitOdometryTable(log, o, "sim");
  const world::OdometryTable& truth = *KnownModel()->odometry;
  const double noise_var = 2 * sd_m * sd_m + 2 * std::pow(0.5 * 0.053 * sd_rad, 2);
  double var_fit = 0, var_true = 0;
  int outside = 0;
  for (int l = 0; l < kN; ++l)
    for (int r = 0; r < kN; ++r) {
      const auto& e = fit.table.entries[l][r];
      const auto& t = truth.entries[l][r];
      const double se_l = std::sqrt((t.left_sd_m * t.left_sd_m + noise_var) / 30.0);
      const double se_r = std::sqrt((t.right_sd_m * t.right_sd_m + noise_var) / 30.0);
      outside += std::abs(e.left_mean_m - t.left_mean_m) > 4 * se_l;
      outside += std::abs(e.right_mean_m - t.right_mean_m) > 4 * se_r;
      var_fit += e.left_sd_m * e.left_sd_m + e.right_sd_m * e.right_sd_m;
      var_true += t.left_sd_m * t.left_sd_m + t.right_sd_m * t.right_sd_m;
    }
  EXPECT_LE(outside, 1);  // of 128 means, 0.008 expected outside 4 standard errors
  EXPECT_NEAR(std::sqrt(var_fit / var_true), 1.0, 0.2);
  // Without the correction the spread is inflated by the noise.
  const OdometryFit raw = FitOdometryTable(log, OdometryFitOptions{}, "sim");
  double var_raw = 0;
  for (int l = 0; l < kN; ++l)
    for (int r = 0; r < kN; ++r)
      var_raw += std::pow(raw.table.entries[l][r].left_sd_m, 2) +
                 std::pow(raw.table.entries[l][r].right_sd_m, 2);
  EXPECT_GT(var_raw, 1.3 * var_true);
}

TEST(OdometryFit, ThinCellsWarnAndMissingCellsAreInputErrors) {
  auto log = SimulatedLog(2, 0.0, 0.0, 5);
  const OdometryFit fit = FitOdometryTable(log, OdometryFitOptions{}, "sim");
  EXPECT_EQ(fit.warnings.size(), 64u);  // every cell has 2 < 10 steps
  for (auto& row : log)
    if (row.left == 7 && row.right == 0) row.left = 6;
  try {
    FitOdometryTable(log, OdometryFitOptions{}, "log.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "log.csv");
    EXPECT_NE(e.message().find("7 0"), std::string::npos) << e.what();
  }
  // A row interval that is not one control step is skipped, not fitted.
  log = SimulatedLog(2, 0.0, 0.0, 5);
  log[1].t_s += 0.05;
  for (std::size_t i = 2; i < log.size(); ++i) log[i].t_s += 0.05;
  EXPECT_EQ(FitOdometryTable(log, OdometryFitOptions{}, "sim").steps_skipped, 1);
}

}  // namespace
}  // namespace evoball::sim
