#include "vision/blur_response.h"

#include <gtest/gtest.h>

#include "gp/languages.h"
#include "gp/sexpr.h"
#include "render/factory.h"

namespace evoball::vision {
namespace {

TEST(BlurResponse, WilsonIntervalMatchesTheFormula) {
  double lo = 0.0, hi = 0.0;
  WilsonInterval(0, 10, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.2775, 1e-4);
  WilsonInterval(5, 10, &lo, &hi);
  EXPECT_NEAR(lo, 0.2366, 1e-4);
  EXPECT_NEAR(hi, 0.7634, 1e-4);
  WilsonInterval(0, 0, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
}

TEST(BlurResponse, ClusterBootstrapWidensForCorrelatedFrames) {
  // 20 placements of 10 frames; in `together` a placement's frames all miss or all hit, in
  // `mixed` every placement misses 3 of its 10. Both miss 30%.
  std::vector<int> cluster;
  std::vector<bool> together, mixed;
  for (int c = 0; c < 20; ++c)
    for (int f = 0; f < 10; ++f) {
      cluster.push_back(c);
      together.push_back(c % 10 < 3);
      mixed.push_back(f < 3);
    }
  const RateEstimate t = EstimateRate(cluster, together, 2000, 7);
  const RateEstimate m = EstimateRate(cluster, mixed, 2000, 7);
  EXPECT_EQ(t.frames, 200);
  EXPECT_EQ(t.events, 60);
  EXPECT_DOUBLE_EQ(t.rate, 0.3);
  EXPECT_EQ(t.clusters, 20);
  EXPECT_DOUBLE_EQ(t.wilson_lo, m.wilson_lo);  // the same counts
  EXPECT_LE(t.cluster_lo, 0.3);
  EXPECT_GE(t.cluster_hi, 0.3);
  EXPECT_GT(t.cluster_hi - t.cluster_lo, 1.5 * (t.wilson_hi - t.wilson_lo));
  EXPECT_EQ(m.cluster_lo, 0.3);  // every resample misses 30%
  EXPECT_EQ(m.cluster_hi, 0.3);
  const RateEstimate again = EstimateRate(cluster, together, 2000, 7);
  EXPECT_EQ(again.cluster_lo, t.cluster_lo);
  EXPECT_EQ(again.cluster_hi, t.cluster_hi);
}

// The shipped goal detector's kind of tree: fires when the darkest pixel is below grey 40.
Sensor MinThresholdGoalDetector() {
  Sensor s;
  s.name = "goal_min";
  s.kind = SensorKind::kGoalDetector;
  s.language.pixels = 32;
  s.language.with_minmax = true;
  s.intensity_scale = 31.0 / 255.0;
  s.primitives = gp::MakeClassifierLanguage(s.language);
  s.tree = gp::ParseTreeSexpr("(- 4.83 MIN)", *s.primitives, 0, "t");
  return s;
}

TEST(BlurResponse, MissesRiseWithTurnRateAndWithTheIntegrationTime) {
  const world::WorldParams world;
  const Plan plan = MakePlan(DatasetConfig{}, world);
  std::vector<ImageRecord> frames;
  int in_view = 0;
  for (const Split& s : plan.splits)
    if (s.name == "test")
      for (std::size_t i = 0; i < s.indices.size(); i += 60) {
        frames.push_back(plan.records[static_cast<std::size_t>(s.indices[i])]);
        in_view += frames.back().goal_present ? 1 : 0;
      }
  ASSERT_GT(in_view, 40);
  ASSERT_LT(in_view, static_cast<int>(frames.size()) - 40);
  render::CameraParams camera;
  camera.gl = render::GlBackend::kRaycast;  // no GL needed; OSMesa gives the same frames
  const auto make = [&] {
    return render::MakeLineCamera(camera, world, render::SceneAppearance{});
  };
  BlurResponseOptions options;
  options.spin_dps = {0.0, 360.0};
  options.light_levels = {1.0, 0.5};
  options.bootstrap = 200;
  const Sensor detector = MinThresholdGoalDetector();
  ThreadPool one(1), two(2);
  const std::vector<BlurResponseCell> cells =
      MeasureBlurResponse(detector, frames, world, make, options, &one);
  ASSERT_EQ(cells.size(), 4u);  // light-major
  EXPECT_EQ(cells[1].light_level, 1.0);
  EXPECT_EQ(cells[1].spin_dps, 360.0);
  EXPECT_EQ(cells[2].light_level, 0.5);
  for (const BlurResponseCell& c : cells) {
    EXPECT_EQ(c.miss.frames, in_view);
    EXPECT_EQ(c.miss.frames + c.false_alarm.frames, static_cast<int>(frames.size()));
    EXPECT_LE(c.miss.cluster_lo, c.miss.rate);
    EXPECT_GE(c.miss.cluster_hi, c.miss.rate);
  }
  // still frames: the iris cancels the light, one sub-frame, few misses.
  EXPECT_EQ(cells[0].mean_subframes, 1.0);
  EXPECT_LT(cells[0].miss.rate, 0.2);
  EXPECT_NEAR(cells[2].miss.rate, cells[0].miss.rate, 0.05);
  // half the light doubles the integration time (within the iris's clamp) and the blur.
  EXPECT_NEAR(cells[2].mean_integration_s / cells[0].mean_integration_s, 2.0, 0.2);
  EXPECT_GT(cells[1].mean_subframes, 4.0);
  EXPECT_GT(cells[3].mean_subframes, cells[1].mean_subframes);
  // turning misses more, and more again with the longer integration.
  EXPECT_GT(cells[1].miss.rate, cells[0].miss.rate + 0.1);
  EXPECT_GT(cells[3].miss.rate, cells[1].miss.rate);
  // the thread count does not change a number.
  const std::vector<BlurResponseCell> again =
      MeasureBlurResponse(detector, frames, world, make, options, &two);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(again[i].miss.events, cells[i].miss.events);
    EXPECT_EQ(again[i].false_alarm.events, cells[i].false_alarm.events);
    EXPECT_EQ(again[i].miss.cluster_lo, cells[i].miss.cluster_lo);
    EXPECT_EQ(again[i].mean_integration_s, cells[i].mean_integration_s);
  }
}

}  // namespace
}  // namespace evoball::vision
