#pragma once
/// @file The camera frames of the replay viewer's tracks (`evoball replay`, `evoball report`):
/// a camera made for the scene renders every recorded step (vision/replay_frames.h) and the
/// frames go to the report layer as data.

#include <string>
#include <vector>

#include "config/scene_config.h"
#include "report/replay_page.h"
#include "vision/replay_frames.h"

namespace evoball::cli {

/// Makes a camera for scene and sets the frames (and frame_pixels) of every track from its
/// recorded poses. When no off-screen GL context can be made, leaves the tracks without frames,
/// returns false and puts the reason into *why.
bool AddReplayFrames(const config::SceneConfig& scene, const vision::ReplayRenderOptions& options,
                     std::vector<report::ReplayTrack>* tracks, std::string* why);

}  // namespace evoball::cli
