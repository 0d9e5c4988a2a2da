#include "render/factory.h"

#include "core/error.h"
#include "render/gl_camera.h"
#include "render/raycast_camera.h"

namespace evoball::render {

bool RenderAvailable(std::string* why) { return RenderAvailable(GlBackend::kAuto, why); }

bool RenderAvailable(GlBackend backend, std::string* why) {
  std::string osmesa, egl;
  switch (backend) {
    case GlBackend::kOsMesa:
      return OsMesaAvailable(why);
    case GlBackend::kEgl:
      return EglAvailable(why);
    case GlBackend::kRaycast:
      return true;
    case GlBackend::kAuto:
      break;
  }
  if (OsMesaAvailable(&osmesa) || EglAvailable(&egl)) return true;
  if (why != nullptr) *why = osmesa + "; and " + egl;
  return false;
}

const char* GlBackendName(GlBackend backend) noexcept {
  switch (backend) {
    case GlBackend::kOsMesa:
      return "osmesa";
    case GlBackend::kEgl:
      return "egl";
    case GlBackend::kRaycast:
      return "raycast";
    case GlBackend::kAuto:
      break;
  }
  return "auto";
}

bool ParseGlBackend(const std::string& text, GlBackend* backend) noexcept {
  for (GlBackend b : {GlBackend::kAuto, GlBackend::kOsMesa, GlBackend::kEgl, GlBackend::kRaycast}) {
    if (text == GlBackendName(b)) {
      *backend = b;
      return true;
    }
  }
  return false;
}

std::unique_ptr<LineCamera> MakeLineCamera(const CameraParams& camera,
                                           const world::WorldParams& world,
                                           const SceneAppearance& appearance) {
  const int full = world.robot.camera_pixels;
  EVOBALL_CHECK(full >= 8 && full <= kMaxCameraPixels && full % 4 == 0 &&
                    (camera.output_pixels == full || camera.output_pixels * 2 == full ||
                     camera.output_pixels * 4 == full),
                "camera pixels unchecked (config::ValidateCamera)");
  EVOBALL_CHECK(camera.oversample >= 1 && camera.oversample <= kMaxCameraOversample &&
                    camera.rows >= 1 && camera.rows <= kMaxCameraRows &&
                    camera.max_subframes >= 1 && camera.max_subframes <= kMaxCameraSubframes,
                "camera sampling unchecked (config::ValidateCamera)");
  EVOBALL_CHECK(world.robot.camera_fov_deg > 0.0 && world.robot.camera_fov_deg < 180.0,
                "camera field of view unchecked (config::ValidateCamera)");
  switch (camera.gl) {
    case GlBackend::kOsMesa:
      return MakeOsMesaCamera(camera, world, appearance);
    case GlBackend::kEgl:
      return MakeEglCamera(camera, world, appearance);
    case GlBackend::kRaycast:
      return MakeRaycastCamera(camera, world, appearance);
    case GlBackend::kAuto:
      break;
  }
  std::string osmesa, egl;
  if (OsMesaAvailable(&osmesa)) return MakeOsMesaCamera(camera, world, appearance);
  if (EglAvailable(&egl)) return MakeEglCamera(camera, world, appearance);
  throw RenderUnavailable(osmesa + "; and " + egl);
}

}  // namespace evoball::render
