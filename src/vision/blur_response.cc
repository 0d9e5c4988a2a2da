#include "vision/blur_response.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/rng.h"
#include "core/statistics.h"
#include "vision/camera_renderer.h"

namespace evoball::vision {
namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5% quantile

}  // namespace

void WilsonInterval(int events, int n, double* lo, double* hi) {
  if (n <= 0) {
    *lo = 0.0;
    *hi = 1.0;
    return;
  }
  const double p = static_cast<double>(events) / n, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kZ95 / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  *lo = std::max(0.0, centre - half);
  *hi = std::min(1.0, centre + half);
}

RateEstimate EstimateRate(const std::vector<int>& cluster, const std::vector<bool>& event,
                          int replicates, std::uint64_t seed) {
  EVOBALL_CHECK(cluster.size() == event.size(), "one placement per frame");
  EVOBALL_CHECK(replicates >= 100, "at least 100 bootstrap replicates");
  RateEstimate e;
  e.frames = static_cast<int>(event.size());
  e.events = static_cast<int>(std::count(event.begin(), event.end(), true));
  e.rate = e.frames > 0 ? static_cast<double>(e.events) / e.frames
                        : std::numeric_limits<double>::quiet_NaN();
  WilsonInterval(e.events, e.frames, &e.wilson_lo, &e.wilson_hi);
  // per placement: frames and events (in order of the placement's number).
  std::map<int, std::pair<int, int>> groups;
  for (std::size_t i = 0; i < event.size(); ++i) {
    auto& g = groups[cluster[i]];
    ++g.first;
    g.second += event[i] ? 1 : 0;
  }
  e.clusters = static_cast<int>(groups.size());
  if (e.frames == 0) {
    e.cluster_lo = 0.0;
    e.cluster_hi = 1.0;
    return e;
  }
  std::vector<std::pair<int, int>> g;
  for (const auto& [key, counts] : groups) g.push_back(counts);
  Rng rng(seed);
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(replicates));
  for (int b = 0; b < replicates; ++b) {
    long frames = 0, events = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const auto& pick = g[rng.UniformInt(static_cast<std::uint64_t>(g.size()))];
      frames += pick.first;
      events += pick.second;
    }
    ratios.push_back(static_cast<double>(events) / static_cast<double>(frames));
  }
  std::sort(ratios.begin(), ratios.end());
  e.cluster_lo = SortedQuantile(ratios, 0.025);
  e.cluster_hi = SortedQuantile(ratios, 0.975);
  return e;
}

std::vector<BlurResponseCell> MeasureBlurResponse(
    const Sensor& detector, const std::vector<ImageRecord>& frames, const world::WorldParams& world,
    const std::function<std::unique_ptr<render::LineCamera>()>& make_camera,
    const BlurResponseOptions& options, ThreadPool* pool) {
  EVOBALL_CHECK(IsDetector(detector.kind), "blur response needs a detector");
  EVOBALL_CHECK(!options.spin_dps.empty() && !options.light_levels.empty(),
                "at least one turn rate and one light level");
  const bool goal = detector.kind == SensorKind::kGoalDetector;
  const std::size_t spins = options.spin_dps.size();
  const std::size_t cells = options.light_levels.size() * spins;
  std::vector<BlurResponseCell> out(cells);
  pool->ParallelFor(cells, [&](std::size_t c, int) {
    BlurResponseCell& cell = out[c];
    cell.light_level = options.light_levels[c / spins];
    cell.spin_dps = options.spin_dps[c % spins];
    std::unique_ptr<render::LineCamera> camera = make_camera();
    EVOBALL_CHECK(camera->full_pixels() % detector.pixels() == 0,
                  "the detector's pixels must divide the camera's");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(detector.pixels()));
    const FrameOut frame_out[] = {{detector.pixels(), bytes}};
    render::Frame frame;
    std::vector<int> seen_cluster, unseen_cluster;
    std::vector<bool> missed, alarmed;
    double integration = 0.0, subframes = 0.0;
    for (const ImageRecord& r : frames) {
      Scene scene = r.scene;
      scene.light_level = cell.light_level;
      scene.spin_dps = r.index % 2 == 0 ? cell.spin_dps : -cell.spin_dps;
      RenderScene(*camera, world, scene, FrameSeed(options.frame_seed, r.index), frame_out, &frame);
      integration += frame.integration_s;
      subframes += frame.subframes;
      const bool fired = detector.Read(bytes) > 0.5;
      if (goal ? r.goal_present : r.ball_present) {
        seen_cluster.push_back(r.config);
        missed.push_back(!fired);
      } else {
        unseen_cluster.push_back(r.config);
        alarmed.push_back(fired);
      }
    }
    const auto n = static_cast<double>(std::max<std::size_t>(frames.size(), 1));
    cell.mean_integration_s = integration / n;
    cell.mean_subframes = subframes / n;
    cell.miss = EstimateRate(seen_cluster, missed, options.bootstrap,
                             DeriveSeed(options.bootstrap_seed, {c, 0}));
    cell.false_alarm = EstimateRate(unseen_cluster, alarmed, options.bootstrap,
                                    DeriveSeed(options.bootstrap_seed, {c, 1}));
  });
  return out;
}

}  // namespace evoball::vision
