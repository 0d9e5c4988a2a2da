#include "config/render_config.h"

#include <fmt/format.h>

#include <string>

#include "core/error.h"
#include "render/factory.h"

namespace evoball::config {

void ReadCameraConfig(ConfigReader& camera, render::CameraParams* p, world::RobotParams* robot) {
  // `renderer` (osmesa, egl, raycast or auto); `gl` is its older name.
  camera.Require(!(camera.Has("renderer") && camera.Has("gl")), "gl",
                 "give camera.renderer or its older name camera.gl, not both");
  if (camera.Has("model")) {
    render::CameraModel model = p->model;
    ReadArchive a(&camera);
    a.Enum("model", &model, kCameraModelNames);
    render::ApplyCameraModel(model, p);
  }
  CameraSection fields{p, robot};
  ReadSection(camera, &fields);
  if (const auto problem = CameraCrossProblem(*p, *robot))
    FailAtPath(camera, problem->first, problem->second);  // "iris.max_integration_s" in iris
}

std::optional<std::pair<std::string, std::string>> CameraCrossProblem(const render::CameraParams& c,
                                                                      const world::RobotParams& r) {
  const int full = r.camera_pixels;
  if (full % 4 != 0)
    return std::pair<std::string, std::string>{
        "pixels",
        fmt::format("must be a multiple of 4 (for 1/2 and 1/4 sub-sampling), got {}", full)};
  if (c.output_pixels != full && c.output_pixels * 2 != full && c.output_pixels * 4 != full)
    return std::pair<std::string, std::string>{
        "output_pixels", fmt::format("must be the full count or its 1/2 or 1/4 ({}, {} or {}), "
                                     "got {}",
                                     full, full / 2, full / 4, c.output_pixels)};
  if (!(c.grey_weights[0] + c.grey_weights[1] + c.grey_weights[2] > 0.0))
    return std::pair<std::string, std::string>{"grey_weights", "must not all be zero"};
  if (!(c.max_integration_s >= c.min_integration_s))
    return std::pair<std::string, std::string>{
        "iris.max_integration_s",
        fmt::format("must be at least iris.min_integration_s ({} s), got {}", c.min_integration_s,
                    c.max_integration_s)};
  return std::nullopt;
}

void ValidateCamera(const render::CameraParams& camera, const world::RobotParams& robot) {
  render::CameraParams p = camera;
  world::RobotParams r = robot;
  const auto [key, problem] = FirstRangeProblem(CameraSection{&p, &r});
  if (!key.empty()) throw InputError("", 0, "camera." + key, problem);
  if (const auto cross = CameraCrossProblem(camera, robot))
    throw InputError("", 0, "camera." + cross->first, cross->second);
}

std::string CameraConfigYaml(const render::CameraParams& params, const world::RobotParams& robot,
                             int indent) {
  render::CameraParams p = params;
  world::RobotParams r = robot;
  CameraSection fields{&p, &r};
  WriteArchive a(indent);
  Serialize(&a, &fields);
  return a.text();
}

render::SceneAppearance ReadAppearance(ConfigReader& r) {
  render::SceneAppearance a;
  ReadSection(r, &a);
  return a;
}

render::SceneAppearance LoadAppearance(const std::string& path) {
  ConfigReader r = ConfigReader::FromFile(path);
  return ReadAppearance(r);
}

}  // namespace evoball::config
