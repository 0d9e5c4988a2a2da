#include "render/camera_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/factory.h"

namespace evoball::render {

namespace {

// Overlap of [a, b] with [-h, h].
double Overlap(double a, double b, double h) {
  return std::max(0.0, std::min(b, h) - std::max(a, -h));
}

}  // namespace

double PixelOfAngle(double angle_deg, double fov_deg, int pixels) noexcept {
  const double u = std::tan(DegToRad(angle_deg)) / std::tan(DegToRad(0.5 * fov_deg));
  return 0.5 * pixels * (1.0 - u);
}

std::vector<world::Substep> SpinSubsteps(const Pose2& end, const Vec2& ball, double spin_dps,
                                         double step_s, int count) {
  EVOBALL_CHECK(count >= 2, "SpinSubsteps needs at least two poses");
  std::vector<world::Substep> out(static_cast<std::size_t>(count));
  const double rate = DegToRad(spin_dps);
  for (int i = 0; i < count; ++i) {
    const double t = step_s * i / (count - 1);
    out[i].t_s = t;
    out[i].robot = {end.x, end.y, WrapAngle(end.theta - rate * (step_s - t))};
    out[i].ball = ball;
  }
  return out;
}

void ApplyCameraModel(CameraModel model, CameraParams* c) {
  const CameraParams idealised;
  c->model = model;
  if (model == CameraModel::kIdealised) {
    c->min_integration_s = idealised.min_integration_s;
    c->max_integration_s = idealised.max_integration_s;
    c->iris_lag_s = idealised.iris_lag_s;
    c->iris_history_sd = idealised.iris_history_sd;
    c->response_knee = idealised.response_knee;
    c->prnu_sd = idealised.prnu_sd;
    c->light_gradient = idealised.light_gradient;
    c->robot_shadow_factor = idealised.robot_shadow_factor;
    c->robot_shadow_edge_m = idealised.robot_shadow_edge_m;
    return;
  }
  // thesis_k213: each value and its source are in docs/camera.md ("The thesis_k213 model").
  c->min_integration_s = 0.025;
  c->max_integration_s = 0.1;
  c->iris_lag_s = 0.2;
  c->iris_history_sd = 0.5;
  c->response_knee = 170.0;
  c->prnu_sd = 0.05;
  c->light_gradient = 0.2;
  c->robot_shadow_factor = 0.5;
  c->robot_shadow_edge_m = 0.15;
}

Optics MakeOptics(const CameraParams& camera, const world::RobotParams& robot) {
  Optics o;
  o.pixels = robot.camera_pixels;
  o.columns = robot.camera_pixels * camera.oversample;
  o.rows = camera.rows;
  o.tan_half_h = std::tan(DegToRad(0.5 * robot.camera_fov_deg));
  const double spread = DegToRad(robot.camera_vertical_spread_deg);
  o.tan_half_v = std::tan(spread);

  // vertical point spread: a raised cosine over +-spread in elevation, sampled at the rows'
  // centres (uniform in tan, as the projection places them) times each row's angular height.
  o.row_tan.resize(o.rows);
  o.row_weight.resize(o.rows);
  double total = 0.0;
  for (int i = 0; i < o.rows; ++i) {
    const double t = o.tan_half_v * (-1.0 + (2.0 * i + 1.0) / o.rows);
    const double elevation = std::atan(t);
    const double dangle = (2.0 * o.tan_half_v / o.rows) / (1.0 + t * t);
    const double w = o.rows == 1 ? 1.0 : 0.5 * (1.0 + std::cos(kPi * elevation / spread)) * dangle;
    o.row_tan[i] = t;
    o.row_weight[i] = w;
    total += w;
  }
  for (double& w : o.row_weight) w /= total;

  // horizontal aperture: each pixel integrates fill_factor of its pitch, centred.
  const int s = camera.oversample;
  o.column_pixel.resize(o.columns);
  o.column_weight.resize(o.columns);
  o.column_tan.resize(o.columns);
  const double half = 0.5 * camera.fill_factor;
  for (int c = 0; c < o.columns; ++c) {
    const int p = c / s;
    const double a = static_cast<double>(c - p * s) / s - 0.5;
    double w = Overlap(a, a + 1.0 / s, half) / camera.fill_factor;
    if (s == 1) w = 1.0;
    o.column_pixel[c] = p;
    o.column_weight[c] = w;
    o.column_tan[c] = o.tan_half_h * (-1.0 + (2.0 * c + 1.0) / o.columns);
  }
  return o;
}

CameraPlacement PlaceCamera(const world::RobotParams& robot, const Pose2& pose) noexcept {
  // Pose2::ToWorld({camera_forward_m, 0}), with its cosine and sine kept
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double f = robot.camera_forward_m;
  const Vec2 p(pose.x + c * f - s * 0.0, pose.y + s * f + c * 0.0);
  return {Vec3(p.x(), p.y(), robot.camera_height_m), pose.theta, c, s};
}

bool SeeBallDisc(const CameraPlacement& cam, const Vec2& ball_xy, double radius_m,
                 double tan_half_h, double tan_v, BallDisc* disc) noexcept {
  return SeeBallDiscAngles(cam, ball_xy, radius_m, tan_half_h, std::atan(tan_half_h), tan_v,
                           tan_v >= 0.0 ? std::atan(tan_v) : 0.0, disc);
}

namespace {

// Whether atan(off / along) <= atan(ta) + atan(tb) for off >= 0 and ta, tb >= 0 (false when
// along <= 0 or the sum reaches 90 degrees): the tangent of a sum, without atan.
bool WithinAngleSum(double off, double along, double ta, double tb) noexcept {
  const double den = 1.0 - ta * tb;
  return along > 0.0 && den > 0.0 && off * den <= along * (ta + tb);
}

}  // namespace

bool SeeBallDiscAngles(const CameraPlacement& cam, const Vec2& ball_xy, double radius_m,
                       double tan_half_h, double half_h_rad, double tan_v, double half_v_rad,
                       BallDisc* disc) noexcept {
  const double r = radius_m;
  const Vec3 centre(ball_xy.x(), ball_xy.y(), r);
  const Vec3 to_cam = cam.position - centre;
  const double d = to_cam.norm();
  if (d <= r * 1.001) return false;
  const Vec3 forward(cam.cos_yaw, cam.sin_yaw, 0.0);
  const Vec3 rel = centre - cam.position;
  const double ahead = rel.dot(forward);
  const double side = rel.dot(Vec3(-forward.y(), forward.x(), 0.0));
  // A ball whose centre is within the half-field plus its angular radius passes the culling
  // tests below by their margins (2 and 0.5 degrees, far beyond this arithmetic's rounding), so
  // the tests are only evaluated when this quick check cannot decide: the same result.
  const double sin_r = r / d;
  const double tan_r = sin_r / std::sqrt(1.0 - sin_r * sin_r);
  const bool surely_h = WithinAngleSum(std::abs(side), ahead, tan_half_h, tan_r);
  const bool surely_v =
      tan_v < 0.0 || WithinAngleSum(std::abs(rel.z()),
                                    std::sqrt(rel.x() * rel.x() + rel.y() * rel.y()), tan_v, tan_r);
  if (!surely_h || !surely_v) {
    const double radius_angle = std::asin(r / d);
    const double azimuth = std::atan2(side, ahead);
    if (std::abs(azimuth) - radius_angle > half_h_rad + DegToRad(2.0)) return false;
    if (tan_v >= 0.0) {
      const double elevation = std::atan2(rel.z(), std::hypot(rel.x(), rel.y()));
      if (elevation + radius_angle < -half_v_rad - DegToRad(0.5)) return false;
      if (elevation - radius_angle > half_v_rad + DegToRad(0.5)) return false;
    }
  }
  disc->centre = centre;
  disc->axis = to_cam / d;
  Vec3 e1 = disc->axis.cross(Vec3(0.0, 0.0, 1.0));
  if (e1.norm() < 1e-6) e1 = disc->axis.cross(Vec3(1.0, 0.0, 0.0));
  e1.normalize();
  disc->e1 = e1;
  disc->e2 = disc->axis.cross(e1);
  const double k = r / d;
  disc->disc_centre = centre + (r * k) * disc->axis;
  disc->disc_radius = r * std::sqrt(1.0 - k * k);
  disc->cap = std::acos(k);
  return true;
}

namespace {

// Index i with substeps[i].t_s <= t < substeps[i+1].t_s and the fraction between them. The
// search starts at from when substep from is not later than t: every earlier substep is then
// not later than t either (they are sorted), so the search from 0 would pass them all.
std::size_t Bracket(std::span<const world::Substep> s, double t, double* fraction,
                    std::size_t from = 0) {
  *fraction = 0.0;
  if (s.size() == 1 || t <= s.front().t_s) return 0;
  if (t >= s.back().t_s) {
    *fraction = 1.0;
    return s.size() - 2;
  }
  std::size_t i = from + 1 < s.size() && s[from].t_s <= t ? from : 0;
  while (i + 2 < s.size() && s[i + 1].t_s <= t) ++i;
  const double dt = s[i + 1].t_s - s[i].t_s;
  *fraction = dt > 0.0 ? (t - s[i].t_s) / dt : 1.0;
  return i;
}

// The pose a fraction f of the way from a to b (the heading along the shorter arc).
Pose2 LerpRobot(const Pose2& a, const Pose2& b, double f) noexcept {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
          WrapAngle(a.theta + f * WrapAngle(b.theta - a.theta))};
}

// The ball centre a fraction f of the way from a to b.
Vec2 LerpBall(const Vec2& a, const Vec2& b, double f) noexcept { return a + f * (b - a); }

}  // namespace

Pose2 RobotAt(std::span<const world::Substep> s, double t_s) noexcept {
  double f = 0.0;
  const std::size_t i = Bracket(s, t_s, &f);
  if (s.size() == 1) return s[0].robot;
  return LerpRobot(s[i].robot, s[i + 1].robot, f);
}

Vec2 BallAt(std::span<const world::Substep> s, double t_s) noexcept {
  double f = 0.0;
  const std::size_t i = Bracket(s, t_s, &f);
  if (s.size() == 1) return s[0].ball;
  return LerpBall(s[i].ball, s[i + 1].ball, f);
}

void SubstepAt(std::span<const world::Substep> s, double t_s, std::size_t* from, Pose2* robot,
               Vec2* ball) noexcept {
  if (s.size() == 1) {
    *robot = s[0].robot;
    *ball = s[0].ball;
    return;
  }
  double f = 0.0;
  const std::size_t i = Bracket(s, t_s, &f, *from);
  *from = i;
  *robot = LerpRobot(s[i].robot, s[i + 1].robot, f);
  *ball = LerpBall(s[i].ball, s[i + 1].ball, f);
}

double PatchFactor(const Lighting& lighting, const Vec2& point) noexcept {
  double f = 1.0;
  if (lighting.gradient_per_m.x() != 0.0 || lighting.gradient_per_m.y() != 0.0)
    f = std::max(0.0, 1.0 + lighting.gradient_per_m.dot(point - lighting.gradient_origin));
  for (const ShadedPatch& p : lighting.patches) {
    const double d = (point - p.centre).norm();
    if (d <= p.radius_m) {
      f *= p.factor;
    } else if (d < p.radius_m + p.edge_m) {
      const double u = (d - p.radius_m) / p.edge_m;
      f *= p.factor + u * (1.0 - p.factor);
    }
  }
  return f;
}

double LightSensor(const CameraParams& camera, const Lighting& lighting, double turret_factor,
                   double mean_irradiance) noexcept {
  const double w = camera.iris_scene_weight;
  return lighting.level *
         ((1.0 - w) * turret_factor + w * mean_irradiance / camera.iris_scene_reference);
}

double IrisLagWeight(const CameraParams& camera) noexcept {
  if (!camera.iris || !(camera.iris_lag_s > 0.0)) return 0.0;
  return std::exp(-camera.iris_frame_interval_s / camera.iris_lag_s);
}

bool IrisHasHistory(const CameraParams& camera) noexcept {
  return IrisLagWeight(camera) > 0.0 && camera.iris_history_sd > 0.0;
}

double IrisAdaptedReading(const CameraParams& camera, double light_sensor,
                          double history_z) noexcept {
  if (!IrisHasHistory(camera)) return light_sensor;
  return light_sensor * std::exp(IrisLagWeight(camera) * camera.iris_history_sd * history_z);
}

void CameraLighting(const CameraParams& camera, const world::WorldParams& world, const Lighting& in,
                    Lighting* out) noexcept {
  out->level = in.level;
  out->patches.assign(in.patches.begin(), in.patches.end());
  out->gradient_per_m = in.gradient_per_m;
  out->gradient_origin = in.gradient_origin;
  if (camera.light_gradient > 0.0) {
    const double a = DegToRad(camera.light_gradient_deg);
    out->gradient_per_m =
        (camera.light_gradient / world.pitch.length_m) * Vec2(std::cos(a), std::sin(a));
    out->gradient_origin = Vec2(0.5 * world.pitch.length_m, 0.5 * world.pitch.width_m);
  }
}

void AddRobotShadow(const CameraParams& camera, const world::RobotParams& robot, const Pose2& pose,
                    Lighting* lighting) noexcept {
  if (!(camera.robot_shadow_factor < 1.0)) return;
  lighting->patches.push_back(
      {pose.Position(), robot.radius_m, camera.robot_shadow_factor, camera.robot_shadow_edge_m});
}

double ResponseCurve(const CameraParams& camera, double v) noexcept {
  const double k = camera.response_knee;
  if (!(k < 255.0) || !(v > k)) return v;
  const double room = 255.0 - k;
  return k + room * (1.0 - std::exp(-(v - k) / room));
}

double IntegrationTime(const CameraParams& camera, double light_sensor) noexcept {
  if (!camera.iris) return camera.reference_integration_s;
  if (!(light_sensor > 0.0)) return camera.max_integration_s;
  return std::clamp(camera.reference_integration_s / light_sensor, camera.min_integration_s,
                    camera.max_integration_s);
}

double MotionPixels(const CameraParams& camera, const world::RobotParams& robot,
                    std::span<const world::Substep> substeps, bool has_ball, double t0_s,
                    double t1_s) noexcept {
  constexpr int kSamples = 9;
  double rotation = 0.0, angular = 0.0;
  CameraPlacement prev = PlaceCamera(robot, RobotAt(substeps, t0_s));
  Vec2 prev_ball = BallAt(substeps, t0_s);
  for (int i = 1; i < kSamples; ++i) {
    const double t = t0_s + (t1_s - t0_s) * i / (kSamples - 1);
    const CameraPlacement cur = PlaceCamera(robot, RobotAt(substeps, t));
    const Vec2 ball = BallAt(substeps, t);
    rotation += std::abs(WrapAngle(cur.yaw - prev.yaw));
    double move = (cur.position - prev.position).norm() / camera.parallax_distance_m;
    if (has_ball) {
      const double d = std::max((ball - cur.position.head<2>()).norm(), camera.parallax_distance_m);
      move = std::max(move, (ball - prev_ball).norm() / d);
    }
    angular += move;
    prev = cur;
    prev_ball = ball;
  }
  const double rad_per_px = DegToRad(robot.camera_fov_deg) / robot.camera_pixels;
  return (rotation + angular) / rad_per_px;
}

int SubframeCount(const CameraParams& camera, double motion_px) noexcept {
  if (!camera.motion_blur || !(motion_px > 0.0)) return 1;
  const double n = std::ceil(motion_px / camera.max_subframe_motion_px);
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(camera.max_subframes)));
}

std::vector<double> MakeResponseNonUniformity(const CameraParams& camera, int pixels) {
  std::vector<double> g(static_cast<std::size_t>(pixels));
  Rng rng = Rng::Derive(camera.seed, {0x5052'4e55ULL});  // "PRNU"
  for (double& v : g) v = std::max(0.0, 1.0 + camera.prnu_sd * rng.Normal());
  return g;
}

void ApplyResponse(const CameraParams& camera, const Lighting& lighting,
                   std::span<const double> prnu, double integration_s, Rng& rng,
                   Frame* out) noexcept {
  const int full = static_cast<int>(out->irradiance.size());
  std::array<std::uint8_t, kMaxCameraPixels> grey{};
  const double scale =
      255.0 * camera.gain * lighting.level * integration_s / camera.reference_integration_s;
  const bool noise = camera.noise_sd > 0.0;
  const bool knee = camera.response_knee < 255.0;
  // the pixels' deviates in one batch: the same values as a Normal() per pixel
  std::array<double, kMaxCameraPixels> z;
  if (noise) rng.Normals(z.data(), full);
  for (int p = 0; p < full; ++p) {
    double v = scale * out->irradiance[p] * prnu[p];
    if (noise) v += camera.noise_sd * z[p];
    if (knee) v = ResponseCurve(camera, v);
    // round half to even (as std::nearbyint in the default mode, without its libm call)
    constexpr double kRound = 0x1.8p52;
    grey[p] = static_cast<std::uint8_t>((std::clamp(v, 0.0, 255.0) + kRound) - kRound);
  }
  const int n = camera.output_pixels;
  out->pixels.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out->pixels[i] = grey[SubsampledSource(i, full, n)];
}

double Grey(const CameraParams& camera, const Rgb& rgb) noexcept {
  return camera.grey_weights[0] * rgb.r + camera.grey_weights[1] * rgb.g +
         camera.grey_weights[2] * rgb.b;
}

}  // namespace evoball::render
