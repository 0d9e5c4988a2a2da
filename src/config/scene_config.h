#pragma once
/// @file The scene camera frames are rendered in, read from any experiment config (or a run's
/// config.yaml) and an appearance file: `evoball replay` and `evoball report` re-render the frames
/// of recorded trajectories with it (docs/replay.md).

#include <string>
#include <vector>

#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::config {

/// What frames are rendered with: geometry, camera sensor and appearance.
struct SceneConfig {
  world::WorldParams world;            ///< geometry (`world:` section)
  render::CameraParams camera;         ///< camera sensor (`camera:` section)
  render::SceneAppearance appearance;  ///< reflectances and the goal's stripe phase
};

/// Reads the `world:` and `camera:` sections of a config (other keys are left alone: any
/// experiment config or a run's config.yaml will do) after the `--set` overrides, and the
/// appearance file. An empty config_path gives the defaults (overrides still apply). Errors are
/// InputError naming file, line and key.
SceneConfig LoadSceneConfig(const std::string& config_path, const std::vector<std::string>& sets,
                            const std::string& appearance_path);

}  // namespace evoball::config
