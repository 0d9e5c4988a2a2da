#pragma once
/// @file Making line cameras. Two off-screen GL implementations draw the same images: OSMesa
/// and EGL surfaceless (CameraParams::gl; auto = OSMesa when present, else EGL); a third
/// renderer, the ray caster (raycast), computes the same scene without GL. Both GL libraries
/// are loaded at run time (dlopen), so a machine without them gets a clear RenderUnavailable
/// message rather than a loader failure, and every GL entry point comes from the loaded library
/// (never from a libGL that would do nothing).

#include <memory>
#include <stdexcept>
#include <string>

#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::render {

/// No off-screen GL context can be made (library missing, context creation failed); what()
/// says what to install.
class RenderUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Sets the iris range and lag, the response curve, the fixed-pattern gain and the light across
/// the pitch to the named model's values (docs/camera.md gives each value and its source) and
/// records the model; every other field is left as it is.
void ApplyCameraModel(CameraModel model, CameraParams* camera);

/// A camera with its own GL context of kind camera.gl, made and warmed up here (the first frame
/// compiles llvmpipe's shaders, ~35 ms). Precondition: config::ValidateCamera accepts camera and
/// world.robot (every config and flag path checks them there); the sizes the renderer relies on
/// are checked again as an invariant (InvariantError). Throws RenderUnavailable when no context
/// can be made (auto: when neither OSMesa nor EGL works). The
/// libraries are $EVOBALL_OSMESA_LIBRARY or libOSMesa.so.8, $EVOBALL_EGL_LIBRARY or libEGL.so.1.
std::unique_ptr<LineCamera> MakeLineCamera(const CameraParams& camera,
                                           const world::WorldParams& world,
                                           const SceneAppearance& appearance);

/// True when a camera of the default kind (auto: OSMesa or EGL) can be made here; otherwise *why
/// (if given) says what to install.
bool RenderAvailable(std::string* why = nullptr);

/// True when a camera of the given kind can be made here; otherwise *why says what to install.
bool RenderAvailable(GlBackend backend, std::string* why);

/// The config spelling of a backend: "auto", "osmesa", "egl" or "raycast".
const char* GlBackendName(GlBackend backend) noexcept;

/// Parses "auto", "osmesa", "egl" or "raycast"; false for anything else.
bool ParseGlBackend(const std::string& text, GlBackend* backend) noexcept;

}  // namespace evoball::render
