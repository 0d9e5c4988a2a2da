#pragma once
/// @file The K213 line camera (thesis 4.1.1, 4.2, 5.4, 8.6.1) as an interface: a TSL213 line of
/// grey pixels rendered off-screen from the world geometry, with the vertical point spread, the
/// iris, per-pixel response non-uniformity, temporal noise, motion blur over the integration
/// window and the K213's 32- and 16-pixel sub-sampling. No GL header here: implementations live
/// in render/*.cc and come from render/factory.h. docs/camera.md describes every parameter.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "world/backend.h"
#include "world/params.h"

namespace evoball::render {

/// A linear RGB reflectance (albedo), each channel in [0, 1].
struct Rgb {
  double r = 0.0;  ///< red reflectance, [0, 1]
  double g = 0.0;  ///< green reflectance, [0, 1]
  double b = 0.0;  ///< blue reflectance, [0, 1]
};

/// What the scene looks like: reflectances of every surface and the light (assets/appearance.yaml).
struct SceneAppearance {
  Rgb floor{0.55, 0.55, 0.50};       ///< the pitch surface
  Rgb wall{0.06, 0.20, 0.09};        ///< dark green sight screens
  Rgb goal_black{0.03, 0.03, 0.03};  ///< black goal stripes (darker than the walls)
  Rgb goal_blue{0.05, 0.12, 0.45};   ///< blue goal stripes (lighter than the walls)
  Rgb ball{0.80, 0.90, 0.15};        ///< fluorescent yellow tennis ball
  Rgb background{0.35, 0.35, 0.35};  ///< the room seen over the walls (radiance at unit light)
  /// The goal's first stripe (at the low-y edge of the goal) is black when true, else blue.
  bool goal_starts_black = true;
  /// Share of the overhead light reaching a surface that faces straight down (light bounced off
  /// the floor and room), [0, 1]; a surface facing up gets 1, a vertical one the mean.
  double downward_light = 0.15;
};

/// A shaded patch of the pitch (thesis 6.4: "intermittently shading the Khepera/ball/goal"): a
/// vertical cylinder over a disc of the floor plane inside which the light is scaled.
struct ShadedPatch {
  Vec2 centre{0.0, 0.0};  ///< disc centre on the floor plane, m
  double radius_m = 0.1;  ///< disc radius, m
  double factor = 0.5;    ///< light scale inside the disc, [0, 1]
  double edge_m = 0.02;   ///< width of the linear penumbra outside the radius, m
};

/// The light for one frame: a global level, shaded patches (thesis 6.4) and a linear gradient
/// across the floor plane.
struct Lighting {
  double level = 1.0;                ///< global light level, 1 = the room's normal lighting
  std::vector<ShadedPatch> patches;  ///< shaded regions (may be empty)
  /// Relative change of the light per metre along the floor plane (x, y), 1/m; the factor at a
  /// point p is max(0, 1 + gradient_per_m . (p - gradient_origin)).
  Vec2 gradient_per_m{0.0, 0.0};
  Vec2 gradient_origin{0.0, 0.0};  ///< where the gradient's factor is 1, m

  /// True when the light is the same everywhere (no patches, no gradient).
  bool Uniform() const noexcept {
    return patches.empty() && gradient_per_m.x() == 0.0 && gradient_per_m.y() == 0.0;
  }
};

/// Which renderer draws the camera (config key `camera.renderer`, or its older name
/// `camera.gl`): one of the two off-screen GL implementations, or the ray caster.
enum class GlBackend : std::uint8_t {
  kAuto = 0,     ///< OSMesa when libOSMesa loads, else EGL surfaceless
  kOsMesa = 1,   ///< OSMesa (libOSMesa.so.8; removed from Mesa 25.1)
  kEgl = 2,      ///< EGL surfaceless (EGL_MESA_platform_surfaceless, libEGL.so.1 + libegl-mesa0)
  kRaycast = 3,  ///< analytic ray caster of the same scene and optics (no GL; docs/camera.md)
};

/// The camera's model (config key `camera.model`): a named set of defaults for the sensor
/// parameters below (render::ApplyCameraModel); keys given beside it override them.
enum class CameraModel : std::uint8_t {
  kIdealised = 0,   ///< the default: iris without lag over a wide range, linear, even light
  kThesisK213 = 1,  ///< the K213 as the thesis describes it (docs/camera.md, "thesis_k213")
};

/// The most pixels a line camera has (world::RobotParams::camera_pixels).
inline constexpr int kMaxCameraPixels = 1024;
/// The most sample rows a line camera has (CameraParams::rows).
inline constexpr int kMaxCameraRows = 64;
/// The most samples per pixel along the line (CameraParams::oversample).
inline constexpr int kMaxCameraOversample = 16;
/// The most sub-frames of one blurred frame (CameraParams::max_subframes).
inline constexpr int kMaxCameraSubframes = 64;

/// Sensor-side parameters (the optics' geometry is in world::RobotParams: camera_height_m,
/// camera_forward_m, camera_fov_deg, camera_pixels, camera_vertical_spread_deg).
struct CameraParams {
  int oversample = 2;         ///< rendered columns per pixel (horizontal aperture integration)
  int rows = 8;               ///< rendered rows over +-vertical spread (vertical point spread)
  double fill_factor = 0.96;  ///< TSL213 pixel width / pitch (120 um / 125 um)
  /// Grey response to linear RGB (estimate for a silicon line sensor; they need not sum to 1).
  std::array<double, 3> grey_weights{0.35, 0.40, 0.25};
  double gain = 3.0;  ///< grey level per unit irradiance at the reference exposure, x255

  bool iris = true;  ///< the K213 iris (false: fixed integration time, for ablations)
  double reference_integration_s = 0.05;  ///< integration time at the reference light, s
  double min_integration_s = 0.005;       ///< shortest integration the iris selects, s
  double max_integration_s = 0.2;         ///< longest integration the iris selects, s
  /// Share of the light sensor's reading that comes from the scene in view (the rest is the
  /// room light at the turret), [0, 1].
  double iris_scene_weight = 0.5;
  /// Mean unit-light irradiance of a typical view, the scene term's reference.
  double iris_scene_reference = 0.08;
  /// Time constant of the iris's adaptation, s (0: none, it follows the scene at once).
  double iris_lag_s = 0.0;
  /// Time between the view the iris last adapted to and this frame, s.
  double iris_frame_interval_s = 0.2;
  /// Spread of the light-sensor reading between that earlier view and this one, standard
  /// deviation of its natural log (0: the same reading, so the lag changes nothing).
  double iris_history_sd = 0.0;

  /// Grey level above which the response saturates softly towards 255 (255: linear up to a hard
  /// clip, the idealised response).
  double response_knee = 255.0;

  /// Light gradient across the pitch: relative light change from one end of the pitch length to
  /// the other (0: even light), e.g. 0.2 = 20% brighter at x = length than at x = 0.
  double light_gradient = 0.0;
  /// Direction of the gradient, degrees counter-clockwise from the pitch's +x axis.
  double light_gradient_deg = 0.0;
  /// Light scale at the rim of the robot's own shadow on the floor (1: no shadow), [0, 1].
  double robot_shadow_factor = 1.0;
  /// Width of the shadow's penumbra beyond the robot's rim, m.
  double robot_shadow_edge_m = 0.06;

  double prnu_sd = 0.03;     ///< per-pixel gain non-uniformity, relative standard deviation
  double noise_sd = 1.0;     ///< temporal noise, grey levels (standard deviation)
  std::uint64_t seed = 213;  ///< camera seed: fixes the per-pixel non-uniformity

  bool motion_blur = true;              ///< integrate sub-frames over the window when moving
  int max_subframes = 64;               ///< upper limit of sub-frames per frame
  double max_subframe_motion_px = 1.0;  ///< view motion allowed between sub-frames, pixels
  double parallax_distance_m = 0.15;    ///< nearest scene depth assumed for translation motion, m

  int output_pixels = 64;  ///< 64, or the K213's sub-sampled 32 or 16 (every 2nd / 4th pixel)

  GlBackend gl = GlBackend::kAuto;  ///< renderer (the GL ones give the same images)

  CameraModel model = CameraModel::kIdealised;  ///< the named defaults these values started from
};

/// One image from the camera.
struct Frame {
  std::vector<std::uint8_t> pixels;  ///< grey levels, 0 black; pixel 0 leftmost (+fov/2)
  std::vector<double> irradiance;    ///< full-resolution unit-light irradiance (before response)
  double integration_s = 0.0;        ///< integration time used, s
  double light_sensor = 0.0;         ///< the ambient light sensor's reading, 1 = reference
  int subframes = 1;                 ///< sub-frames integrated
};

/// The objects a coverage query can isolate.
enum class SceneObject : std::uint8_t {
  kBall = 0,  ///< the ball alone
  kGoal = 1,  ///< the striped goal region alone
};

/// The rendered line camera. One instance per thread (a GL one owns a GL context); never shared.
class LineCamera {
 public:
  virtual ~LineCamera() = default;

  /// A still frame from a robot pose; ball may be null. rng drives temporal noise.
  virtual void Render(const Pose2& robot, const Vec2* ball, const Lighting& lighting, Rng& rng,
                      Frame* out) noexcept = 0;

  /// A frame read out at the last substep, integrated over the window before it along the
  /// substep poses (interpolated, jittered sub-frame times from rng). substeps must be sorted by
  /// time and non-empty.
  virtual void RenderMotion(std::span<const world::Substep> substeps, bool has_ball,
                            const Lighting& lighting, Rng& rng, Frame* out) noexcept = 0;

  /// Fraction of each full-resolution pixel covered by one object drawn alone (no occlusion,
  /// no light), over a vertical field of +-half_height_deg: a geometry check against
  /// world::ComputeView.
  virtual void Coverage(const Pose2& robot, const Vec2* ball, SceneObject object,
                        double half_height_deg, std::vector<double>* out) noexcept = 0;

  /// Full-resolution pixel count (world::RobotParams::camera_pixels).
  virtual int full_pixels() const noexcept = 0;
  /// The parameters this camera was made with.
  virtual const CameraParams& params() const noexcept = 0;
  /// The implementation's name ("osmesa", "egl" or "raycast").
  virtual const char* name() const noexcept = 0;
};

/// Continuous horizontal pixel coordinate (0 at the left image edge, full_pixels at the right)
/// of a camera-frame angle in degrees (+ left), for a pinhole line camera.
double PixelOfAngle(double angle_deg, double fov_deg, int pixels) noexcept;

/// Substeps of a robot spinning in place at spin_dps (counter-clockwise positive) over one
/// control step of step_s, ending at end; count >= 2 poses evenly spaced from t = 0 to step_s.
std::vector<world::Substep> SpinSubsteps(const Pose2& end, const Vec2& ball, double spin_dps,
                                         double step_s, int count);

/// Index of the full-resolution pixel that sub-sampled pixel i reads (the centre-most pixel of
/// its group of full/output pixels).
inline int SubsampledSource(int i, int full_pixels, int output_pixels) noexcept {
  const int k = full_pixels / output_pixels;
  return i * k + k / 2;
}

}  // namespace evoball::render
