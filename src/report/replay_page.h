#pragma once
/// @file The replay viewer (`evoball replay`, docs/replay.md): one self-contained HTML page (inline
/// CSS and hand-written canvas JavaScript, nothing fetched at view time) showing one or more
/// recorded trajectories side by side: the pitch from above with goal, centre spot, robot, ball
/// and the thesis's tracer dashes (figures 8.3, 8.6), a time slider, play/pause and speed, and
/// under each pitch the camera strip of each step with the virtual sensors' outputs, IRs and
/// motor command. The data goes into the page as JSON, camera frames as base64 bytes. The frames
/// come as data (vision/replay_frames.h renders them): this layer never renders.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/trajectory_reader.h"
#include "world/params.h"

namespace evoball::report {

/// One panel of a replay page: a trajectory file and (optionally) its camera frames.
struct ReplayTrack {
  std::string label;              ///< panel title (the file name when empty)
  io::TrajectoryFile trajectory;  ///< the recorded trials
  int frame_pixels = 0;           ///< grey pixels per camera frame (64, 32, 16), 0: no frames
  /// Per trial (same order as trajectory.trials): points * frame_pixels grey levels, step-major;
  /// empty when frame_pixels is 0.
  std::vector<std::vector<std::uint8_t>> frames;
};

/// Page-level options (each also a URL parameter of the page, docs/replay.md).
struct ReplayOptions {
  std::string title = "evoball replay";  ///< page title
  int dash_every = 5;                    ///< a tracer dash every k steps (>= 1)
  double speed_sps = 5.0;                ///< default playback speed, steps per second (> 0)
  /// The goal's first stripe (at its low-y edge) is black, else blue: the scene's appearance
  /// (render::SceneAppearance::goal_starts_black), not a URL parameter.
  bool goal_starts_black = true;
};

/// The viewer as an HTML fragment (style, panels and script) for a page body; at most one per
/// page. Throws InputError (naming the track's file) for a track without trials, frames that do
/// not match the points, or bad options.
std::string ReplayViewerHtml(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options);

/// A whole self-contained HTML page with the viewer.
std::string FormatReplayPage(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options);

/// Text with &, <, >, " and ' escaped for HTML content and attribute values.
std::string HtmlEscape(std::string_view text);

/// Standard base64 (RFC 4648, with padding) of bytes.
std::string Base64(std::span<const std::uint8_t> bytes);

/// The HTML page head and tail around a body: doctype, charset, title and the shared base style.
std::string HtmlPage(std::string_view title, std::string_view body);

}  // namespace evoball::report
