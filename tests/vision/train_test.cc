#include "vision/train.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/hash.h"
#include "core/rng.h"
#include "gp/sexpr.h"

namespace evoball::vision {
namespace {

// A synthetic dataset: ball images have a bright bump at a random position on a noisy
// background; goal images have alternating stripes; labels and splits as MakeSplits makes them.
Dataset SyntheticDataset(std::uint64_t seed) {
  Dataset d;
  d.pixels = {32};
  d.images.resize(1);
  Rng rng(seed);
  const std::array<int, kNumCategories> counts{300, 300, 200, 200};
  for (int k = 0; k < kNumCategories; ++k)
    for (int n = 0; n < counts[static_cast<std::size_t>(k)]; ++n) {
      ImageRecord r;
      r.index = static_cast<int>(d.records.size());
      r.category = static_cast<Category>(k);
      r.ball_present = k == 0 || k == 2;
      r.goal_present = k == 1 || k == 2;
      const double base = rng.Uniform(40, 120);
      const double centre = rng.Uniform(2, 30);
      const int phase = static_cast<int>(rng.UniformInt(std::uint64_t{4}));
      r.ball_position = r.ball_present ? centre / 32.0 : 0.5;
      for (int p = 0; p < 32; ++p) {
        double v = base + rng.Normal(0, 3);
        if (r.goal_present && ((p + phase) / 2) % 2 == 0) v -= 30;
        if (r.ball_present) v += 110 * std::exp(-0.5 * std::pow((p - centre) / 1.5, 2));
        d.images[0].push_back(static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)));
      }
      d.records.push_back(r);
    }
  SplitConfig split;
  split.train = 300;
  split.validation = 300;
  d.splits = MakeSplits(d.records, split, seed);
  return d;
}

TrainConfig SmallConfig(SensorKind kind) {
  TrainConfig c;
  c.kind = kind;
  c.name = std::string(SensorKindName(kind));
  c.gp.population = 200;
  c.gp.generations = 8;
  c.gp.max_depth_crossover = 8;
  c.gp.tournament = 4;
  c.gp.crossover_any = 0.2;
  c.gp.crossover_function = 0.15;
  c.gp.copy = 0.15;
  c.gp.mutation = 0.5;
  c.patience = 0;
  c.baselines = false;
  return c;
}

TEST(TrainSensor, EvolvesAUsefulBallDetectorAndIsThreadIndependent) {
  const Dataset d = SyntheticDataset(4);
  TrainConfig c = SmallConfig(SensorKind::kBallDetector);
  const TrainResult one = TrainSensor(c, d, nullptr);
  ThreadPool pool(2);
  const TrainResult two = TrainSensor(c, d, &pool);
  EXPECT_GT(one.sensor.provenance.validation_fitness, 0.85);
  EXPECT_EQ(one.sensor.tree, two.sensor.tree);
  EXPECT_EQ(one.sensor.provenance.validation_fitness, two.sensor.provenance.validation_fitness);
  ASSERT_EQ(one.history.size(), 9u);
  // The chosen sensor is the generation-best with the highest validation score.
  double best = 0.0;
  for (const auto& g : one.history) best = std::max(best, g.validation);
  EXPECT_EQ(best, one.sensor.provenance.validation_fitness);
  // Its score recomputed per image agrees with the batch evaluation.
  const SensorData val = SelectSensorData(d, c, "validation");
  EXPECT_NEAR(ScoreSensor(one.sensor, d, val), best, 1e-12);
  EXPECT_EQ(one.validation_images, 300);
  EXPECT_EQ(one.validation_count[0] + one.validation_count[1] + one.validation_count[2] +
                one.validation_count[3],
            300);
  EXPECT_EQ(one.anomalous.checked, 300);
}

TEST(TrainSensor, PositionSensorCorrelatesAndIsCalibrated) {
  const Dataset d = SyntheticDataset(5);
  TrainConfig c = SmallConfig(SensorKind::kBallPosition);
  c.language.minmax_index = true;  // IMAX: the index of the brightest pixel (section 7.1.2)
  const TrainResult r = TrainSensor(c, d, nullptr);
  EXPECT_GT(r.sensor.provenance.validation_fitness, 0.7);
  EXPECT_EQ(r.train_images, 90);  // ball-only images of the training split
  ASSERT_GE(r.sensor.position_values.size(), 2u);
  EXPECT_EQ(r.sensor.position_edges.size() + 1, r.sensor.position_values.size());
  for (double v : r.sensor.position_values) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(TrainSensor, StopsOnAValidationDownturnAndRemovesAnomalousImages) {
  const Dataset d = SyntheticDataset(6);
  TrainConfig c = SmallConfig(SensorKind::kGoalDetector);
  c.gp.generations = 40;
  c.patience = 3;
  c.anomalous_share = 0.5;
  c.remove_anomalous = true;
  c.train_split = "goal_train";
  c.validation_split = "goal_validation";
  const TrainResult r = TrainSensor(c, d, nullptr);
  const int chosen = r.sensor.provenance.generation;
  const int ran = r.sensor.provenance.generations_run;
  EXPECT_TRUE(ran == 40 || ran - chosen == 3) << chosen << " " << ran;
  EXPECT_EQ(r.train_images + r.sensor.provenance.anomalous_removed, 300);
  EXPECT_EQ(r.sensor.provenance.anomalous_removed, static_cast<int>(r.anomalous.images.size()));
}

TEST(TrainSensor, BaselinesScoreOnTheSameData) {
  const Dataset d = SyntheticDataset(7);
  TrainConfig c = SmallConfig(SensorKind::kBallDetector);
  c.gp.population = 50;
  c.gp.generations = 1;
  c.baselines = true;
  const TrainResult r = TrainSensor(c, d, nullptr);
  ASSERT_EQ(r.baselines.size(), 4u);
  for (const auto& b : r.baselines) {
    EXPECT_GT(b.validation_score, 0.75) << b.method;
    EXPECT_LE(b.validation_score, 1.0) << b.method;
  }
}

TEST(TrainSensor, ReportSplitsScoreTheChosenSensorAndBaselinesOnFurtherSplits) {
  const Dataset d = SyntheticDataset(9);
  TrainConfig c = SmallConfig(SensorKind::kGoalDetector);
  c.train_split = "goal_train";
  c.validation_split = "goal_validation";
  c.report_splits = {"validation", "goal_validation"};
  c.baselines = true;
  const TrainResult r = TrainSensor(c, d, nullptr);
  ASSERT_EQ(r.report_scores.size(), 2u);
  const SplitScore& mixed = r.report_scores[0];
  EXPECT_EQ(mixed.split, "validation");
  EXPECT_EQ(mixed.images, 300);
  EXPECT_NEAR(mixed.score, ScoreSensor(r.sensor, d, SelectSensorData(d, c, "validation")), 1e-12);
  // The mixed set has ball-and-goal images, which the goal detector's own sets lack.
  EXPECT_GT(mixed.count[static_cast<std::size_t>(Category::kBallGoal)], 0);
  double weighted = 0.0;
  for (std::size_t k = 0; k < mixed.count.size(); ++k)
    weighted += mixed.by_category[k] * mixed.count[k];
  EXPECT_NEAR(weighted / mixed.images, mixed.score, 1e-12);
  // On its own validation split it scores what chose it.
  EXPECT_EQ(r.report_scores[1].score, r.sensor.provenance.validation_fitness);
  EXPECT_EQ(r.report_scores[1].count[static_cast<std::size_t>(Category::kBallGoal)], 0);
  ASSERT_EQ(r.baselines.size(), 4u);
  for (const auto& b : r.baselines) {
    ASSERT_EQ(b.extra_scores.size(), 2u) << b.method;
    EXPECT_EQ(b.extra_scores[1], b.validation_score) << b.method;
    EXPECT_GT(b.extra_scores[0], 0.5) << b.method;
  }
  c.report_splits = {"nope"};
  EXPECT_THROW(TrainSensor(c, d, nullptr), InputError);
}

TEST(TrainSensor, GoldenHashOfATrainingRun) {
  // Pins the whole training pipeline (batching, GP, validation choice, position calibration):
  // changes only when the GP engine, the language or the training procedure changes.
  const Dataset d = SyntheticDataset(10);
  Fnv1a h;
  for (SensorKind kind : {SensorKind::kBallDetector, SensorKind::kBallPosition}) {
    TrainConfig c = SmallConfig(kind);
    c.gp.population = 100;
    c.gp.generations = 4;
    const TrainResult r = TrainSensor(c, d, nullptr);
    h.Add(gp::ToSexpr(r.sensor.tree, *r.sensor.primitives));
    h.Add(r.sensor.provenance.validation_fitness);
    for (double e : r.sensor.position_edges) h.Add(e);
    for (double v : r.sensor.position_values) h.Add(v);
    for (const auto& g : r.history) h.Add(g.train_mean);
  }
  RecordProperty("train_hash", std::to_string(h.value()));
  EXPECT_EQ(h.value(), 2718584694739865990ULL)
      << "golden training hash; update when training changes on purpose";
}

TEST(SelectSensorData, BadSplitsAreInputErrors) {
  const Dataset d = SyntheticDataset(8);
  TrainConfig c = SmallConfig(SensorKind::kBallDetector);
  EXPECT_THROW(SelectSensorData(d, c, "nope"), InputError);
  c.language.pixels = 64;
  try {
    SelectSensorData(d, c, "train");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "language.pixels");
  }
}

TEST(CalibratePosition, EqualCountBinsKeepTiesTogether) {
  const std::vector<double> raw{1, 2, 3, 4, 5, 6, 6, 6, 9, 10};
  const std::vector<double> pos{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  std::vector<double> edges, values;
  CalibratePosition(raw, pos, 2, &edges, &values);
  ASSERT_EQ(values.size(), 2u);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_DOUBLE_EQ(edges[0], 5.5);
  EXPECT_DOUBLE_EQ(values[0], 0.2);
  EXPECT_NEAR(values[1], 0.7, 1e-12);
  CalibratePosition(raw, pos, 3, &edges, &values);  // 6,6,6 stays in one bin
  for (double e : edges) EXPECT_TRUE(e < 6.0 || e > 6.0);
}

}  // namespace
}  // namespace evoball::vision
