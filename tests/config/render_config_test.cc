// The camera config section and the appearance file.

#include "config/render_config.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "io/image_io.h"
#include "render/factory.h"

namespace evoball::config {
namespace {

InputError CameraError(const std::string& yaml) {
  ConfigReader root = ConfigReader::FromString(yaml, "cam.yaml");
  ConfigReader camera = root.Child("camera");
  render::CameraParams p;
  world::RobotParams robot;
  try {
    ReadCameraConfig(camera, &p, &robot);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return InputError("none");
}

TEST(RenderConfig, ReadsEveryKey) {
  ConfigReader root = ConfigReader::FromString(R"(camera:
  height_m: 0.07
  forward_m: 0.012
  fov_deg: 40
  pixels: 64
  vertical_spread_deg: 3
  output_pixels: 32
  oversample: 2
  rows: 6
  fill_factor: 0.9
  grey_weights: [0.3, 0.3, 0.4]
  gain: 2.5
  gl: egl
  iris: {enabled: false, reference_integration_s: 0.04, min_integration_s: 0.002,
         max_integration_s: 0.1, scene_weight: 0.25, scene_reference: 0.1}
  noise: {prnu_sd: 0.01, temporal_sd: 2, seed: 9}
  blur: {enabled: false, max_subframes: 16, max_subframe_motion_px: 2, parallax_distance_m: 0.2}
)",
                                               "cam.yaml");
  ConfigReader camera = root.Child("camera");
  render::CameraParams p;
  world::RobotParams robot;
  ReadCameraConfig(camera, &p, &robot);
  EXPECT_EQ(robot.camera_height_m, 0.07);
  EXPECT_EQ(robot.camera_forward_m, 0.012);
  EXPECT_EQ(robot.camera_fov_deg, 40.0);
  EXPECT_EQ(robot.camera_vertical_spread_deg, 3.0);
  EXPECT_EQ(p.output_pixels, 32);
  EXPECT_EQ(p.oversample, 2);
  EXPECT_EQ(p.rows, 6);
  EXPECT_EQ(p.fill_factor, 0.9);
  EXPECT_EQ(p.grey_weights[2], 0.4);
  EXPECT_EQ(p.gain, 2.5);
  EXPECT_EQ(p.gl, render::GlBackend::kEgl);
  EXPECT_FALSE(p.iris);
  EXPECT_EQ(p.reference_integration_s, 0.04);
  EXPECT_EQ(p.min_integration_s, 0.002);
  EXPECT_EQ(p.max_integration_s, 0.1);
  EXPECT_EQ(p.iris_scene_weight, 0.25);
  EXPECT_EQ(p.iris_scene_reference, 0.1);
  EXPECT_EQ(p.prnu_sd, 0.01);
  EXPECT_EQ(p.noise_sd, 2.0);
  EXPECT_EQ(p.seed, 9u);
  EXPECT_FALSE(p.motion_blur);
  EXPECT_EQ(p.max_subframes, 16);
  EXPECT_EQ(p.max_subframe_motion_px, 2.0);
  EXPECT_EQ(p.parallax_distance_m, 0.2);
}

TEST(RenderConfig, OutOfRangeNamesKeyAndLine) {
  InputError e = CameraError("camera:\n  pixels: 64\n  fov_deg: 200\n");
  EXPECT_EQ(e.key(), "camera.fov_deg");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.file(), "cam.yaml");
  e = CameraError("camera:\n  pixels: 6\n");
  EXPECT_EQ(e.key(), "camera.pixels");
  EXPECT_EQ(e.line(), 2);
  e = CameraError("camera:\n  output_pixels: 20\n");
  EXPECT_EQ(e.key(), "camera.output_pixels");
  e = CameraError("camera:\n  iris:\n    min_integration_s: 0.5\n    max_integration_s: 0.1\n");
  EXPECT_EQ(e.key(), "camera.iris.max_integration_s");
  EXPECT_EQ(e.line(), 4);
  e = CameraError("camera:\n  blur:\n    max_subframes: 0\n");
  EXPECT_EQ(e.key(), "camera.blur.max_subframes");
  e = CameraError("camera:\n  fov_deg: 36\n  gl: opengl\n");
  EXPECT_EQ(e.key(), "camera.gl");
  EXPECT_EQ(e.line(), 3);
}

TEST(RenderConfig, RangesAreTheFieldListsWithTheArchivesWording) {
  InputError e = CameraError("camera:\n  fov_deg: 200\n");
  EXPECT_EQ(e.message(), "must be in (1, 120], got 200 (degrees)");
  e = CameraError("camera:\n  noise:\n    temporal_sd: 65\n");
  EXPECT_EQ(e.key(), "camera.noise.temporal_sd");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.message(), "must be in [0, 64], got 65 (grey levels)");
  e = CameraError("camera:\n  grey_weights: [0.2, -0.1, 0.3]\n");
  EXPECT_EQ(e.key(), "camera.grey_weights");
  EXPECT_EQ(e.message(), "item 1: must be >= 0, got -0.1");
  e = CameraError("camera:\n  grey_weights: [0, 0, 0]\n");
  EXPECT_EQ(e.message(), "must not all be zero");
  EXPECT_EQ(e.line(), 2);
  e = CameraError("camera:\n  pixels: 62\n");
  EXPECT_EQ(e.key(), "camera.pixels");
  EXPECT_EQ(e.message(), "must be a multiple of 4 (for 1/2 and 1/4 sub-sampling), got 62");
  e = CameraError("camera:\n  light:\n    robot_shadow_edge_m: 0\n");
  EXPECT_EQ(e.key(), "camera.light.robot_shadow_edge_m");
  EXPECT_EQ(e.line(), 3);
}

TEST(RenderConfig, ValidateCameraChecksValuesSetInCode) {
  render::CameraParams c;
  world::RobotParams r;
  EXPECT_NO_THROW(ValidateCamera(c, r));
  render::ApplyCameraModel(render::CameraModel::kThesisK213, &c);
  EXPECT_NO_THROW(ValidateCamera(c, r)) << "the thesis model's values are in range";
  const auto error = [](const render::CameraParams& camera, const world::RobotParams& robot) {
    try {
      ValidateCamera(camera, robot);
    } catch (const InputError& e) {
      return std::string(e.key()) + ": " + e.message();
    }
    return std::string("no error");
  };
  r.camera_fov_deg = 0.0;
  EXPECT_EQ(error(c, r), "camera.fov_deg: must be in (1, 120], got 0 (degrees)");
  r = {};
  c = {};
  c.output_pixels = 24;
  EXPECT_EQ(
      error(c, r),
      "camera.output_pixels: must be the full count or its 1/2 or 1/4 (64, 32 or 16), got 24");
  c = {};
  c.iris_lag_s = 11.0;
  EXPECT_EQ(error(c, r), "camera.iris.lag_s: must be in [0, 10], got 11 (s)");
  c = {};
  c.grey_weights[2] = -1.0;
  EXPECT_EQ(error(c, r), "camera.grey_weights: item 2: must be >= 0, got -1");
  c = {};
  c.max_integration_s = 0.5 * c.min_integration_s;
  EXPECT_EQ(error(c, r).rfind("camera.iris.max_integration_s: must be at least", 0), 0u)
      << error(c, r);
}

TEST(RenderConfig, OpticsSetOutsideTheCameraSectionAreCheckedWhenItIsRead) {
  // `world.robot.camera_fov_deg` accepts (0, 180); the camera accepts (1, 120]
  ConfigReader root = ConfigReader::FromString("camera:\n  gain: 1\n", "cam.yaml");
  ConfigReader camera = root.Child("camera");
  render::CameraParams p;
  world::RobotParams robot;
  robot.camera_fov_deg = 150.0;
  try {
    ReadCameraConfig(camera, &p, &robot);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "camera.fov_deg");
    EXPECT_EQ(e.file(), "cam.yaml");
    EXPECT_EQ(e.message(), "must be in (1, 120], got 150 (degrees)");
  }
}

TEST(RenderConfig, RendererKeyPicksTheRayCasterAndGlIsItsOlderName) {
  for (const char* key : {"renderer", "gl"}) {
    ConfigReader root =
        ConfigReader::FromString(std::string("camera:\n  ") + key + ": raycast\n", "cam.yaml");
    ConfigReader camera = root.Child("camera");
    render::CameraParams p;
    world::RobotParams robot;
    ReadCameraConfig(camera, &p, &robot);
    EXPECT_EQ(p.gl, render::GlBackend::kRaycast) << key;
  }
  InputError e = CameraError("camera:\n  renderer: opengl\n");
  EXPECT_EQ(e.key(), "camera.renderer");
  e = CameraError("camera:\n  renderer: raycast\n  gl: osmesa\n");
  EXPECT_EQ(e.key(), "camera.gl");
}

TEST(RenderConfig, UnknownKeysAreErrors) {
  InputError e = CameraError("camera:\n  fov_degs: 36\n");
  EXPECT_EQ(e.key(), "camera.fov_degs");
  e = CameraError("camera:\n  iris:\n    enable: false\n");
  EXPECT_EQ(e.key(), "camera.iris.enable");
}

TEST(RenderConfig, ThesisModelSetsItsDefaultsAndKeysBesideItOverride) {
  ConfigReader root = ConfigReader::FromString(R"(camera:
  iris: {lag_s: 0.3}
  model: thesis_k213
  light: {gradient: 0.1, gradient_deg: 45, robot_shadow_edge_m: 0.05}
  response: {knee: 200}
)",
                                               "cam.yaml");
  ConfigReader camera = root.Child("camera");
  render::CameraParams p;
  world::RobotParams robot;
  ReadCameraConfig(camera, &p, &robot);
  render::CameraParams k213;
  render::ApplyCameraModel(render::CameraModel::kThesisK213, &k213);
  EXPECT_EQ(p.model, render::CameraModel::kThesisK213);
  EXPECT_EQ(p.iris_lag_s, 0.3);  // given, whatever its place in the mapping
  EXPECT_EQ(p.light_gradient, 0.1);
  EXPECT_EQ(p.light_gradient_deg, 45.0);
  EXPECT_EQ(p.robot_shadow_edge_m, 0.05);
  EXPECT_EQ(p.response_knee, 200.0);
  EXPECT_EQ(p.iris_history_sd, k213.iris_history_sd);  // from the model
  EXPECT_EQ(p.min_integration_s, k213.min_integration_s);
  EXPECT_EQ(p.max_integration_s, k213.max_integration_s);
  EXPECT_EQ(p.prnu_sd, k213.prnu_sd);
  EXPECT_EQ(p.robot_shadow_factor, k213.robot_shadow_factor);

  // idealised is the default: naming it changes nothing
  ConfigReader root2 = ConfigReader::FromString("camera:\n  model: idealised\n", "cam.yaml");
  ConfigReader camera2 = root2.Child("camera");
  render::CameraParams q;
  ReadCameraConfig(camera2, &q, &robot);
  const render::CameraParams def;
  EXPECT_EQ(q.model, def.model);
  EXPECT_EQ(q.iris_lag_s, def.iris_lag_s);
  EXPECT_EQ(q.response_knee, def.response_knee);
  EXPECT_EQ(q.prnu_sd, def.prnu_sd);
  EXPECT_EQ(q.min_integration_s, def.min_integration_s);

  InputError e = CameraError("camera:\n  model: k213\n");
  EXPECT_EQ(e.key(), "camera.model");
  EXPECT_EQ(e.line(), 2);
  e = CameraError("camera:\n  response:\n    knee: 300\n");
  EXPECT_EQ(e.key(), "camera.response.knee");
  EXPECT_EQ(e.line(), 3);
  e = CameraError("camera:\n  light:\n    robot_shadow_factor: 1.5\n");
  EXPECT_EQ(e.key(), "camera.light.robot_shadow_factor");
  e = CameraError("camera:\n  iris:\n    history_sd: -1\n");
  EXPECT_EQ(e.key(), "camera.iris.history_sd");
}

TEST(RenderConfig, WrittenSectionReadsBackToTheSameParameters) {
  render::CameraParams p;
  render::ApplyCameraModel(render::CameraModel::kThesisK213, &p);
  p.gain = 2.75;
  p.gl = render::GlBackend::kRaycast;
  p.light_gradient_deg = 30.0;
  world::RobotParams robot;
  robot.camera_fov_deg = 38.5;
  const std::string yaml = "camera:\n" + CameraConfigYaml(p, robot, 2);
  ConfigReader root = ConfigReader::FromString(yaml, "written.yaml");
  ConfigReader camera = root.Child("camera");
  render::CameraParams q;
  world::RobotParams robot2;
  ReadCameraConfig(camera, &q, &robot2);
  EXPECT_EQ(CameraConfigYaml(q, robot2, 2), CameraConfigYaml(p, robot, 2)) << yaml;
  EXPECT_EQ(q.model, render::CameraModel::kThesisK213);
  EXPECT_EQ(q.gain, 2.75);
  EXPECT_EQ(q.gl, render::GlBackend::kRaycast);
  EXPECT_EQ(q.iris_history_sd, p.iris_history_sd);
  EXPECT_EQ(robot2.camera_fov_deg, 38.5);
  EXPECT_NE(yaml.find("model: thesis_k213"), std::string::npos);
  EXPECT_EQ(yaml.find("  gl:"), std::string::npos);  // the older name is not written
}

TEST(RenderConfig, ShippedAppearanceLoadsWithTheThesisOrderings) {
  const std::string path = std::string(EVOBALL_SOURCE_DIR) + "/" + kDefaultAppearancePath;
  const render::SceneAppearance a = LoadAppearance(path);
  render::CameraParams c;
  auto grey = [&](const render::Rgb& x) {
    return c.grey_weights[0] * x.r + c.grey_weights[1] * x.g + c.grey_weights[2] * x.b;
  };
  // section 4.3: black darker than the walls, blue lighter; the ball the brightest.
  EXPECT_LT(grey(a.goal_black), grey(a.wall));
  EXPECT_GT(grey(a.goal_blue), grey(a.wall));
  EXPECT_GT(grey(a.ball), grey(a.goal_blue));
}

TEST(RenderConfig, AppearanceRejectsBadReflectance) {
  ConfigReader r = ConfigReader::FromString("wall: [0.1, 1.5, 0.1]\n", "app.yaml");
  try {
    ReadAppearance(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wall");
    EXPECT_EQ(e.line(), 1);
  }
  ConfigReader r2 = ConfigReader::FromString("ball: [0.1, 0.5]\n", "app.yaml");
  EXPECT_THROW(ReadAppearance(r2), InputError);
}

TEST(ImageIo, CsvAndPngOfAStrip) {
  const std::uint8_t px[4] = {0, 10, 200, 255};
  EXPECT_EQ(io::StripCsv(px), "pixel,value\n0,0\n1,10\n2,200\n3,255\n");
  const std::string png = io::EncodeStripPng(px, 3, 2);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(io::CsvPathFor("out/strip.png"), "out/strip.csv");
  EXPECT_EQ(io::CsvPathFor("strip"), "strip.csv");
}

TEST(ImageIo, UnwritableOutputIsAnInputError) {
  const std::uint8_t px[2] = {1, 2};
  EXPECT_THROW(io::WriteStrip("/nonexistent-dir/x/strip.png", px, 2, 2), InputError);
}

}  // namespace
}  // namespace evoball::config
