#include "config/render_config.h"

#include <string>
#include <vector>

#include "core/error.h"
#include "render/factory.h"

namespace evoball::config {

namespace {

void ReadRgb(ConfigReader& r, const char* key, render::Rgb* rgb) {
  if (!r.Has(key)) {
    std::vector<double> unused;
    r.Read(key, &unused);  // marks the key known
    return;
  }
  std::vector<double> v;
  r.Read(key, &v);
  r.Require(v.size() == 3, key, "expected [r, g, b]");
  for (double c : v) r.Require(c >= 0.0 && c <= 1.0, key, "reflectances must be in [0, 1]");
  *rgb = {v[0], v[1], v[2]};
}

}  // namespace

void ReadCameraConfig(ConfigReader& camera, render::CameraParams* p, world::RobotParams* robot) {
  camera.Read("height_m", &robot->camera_height_m);
  camera.Read("forward_m", &robot->camera_forward_m);
  camera.Read("fov_deg", &robot->camera_fov_deg);
  camera.Read("pixels", &robot->camera_pixels);
  camera.Read("vertical_spread_deg", &robot->camera_vertical_spread_deg);
  camera.Read("output_pixels", &p->output_pixels);
  camera.Read("oversample", &p->oversample);
  camera.Read("rows", &p->rows);
  camera.Read("fill_factor", &p->fill_factor);
  if (camera.Has("grey_weights")) {
    std::vector<double> w;
    camera.Read("grey_weights", &w);
    camera.Require(w.size() == 3, "grey_weights", "expected [r, g, b] weights");
    p->grey_weights = {w[0], w[1], w[2]};
  } else {
    std::vector<double> unused;
    camera.Read("grey_weights", &unused);
  }
  camera.Read("gain", &p->gain);
  // `renderer` (osmesa, egl, raycast or auto); `gl` is its older name.
  const char* renderer_key = camera.Has("renderer") ? "renderer" : "gl";
  camera.Require(!(camera.Has("renderer") && camera.Has("gl")), "gl",
                 "give camera.renderer or its older name camera.gl, not both");
  std::string renderer = render::GlBackendName(p->gl);
  camera.Read("gl", &renderer);
  camera.Read("renderer", &renderer);
  camera.Require(render::ParseGlBackend(renderer, &p->gl), renderer_key,
                 "expected osmesa, egl, raycast or auto, got '" + renderer + "'");
  ConfigReader iris = camera.Child("iris");
  iris.Read("enabled", &p->iris);
  iris.Read("reference_integration_s", &p->reference_integration_s);
  iris.Read("min_integration_s", &p->min_integration_s);
  iris.Read("max_integration_s", &p->max_integration_s);
  iris.Read("scene_weight", &p->iris_scene_weight);
  iris.Read("scene_reference", &p->iris_scene_reference);
  ConfigReader noise = camera.Child("noise");
  noise.Read("prnu_sd", &p->prnu_sd);
  noise.Read("temporal_sd", &p->noise_sd);
  noise.Read("seed", &p->seed);
  ConfigReader blur = camera.Child("blur");
  blur.Read("enabled", &p->motion_blur);
  blur.Read("max_subframes", &p->max_subframes);
  blur.Read("max_subframe_motion_px", &p->max_subframe_motion_px);
  blur.Read("parallax_distance_m", &p->parallax_distance_m);
  iris.Finish();
  noise.Finish();
  blur.Finish();
  camera.Finish();
  try {
    render::ValidateCamera(*p, *robot);
  } catch (const InputError& e) {
    // point at the offending key's line: "iris.min_integration_s" lives in the iris mapping.
    const std::string& key = e.key();
    const auto dot = key.find('.');
    if (dot == std::string::npos) camera.Fail(key, e.message());
    const std::string section = key.substr(0, dot), leaf = key.substr(dot + 1);
    ConfigReader& child = section == "iris" ? iris : section == "noise" ? noise : blur;
    child.Fail(leaf, e.message());
  }
}

render::SceneAppearance ReadAppearance(ConfigReader& r) {
  render::SceneAppearance a;
  ReadRgb(r, "floor", &a.floor);
  ReadRgb(r, "wall", &a.wall);
  ReadRgb(r, "goal_black", &a.goal_black);
  ReadRgb(r, "goal_blue", &a.goal_blue);
  ReadRgb(r, "ball", &a.ball);
  ReadRgb(r, "background", &a.background);
  r.Read("goal_starts_black", &a.goal_starts_black);
  r.ReadInRange("downward_light", &a.downward_light, 0.0, 1.0);
  r.Finish();
  return a;
}

render::SceneAppearance LoadAppearance(const std::string& path) {
  ConfigReader r = ConfigReader::FromFile(path);
  return ReadAppearance(r);
}

}  // namespace evoball::config
