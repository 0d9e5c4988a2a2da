#pragma once
/// @file The replay viewer (`evoball replay`, docs/replay.md): one self-contained HTML page (inline
/// CSS and hand-written canvas JavaScript, nothing fetched at view time) showing one or more
/// recorded trajectories side by side: the pitch from above with goal, centre spot, robot, ball
/// and the thesis's tracer dashes (figures 8.3, 8.6), a time slider, play/pause and speed, and
/// under each pitch the camera strip of each step with the virtual sensors' outputs, IRs and
/// motor command. The data goes into the page as JSON, camera frames as base64 bytes.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/trajectory_reader.h"
#include "render/line_camera.h"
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

/// How RenderReplayFrames makes a frame.
struct ReplayRenderOptions {
  bool motion = true;      ///< motion blur along poses interpolated from the previous step
  int substeps = 9;        ///< poses per control step for motion blur (>= 2)
  double light = 1.0;      ///< global light level (1 = the room's normal light)
  std::uint64_t seed = 1;  ///< noise seed; each frame's Rng derives from (seed, trial, step)
};

/// Renders the camera frame of every recorded step of every trial of track from the recorded
/// robot and ball poses (the original frames are not recorded: noise and, with motion, the path
/// within a step are re-synthesised). Sets track->frames and frame_pixels.
void RenderReplayFrames(render::LineCamera& camera, const world::WorldParams& world,
                        const ReplayRenderOptions& options, ReplayTrack* track);

/// What the frames are rendered with: geometry, camera sensor and appearance.
struct ReplayScene {
  world::WorldParams world;            ///< geometry (`world:` section)
  render::CameraParams camera;         ///< camera sensor (`camera:` section)
  render::SceneAppearance appearance;  ///< reflectances (appearance file)
};

/// Reads the `world:` and `camera:` sections of a config (other keys are left alone: any
/// experiment config or a run's config.yaml will do) after the `--set` overrides, and the
/// appearance file. An empty config_path gives the defaults (overrides still apply).
ReplayScene LoadReplayScene(const std::string& config_path, const std::vector<std::string>& sets,
                            const std::string& appearance_path);

/// Makes a camera for scene and renders the frames of every track (RenderReplayFrames). When no
/// off-screen GL context can be made, leaves the tracks without frames, returns false and puts
/// the reason into *why.
bool AddReplayFrames(const ReplayScene& scene, const ReplayRenderOptions& options,
                     std::vector<ReplayTrack>* tracks, std::string* why);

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
