#pragma once
/// @file Internal to render/: the part of a line camera that every renderer shares. A renderer
/// turns views (a camera placement and the ball) into unit-light irradiance per pixel; this base
/// class turns that into frames: the iris's exposure from a first view at the read-out pose, the
/// sub-frame times of a motion-blurred frame, and the sensor response (camera_model.h).

#include <span>
#include <vector>

#include "render/camera_model.h"
#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::render {

/// One view to render: where the camera is and where the ball is.
struct View {
  CameraPlacement camera;  ///< camera placement
  Vec2 ball{0.0, 0.0};     ///< ball centre on the floor plane, m
  bool has_ball = false;   ///< whether the ball is in the scene
};

/// A line camera that renders views; Render and RenderMotion are implemented once here.
class ViewCamera : public LineCamera {
 public:
  void Render(const Pose2& robot, const Vec2* ball, const Lighting& lighting, Rng& rng,
              Frame* out) noexcept final;
  void RenderMotion(std::span<const world::Substep> substeps, bool has_ball,
                    const Lighting& lighting, Rng& rng, Frame* out) noexcept final;
  int full_pixels() const noexcept final { return optics_.pixels; }
  const CameraParams& params() const noexcept final { return camera_; }

 protected:
  /// Validated parameters; sizes the views and the irradiance.
  ViewCamera(const CameraParams& camera, const world::WorldParams& world,
             const SceneAppearance& appearance);

  /// Sets irradiance_ to the mean unit-light irradiance per pixel over views_[0..n).
  virtual void RenderViews(int n, const Lighting& lighting) noexcept = 0;

  CameraParams camera_;             ///< sensor parameters
  world::WorldParams world_;        ///< the scene's geometry and the optics
  SceneAppearance appearance_;      ///< reflectances and light
  Optics optics_;                   ///< sample grid and weights
  std::vector<double> prnu_;        ///< per-pixel gain factors
  int max_views_ = 1;               ///< views a frame may have (max_subframes + 1)
  std::vector<View> views_;         ///< views of the current frame
  std::vector<double> irradiance_;  ///< per-pixel unit-light irradiance from RenderViews

 private:
  // Patches the frame's light may hold without allocating (the frame's own plus the shadow).
  static constexpr std::size_t kReservedPatches = 16;

  // Draws the iris's history (when the camera has one), sets lit_ to the frame's light with the
  // camera's gradient and the robot's shadow at robot, and the turret's factor at cam, the
  // camera's placement at robot (without the shadow: the light sensor sits on top of the robot).
  void BeginLighting(const Lighting& lighting, const Pose2& robot, const CameraPlacement& cam,
                     Rng& rng) noexcept;
  // The iris's integration time for the current irradiance_, s (sets light_sensor_).
  double Exposure(const Lighting& lighting) noexcept;
  // Applies the response for the frame and fills out.
  void Finish(const Lighting& lighting, int subframes, Rng& rng, Frame* out) noexcept;

  Lighting lit_;                // the frame's light as the renderer draws it
  double turret_factor_ = 1.0;  // light scale at the turret's light sensor
  double history_z_ = 0.0;      // the frame's deviate for the iris's earlier view
  double light_sensor_ = 1.0;
};

}  // namespace evoball::render
