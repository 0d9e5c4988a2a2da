#include "render/view_camera.h"

#include "core/error.h"

namespace evoball::render {

ViewCamera::ViewCamera(const CameraParams& camera, const world::WorldParams& world,
                       const SceneAppearance& appearance)
    : camera_(camera),
      world_(world),
      appearance_(appearance),
      optics_(MakeOptics(camera, world.robot)),
      prnu_(MakeResponseNonUniformity(camera, world.robot.camera_pixels)),
      max_views_(camera.max_subframes + 1),
      views_(static_cast<std::size_t>(max_views_)),
      irradiance_(static_cast<std::size_t>(optics_.pixels), 0.0) {
  lit_.patches.reserve(kReservedPatches);
}

void ViewCamera::BeginLighting(const Lighting& lighting, const Pose2& robot,
                               const CameraPlacement& cam, Rng& rng) noexcept {
  history_z_ = IrisHasHistory(camera_) ? rng.Normal() : 0.0;
  CameraLighting(camera_, world_, lighting, &lit_);
  turret_factor_ = PatchFactor(lit_, cam.position.head<2>());
  AddRobotShadow(camera_, world_.robot, robot, &lit_);
}

void ViewCamera::Render(const Pose2& robot, const Vec2* ball, const Lighting& lighting, Rng& rng,
                        Frame* out) noexcept {
  const CameraPlacement cam = PlaceCamera(world_.robot, robot);
  BeginLighting(lighting, robot, cam, rng);
  views_[0] = {cam, ball ? *ball : Vec2(0.0, 0.0), ball != nullptr};
  RenderViews(1, lit_);
  Finish(lit_, 1, rng, out);
}

void ViewCamera::RenderMotion(std::span<const world::Substep> substeps, bool has_ball,
                              const Lighting& lighting, Rng& rng, Frame* out) noexcept {
  EVOBALL_CHECK(!substeps.empty(), "RenderMotion needs at least one substep");
  const world::Substep& end = substeps.back();
  const CameraPlacement cam = PlaceCamera(world_.robot, end.robot);
  BeginLighting(lighting, end.robot, cam, rng);
  views_[0] = {cam, end.ball, has_ball};
  RenderViews(1, lit_);
  const double t_int = Exposure(lit_);
  const double t1 = end.t_s;
  const double t0 = t1 - t_int;
  const int n =
      SubframeCount(camera_, MotionPixels(camera_, world_.robot, substeps, has_ball, t0, t1));
  if (n > 1) {
    std::size_t from = 0;  // the sub-frames' times increase: each search starts at the last
    for (int k = 0; k < n; ++k) {
      const double t = t0 + t_int * (k + rng.Uniform()) / n;
      Pose2 robot;
      Vec2 ball;
      SubstepAt(substeps, t, &from, &robot, &ball);
      views_[k] = {PlaceCamera(world_.robot, robot), ball, has_ball};
    }
    RenderViews(n, lit_);
  }
  Finish(lit_, n, rng, out);
}

double ViewCamera::Exposure(const Lighting& lighting) noexcept {
  double mean = 0.0;
  for (double e : irradiance_) mean += e;
  mean /= static_cast<double>(irradiance_.size());
  light_sensor_ = LightSensor(camera_, lighting, turret_factor_, mean);
  return IntegrationTime(camera_, IrisAdaptedReading(camera_, light_sensor_, history_z_));
}

void ViewCamera::Finish(const Lighting& lighting, int subframes, Rng& rng, Frame* out) noexcept {
  double t_int = 0.0;
  if (subframes == 1) {
    t_int = Exposure(lighting);
  } else {
    t_int = IntegrationTime(camera_, IrisAdaptedReading(camera_, light_sensor_, history_z_));
  }
  out->irradiance.assign(irradiance_.begin(), irradiance_.end());
  ApplyResponse(camera_, lighting, prnu_, t_int, rng, out);
  out->integration_s = t_int;
  out->light_sensor = light_sensor_;
  out->subframes = subframes;
}

}  // namespace evoball::render
