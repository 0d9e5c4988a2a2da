#pragma once
/// @file The camera's config: the `camera:` section (optics into world::RobotParams, sensor into
/// render::CameraParams) and the scene's appearance (assets/appearance.yaml). Keys and defaults
/// are listed in docs/camera.md. Errors are InputError with file, line and the dotted key.

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "config/archive.h"
#include "config/config_reader.h"
#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::config {

/// The appearance file shipped with evoball (relative to the source tree).
inline constexpr const char* kDefaultAppearancePath = "assets/appearance.yaml";

/// The fields a `camera:` section fills: optics in the robot, the sensor in the camera.
struct CameraSection {
  render::CameraParams* camera;  ///< sensor, iris, noise and blur
  world::RobotParams* robot;     ///< camera height, position, field of view, pixel count
};
/// The view of render::CameraParams that `camera.iris` fills.
struct CameraIris {
  render::CameraParams* camera;  ///< iris fields
};
/// The view of render::CameraParams that `camera.noise` fills.
struct CameraNoise {
  render::CameraParams* camera;  ///< noise fields
};
/// The view of render::CameraParams that `camera.blur` fills.
struct CameraBlur {
  render::CameraParams* camera;  ///< motion-blur fields
};
/// The view of render::CameraParams that `camera.response` fills.
struct CameraResponse {
  render::CameraParams* camera;  ///< response-curve fields
};
/// The view of render::CameraParams that `camera.light` fills.
struct CameraLight {
  render::CameraParams* camera;  ///< light across the pitch
};

/// The names of `camera.model`.
inline constexpr std::initializer_list<std::pair<const char*, render::CameraModel>>
    kCameraModelNames{{"idealised", render::CameraModel::kIdealised},
                      {"thesis_k213", render::CameraModel::kThesisK213}};

/// The fields of `camera.iris` (config/archive.h) with their ranges; that max_integration_s is at
/// least min_integration_s is CameraCrossProblem's.
template <class Archive>
void Serialize(Archive* a, CameraIris* s) {
  a->Field("enabled", &s->camera->iris);
  a->Field("reference_integration_s", &s->camera->reference_integration_s,
           Check::LeftOpen(0.0, 1.0).With("(s)"));
  a->Field("min_integration_s", &s->camera->min_integration_s, Check::Positive().With("(s)"));
  a->Field("max_integration_s", &s->camera->max_integration_s, Check::Positive().With("(s)"));
  a->Field("scene_weight", &s->camera->iris_scene_weight, Check::InRange(0.0, 1.0));
  a->Field("scene_reference", &s->camera->iris_scene_reference, Check::Positive());
  a->Field("lag_s", &s->camera->iris_lag_s, Check::InRange(0.0, 10.0).With("(s)"));
  a->Field("frame_interval_s", &s->camera->iris_frame_interval_s,
           Check::LeftOpen(0.0, 10.0).With("(s)"));
  a->Field("history_sd", &s->camera->iris_history_sd,
           Check::InRange(0.0, 3.0).With("(natural log of the reading)"));
}

/// The fields of `camera.response`.
template <class Archive>
void Serialize(Archive* a, CameraResponse* s) {
  a->Field("knee", &s->camera->response_knee, Check::InRange(1.0, 255.0).With("(grey levels)"));
}

/// The fields of `camera.light`.
template <class Archive>
void Serialize(Archive* a, CameraLight* s) {
  a->Field("gradient", &s->camera->light_gradient, Check::InRange(0.0, 1.0));
  a->Field("gradient_deg", &s->camera->light_gradient_deg,
           Check::InRange(-360.0, 360.0).With("(degrees)"));
  a->Field("robot_shadow_factor", &s->camera->robot_shadow_factor, Check::InRange(0.0, 1.0));
  a->Field("robot_shadow_edge_m", &s->camera->robot_shadow_edge_m,
           Check::LeftOpen(0.0, 1.0).With("(m)"));
}

/// The fields of `camera.noise`.
template <class Archive>
void Serialize(Archive* a, CameraNoise* s) {
  a->Field("prnu_sd", &s->camera->prnu_sd, Check::InRange(0.0, 0.5));
  a->Field("temporal_sd", &s->camera->noise_sd, Check::InRange(0.0, 64.0).With("(grey levels)"));
  a->Field("seed", &s->camera->seed);
}

/// The fields of `camera.blur`.
template <class Archive>
void Serialize(Archive* a, CameraBlur* s) {
  a->Field("enabled", &s->camera->motion_blur);
  a->Field("max_subframes", &s->camera->max_subframes,
           Check::InRange(1, render::kMaxCameraSubframes));
  a->Field("max_subframe_motion_px", &s->camera->max_subframe_motion_px,
           Check::Positive().With("(pixels)"));
  a->Field("parallax_distance_m", &s->camera->parallax_distance_m, Check::Positive().With("(m)"));
}

/// The fields of `camera:` with their ranges (checked even when absent: the robot's optics may
/// come from `world.robot`); the checks between fields are CameraCrossProblem's.
template <class Archive>
void Serialize(Archive* a, CameraSection* s) {
  // ReadCameraConfig applies the model's values before this list is read, so keys beside
  // `model` override them.
  a->Enum("model", &s->camera->model, kCameraModelNames);
  a->Field("height_m", &s->robot->camera_height_m, Check::Open(0.0, 1.0).With("(m)"));
  a->Field("forward_m", &s->robot->camera_forward_m, Check::Open(-0.2, 0.2).With("(m)"));
  a->Field("fov_deg", &s->robot->camera_fov_deg, Check::LeftOpen(1.0, 120.0).With("(degrees)"));
  a->Field("pixels", &s->robot->camera_pixels, Check::InRange(8, render::kMaxCameraPixels));
  a->Field("vertical_spread_deg", &s->robot->camera_vertical_spread_deg,
           Check::LeftOpen(0.0, 30.0).With("(degrees)"));
  a->Field("output_pixels", &s->camera->output_pixels);
  a->Field("oversample", &s->camera->oversample, Check::InRange(1, render::kMaxCameraOversample));
  a->Field("rows", &s->camera->rows, Check::InRange(1, render::kMaxCameraRows));
  a->Field("fill_factor", &s->camera->fill_factor, Check::LeftOpen(0.0, 1.0));
  a->Field("grey_weights", &s->camera->grey_weights, Check::NonNegative());
  a->Field("gain", &s->camera->gain, Check::Positive());
  for (const char* key : {"renderer", "gl"}) {  // `gl` is the older name of `renderer`
    if (Archive::kWrites && std::string_view(key) == "gl") continue;
    a->Enum(key, &s->camera->gl,
            {{"auto", render::GlBackend::kAuto},
             {"osmesa", render::GlBackend::kOsMesa},
             {"egl", render::GlBackend::kEgl},
             {"raycast", render::GlBackend::kRaycast}});
  }
  CameraIris iris{s->camera};
  a->Section("iris", &iris);
  CameraNoise noise{s->camera};
  a->Section("noise", &noise);
  CameraBlur blur{s->camera};
  a->Section("blur", &blur);
  CameraResponse response{s->camera};
  a->Section("response", &response);
  CameraLight light{s->camera};
  a->Section("light", &light);
}

/// A reflectance [r, g, b] in [0, 1].
template <class Archive>
void SerializeRgb(Archive* a, const char* key, render::Rgb* c) {
  std::array<double, 3> v{c->r, c->g, c->b};
  a->Field(key, &v, Check::InRange(0.0, 1.0).With("(reflectance)"));
  *c = {v[0], v[1], v[2]};
}

/// The fields of an appearance file.
template <class Archive>
void Serialize(Archive* a, render::SceneAppearance* s) {
  SerializeRgb(a, "floor", &s->floor);
  SerializeRgb(a, "wall", &s->wall);
  SerializeRgb(a, "goal_black", &s->goal_black);
  SerializeRgb(a, "goal_blue", &s->goal_blue);
  SerializeRgb(a, "ball", &s->ball);
  SerializeRgb(a, "background", &s->background);
  a->Field("goal_starts_black", &s->goal_starts_black);
  a->Field("downward_light", &s->downward_light, Check::InRange(0.0, 1.0));
}

/// The first check between camera fields that fails: {key below `camera.`, message}, or
/// nullopt. The pixel count is a multiple of 4, the output pixels are the full count or its 1/2
/// or 1/4, the grey weights are not all zero, iris.max_integration_s >= iris.min_integration_s.
std::optional<std::pair<std::string, std::string>> CameraCrossProblem(
    const render::CameraParams& camera, const world::RobotParams& robot);

/// Checks camera and optics parameters set in code (flags, a default camera): the ranges of the
/// field lists above, then CameraCrossProblem. InputError without a line naming the key
/// ("camera.fov_deg"). A camera made from these passes render::MakeLineCamera's invariant.
void ValidateCamera(const render::CameraParams& camera, const world::RobotParams& robot);

/// Reads a `camera:` mapping (the reader of that mapping) into the sensor parameters and the
/// robot's camera fields; absent keys keep their values. Checks every field's range (absent
/// fields too: the robot's optics may come from `world.robot`) and CameraCrossProblem at the
/// key's line, and rejects unknown keys.
void ReadCameraConfig(ConfigReader& camera, render::CameraParams* params,
                      world::RobotParams* robot);

/// The resolved `camera:` section as YAML lines indented by indent spaces (every key, the model
/// first), such that ReadCameraConfig of it gives back the same parameters.
std::string CameraConfigYaml(const render::CameraParams& params, const world::RobotParams& robot,
                             int indent);

/// Reads an appearance mapping (reflectances as [r, g, b] lists in [0, 1]).
render::SceneAppearance ReadAppearance(ConfigReader& appearance);

/// Loads an appearance file (root mapping as in assets/appearance.yaml).
render::SceneAppearance LoadAppearance(const std::string& path);

}  // namespace evoball::config
