#pragma once
/// @file The GL-free half of the camera: optics weights (horizontal aperture, vertical point
/// spread), interpolation along substeps, shaded patches, the iris and the sensor response.
/// Shared by every LineCamera implementation and tested on its own.

#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "render/line_camera.h"
#include "world/backend_types.h"
#include "world/params.h"

namespace evoball::render {

/// The rendered sample grid and how samples integrate into pixels.
struct Optics {
  int pixels = 64;                    ///< full-resolution pixels
  int columns = 256;                  ///< rendered columns (pixels x oversample)
  int rows = 8;                       ///< rendered rows
  double tan_half_h = 0.0;            ///< tan of half the horizontal field of view
  double tan_half_v = 0.0;            ///< tan of the vertical spread's half-width
  std::vector<double> row_weight;     ///< vertical point-spread weight of each row, sums to 1
  std::vector<int> column_pixel;      ///< pixel of each rendered column
  std::vector<double> column_weight;  ///< aperture weight of each column, sums to 1 per pixel
  std::vector<double> column_tan;     ///< tan of each column centre's angle (+ right)
  std::vector<double> row_tan;        ///< tan of each row centre's elevation (+ up)
};

/// Builds the sample grid for a camera (validated parameters).
Optics MakeOptics(const CameraParams& camera, const world::RobotParams& robot);

/// Where the camera is and which way it looks.
struct CameraPlacement {
  Vec3 position{0.0, 0.0, 0.0};  ///< optical centre, m
  double yaw = 0.0;              ///< viewing direction, rad (counter-clockwise from +x)
  double cos_yaw = 1.0;          ///< std::cos(yaw)
  double sin_yaw = 0.0;          ///< std::sin(yaw)
};

/// The camera for a robot pose (camera_forward_m ahead of the axis, camera_height_m up), with the
/// cosine and sine of its yaw.
CameraPlacement PlaceCamera(const world::RobotParams& robot, const Pose2& pose) noexcept;

/// The ball as a camera sees it: the tangent circle of the visible cap, on which both cameras
/// draw the ball's impostor disc.
struct BallDisc {
  Vec3 centre{0.0, 0.0, 0.0};       ///< ball centre, m
  Vec3 axis{0.0, 0.0, 0.0};         ///< unit vector from the ball centre to the camera
  Vec3 e1{0.0, 0.0, 0.0};           ///< unit vector in the disc, horizontal unless looking down
  Vec3 e2{0.0, 0.0, 0.0};           ///< unit vector in the disc, axis x e1
  Vec3 disc_centre{0.0, 0.0, 0.0};  ///< centre of the tangent circle, m (r^2/d towards the camera)
  double disc_radius = 0.0;         ///< radius of the tangent circle, m (r sqrt(1 - (r/d)^2))
  double cap = 0.0;                 ///< polar angle of the visible cap's rim, rad (acos(r/d))
};

/// The disc of a ball of radius_m on the floor at ball_xy seen from cam; false when it is culled:
/// the camera inside it, the ball beyond the horizontal half-field atan(tan_half_h) + 2 deg, or
/// (tan_v >= 0 only) beyond the vertical band atan(tan_v) + 0.5 deg.
bool SeeBallDisc(const CameraPlacement& cam, const Vec2& ball_xy, double radius_m,
                 double tan_half_h, double tan_v, BallDisc* disc) noexcept;
/// SeeBallDisc with the half-fields' angles given too, rad: half_h_rad = atan(tan_half_h) and
/// half_v_rad = atan(tan_v) (unused when tan_v < 0); the same result, two atan calls fewer.
bool SeeBallDiscAngles(const CameraPlacement& cam, const Vec2& ball_xy, double radius_m,
                       double tan_half_h, double half_h_rad, double tan_v, double half_v_rad,
                       BallDisc* disc) noexcept;

/// Robot pose at time t_s, linear between substeps (shortest way round for the heading),
/// clamped to the first and last.
Pose2 RobotAt(std::span<const world::Substep> substeps, double t_s) noexcept;
/// Ball centre at time t_s, linear between substeps, clamped.
Vec2 BallAt(std::span<const world::Substep> substeps, double t_s) noexcept;
/// RobotAt and BallAt at time t_s in one (the same values), with the search for t_s's substeps
/// starting at *from (any substep index: the search restarts from the first when that substep
/// is later than t_s), which is set to where it ended: for increasing times, as a blurred frame's
/// sub-frames, each search starts where the last one ended.
void SubstepAt(std::span<const world::Substep> substeps, double t_s, std::size_t* from,
               Pose2* robot, Vec2* ball) noexcept;

/// Light scale at a floor-plane point from the shaded patches (product over patches), [0, 1].
double PatchFactor(const Lighting& lighting, const Vec2& point) noexcept;

/// The light sensor's reading (1 at the reference light and a typical view) from the global
/// level, the patch factor at the turret and the mean unit-light irradiance of the view.
double LightSensor(const CameraParams& camera, const Lighting& lighting, double turret_factor,
                   double mean_irradiance) noexcept;

/// Weight of the earlier view in the iris's adaptation, exp(-frame_interval / lag), in [0, 1)
/// (0 when the iris is off or has no lag).
double IrisLagWeight(const CameraParams& camera) noexcept;

/// True when a frame draws the iris's history (a lag and a history spread): one normal deviate
/// per frame from the frame's Rng, before any other draw.
bool IrisHasHistory(const CameraParams& camera) noexcept;

/// The reading the lagging iris sets the integration time from: the current reading times
/// exp(lag weight x history_sd x history_z), history_z the frame's standard normal deviate for the
/// earlier view (the reading itself when IrisHasHistory is false).
double IrisAdaptedReading(const CameraParams& camera, double light_sensor,
                          double history_z) noexcept;

/// The light a renderer draws with: the frame's lighting plus the camera's gradient across the
/// pitch (light.gradient, about the pitch centre; it replaces the frame's own gradient when set).
/// out keeps its capacity (no allocation once it holds enough patches).
void CameraLighting(const CameraParams& camera, const world::WorldParams& world, const Lighting& in,
                    Lighting* out) noexcept;

/// Appends the robot's own shadow (light.robot_shadow_factor at the body's rim, a linear
/// penumbra of light.robot_shadow_edge_m beyond it) under a robot at pose; nothing when the
/// factor is 1.
void AddRobotShadow(const CameraParams& camera, const world::RobotParams& robot, const Pose2& pose,
                    Lighting* lighting) noexcept;

/// The sensor's response curve on a grey level before clamping: the identity up to
/// response.knee, then a soft saturation k + (255 - k)(1 - exp(-(v - k)/(255 - k))) towards 255.
double ResponseCurve(const CameraParams& camera, double v) noexcept;

/// Integration time the iris selects for a light-sensor reading (reference time when the iris
/// is off), s.
double IntegrationTime(const CameraParams& camera, double light_sensor) noexcept;

/// View motion over [t0_s, t1_s] along the substeps, in pixels (rotation, translation against
/// the parallax distance, and the ball's own motion).
double MotionPixels(const CameraParams& camera, const world::RobotParams& robot,
                    std::span<const world::Substep> substeps, bool has_ball, double t0_s,
                    double t1_s) noexcept;

/// Sub-frames needed for a motion of motion_px pixels, in [1, max_subframes].
int SubframeCount(const CameraParams& camera, double motion_px) noexcept;

/// Per-pixel gain factors (1 + non-uniformity), fixed by the camera seed.
std::vector<double> MakeResponseNonUniformity(const CameraParams& camera, int pixels);

/// Turns unit-light irradiance into the output frame: exposure (level x integration time),
/// non-uniformity, temporal noise from rng, 8-bit quantisation, then sub-sampling. Fills
/// out->pixels (and keeps out->irradiance as given).
void ApplyResponse(const CameraParams& camera, const Lighting& lighting,
                   std::span<const double> prnu, double integration_s, Rng& rng,
                   Frame* out) noexcept;

/// Irradiance factor of a surface with unit normal z-component nz under the diffuse overhead
/// light: 1 facing up, downward_light facing down, linear in nz between.
inline double OverheadLight(const SceneAppearance& appearance, double nz) noexcept {
  return 0.5 * (1.0 + nz) + appearance.downward_light * 0.5 * (1.0 - nz);
}

/// Grey reflectance of an RGB albedo under the camera's grey weights.
double Grey(const CameraParams& camera, const Rgb& rgb) noexcept;

}  // namespace evoball::render
