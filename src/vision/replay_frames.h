#pragma once
/// @file Camera frames re-rendered from recorded poses, for the replay viewer (`evoball replay`,
/// `evoball report`, docs/replay.md): a trajectory file keeps poses, not frames, so each step's
/// frame is synthesised again (noise and, with motion blur, the path within the step included).

#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::vision {

/// How RenderRecordedFrames makes a frame.
struct ReplayRenderOptions {
  bool motion = true;      ///< motion blur along poses interpolated from the previous step
  int substeps = 9;        ///< poses per control step for motion blur (>= 2)
  double light = 1.0;      ///< global light level (1 = the room's normal light)
  std::uint64_t seed = 1;  ///< noise seed; each frame's Rng derives from (seed, trial, step)
};

/// One recorded step: the poses its frame is rendered from.
struct RecordedPose {
  int step = 0;         ///< control steps since the trial's reset
  Pose2 robot;          ///< robot pose, m and rad
  Vec2 ball{0.0, 0.0};  ///< ball centre, m
};

/// The frame of every pose of one trial (number `trial`, for the noise streams), in order:
/// poses.size() * camera.params().output_pixels grey levels, step-major. With options.motion,
/// a frame after the first integrates over poses interpolated linearly from the previous one
/// across world.robot.control_step_s; otherwise (and for the first) a still frame.
std::vector<std::uint8_t> RenderRecordedFrames(render::LineCamera& camera,
                                               const world::WorldParams& world,
                                               const ReplayRenderOptions& options, int trial,
                                               std::span<const RecordedPose> poses);

}  // namespace evoball::vision
