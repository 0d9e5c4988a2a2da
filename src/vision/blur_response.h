#pragma once
/// @file Dose-response of a detector under motion blur (thesis 8.6.1): the frames of a dataset
/// plan re-rendered while the robot turns on the spot at each of several rates and in each of
/// several light levels (the iris's integration time grows as the light falls, so the blur per
/// degree of turn grows too), and the detector's miss rate on the frames with its object in view
/// and false-alarm rate on the others, with 95% intervals. Command: `evoball sensor
/// blur-response` (docs/vision.md).

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/thread_pool.h"
#include "render/line_camera.h"
#include "vision/dataset.h"
#include "vision/sensor.h"
#include "world/params.h"

namespace evoball::vision {

/// What to measure.
struct BlurResponseOptions {
  std::vector<double> spin_dps{0.0};      ///< turn rates on the spot, degrees/s (>= 0)
  std::vector<double> light_levels{1.0};  ///< global light levels, 1 = the normal room, (0, 10]
  std::uint64_t frame_seed = 1;  ///< FrameSeed(frame_seed, image index) seeds each frame's noise
  std::uint64_t bootstrap_seed = 1;  ///< seeds the cluster bootstrap
  int bootstrap = 2000;              ///< cluster-bootstrap replicates (>= 100)
};

/// A proportion with its two 95% intervals.
struct RateEstimate {
  int frames = 0;           ///< frames counted
  int events = 0;           ///< misses (or false alarms) among them
  double rate = 0.0;        ///< events / frames (NaN with no frame)
  double wilson_lo = 0.0;   ///< Wilson score interval, frames taken as independent
  double wilson_hi = 0.0;   ///< upper end of it
  double cluster_lo = 0.0;  ///< percentile bootstrap over placements (ImageRecord::config)
  double cluster_hi = 0.0;  ///< upper end of it
  int clusters = 0;         ///< placements the frames come from
};

/// One light level and turn rate.
struct BlurResponseCell {
  double light_level = 1.0;         ///< global light
  double spin_dps = 0.0;            ///< turn rate, degrees/s
  RateEstimate miss;                ///< detector silent with its object in view
  RateEstimate false_alarm;         ///< detector firing with its object out of view
  double mean_integration_s = 0.0;  ///< the iris's mean integration time over the frames, s
  double mean_subframes = 0.0;      ///< mean sub-frames per frame (1 for a still frame)
};

/// The Wilson score interval of events / n at confidence 95% ([0, 1] for n = 0).
void WilsonInterval(int events, int n, double* lo, double* hi);

/// Fills the rate and both intervals of events among frames; cluster[i] is frame i's placement
/// and event[i] whether it counts. Bootstraps placements (resampled with replacement, their
/// frames' events and counts summed), the 2.5% and 97.5% quantiles of the ratio.
RateEstimate EstimateRate(const std::vector<int>& cluster, const std::vector<bool>& event,
                          int replicates, std::uint64_t seed);

/// Measures a detector: every frame of frames (their scenes, labels and placements) re-rendered
/// with the light level and turn rate of each cell (turning counter-clockwise for even image
/// indices and clockwise for odd ones; a still frame at 0), object in view by the frame's label
/// (goal_present for a goal detector, ball_present for a ball detector). Cells light-major, in
/// the order of the options; one camera per cell from make_camera, cells spread over pool.
/// Deterministic in the options for any thread count.
std::vector<BlurResponseCell> MeasureBlurResponse(
    const Sensor& detector, const std::vector<ImageRecord>& frames, const world::WorldParams& world,
    const std::function<std::unique_ptr<render::LineCamera>()>& make_camera,
    const BlurResponseOptions& options, ThreadPool* pool);

}  // namespace evoball::vision
