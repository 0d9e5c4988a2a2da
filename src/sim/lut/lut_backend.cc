// The lut backend: see lut_backend.h and docs/lut.md.

#include "sim/lut/lut_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/fast_normal.h"
#include "world/ir_model.h"
#include "world/odometry_model.h"
#include "world/turn_limit.h"

namespace evoball::sim {
namespace {

/// Rotates v by angle a, rad.
Vec2 Rotate(const Vec2& v, double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Wraps an angle that is at most one turn out of (-pi, pi].
double WrapOnce(double a) noexcept {
  if (a > kPi) return a - 2.0 * kPi;
  if (a <= -kPi) return a + 2.0 * kPi;
  return a;
}

/// Clamps v into [lo, hi]; true when it had to.
bool ClampInto(double* v, double lo, double hi) noexcept {
  if (*v < lo) {
    *v = lo;
    return true;
  }
  if (*v > hi) {
    *v = hi;
    return true;
  }
  return false;
}

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

LutBackend::LutBackend(const LutParams& params, std::shared_ptr<const world::RobotModel> model)
    : params_(params), model_(std::move(model)) {
  EVOBALL_CHECK(model_ != nullptr && model_->ir != nullptr && model_->odometry != nullptr,
                "the lut backend needs a RobotModel with IR and odometry tables");
  if (params_.substeps < 2 || params_.substeps > kMaxLutSubsteps)
    throw InputError("", 0, "lut.substeps", fmt::format("must be in 2..{}", kMaxLutSubsteps));
  const BallKinematics& b = params_.ball;
  if (b.deceleration_mps2 < 0 || b.deceleration_sd_mps2 < 0 || b.heading_noise_deg < 0 ||
      b.push_direction_noise_deg < 0 || b.separation_sd_m < 0)
    throw InputError("", 0, "lut.ball", "ball-model values must be >= 0");
  const ImpossiballKinematics& i = params_.impossiball;
  if (i.push_spread_deg < 0 || i.push_spread_deg > 180 || i.speed_factor_min < 0 ||
      i.speed_factor_max < i.speed_factor_min || i.heading_noise_deg < 0 || i.deceleration_mps2 < 0)
    throw InputError("", 0, "lut.impossiball", "impossiball values out of range");
  if (!(params_.ir_gain >= 0.0 && params_.ir_gain <= 10.0) ||
      !(params_.ir_noise_scale >= 0.0 && params_.ir_noise_scale <= 100.0))
    throw InputError("", 0, "lut.ir_gain", "IR gain must be in [0, 10], noise scale in [0, 100]");
  if (!(params_.wheel_left_gain >= 0.0 && params_.wheel_left_gain <= 2.0) ||
      !(params_.wheel_right_gain >= 0.0 && params_.wheel_right_gain <= 2.0))
    throw InputError("", 0, "lut.wheel_left_gain", "wheel gains must be in [0, 2]");
  const world::WorldParams& w = model_->params;
  const double r = w.robot.radius_m, br = w.ball.radius_m;
  robot_min_x_ = r;
  robot_max_x_ = w.pitch.length_m - r;
  robot_min_y_ = r;
  robot_max_y_ = w.pitch.width_m - r;
  ball_min_x_ = br;
  ball_max_x_ = w.pitch.length_m - br;
  ball_min_y_ = br;
  ball_max_y_ = w.pitch.width_m - br;
  contact_m_ = r + br;
  if (model_->sensors) sensors_ = model_->sensors();
}

void LutBackend::Reset(const world::TrialStart& start, std::uint64_t trial_seed) {
  const world::WorldParams& w = model_->params;
  const Pose2& p = start.robot;
  if (!Finite(p)) throw InputError("", 0, "start.robot", "robot pose is not finite");
  if (p.x < robot_min_x_ || p.x > robot_max_x_ || p.y < robot_min_y_ || p.y > robot_max_y_)
    throw InputError(
        "", 0, "start.robot",
        fmt::format("robot at ({:.4f}, {:.4f}) m is outside the pitch or overlaps a "
                    "wall (its centre must lie in [{:.4f}, {:.4f}] x [{:.4f}, {:.4f}])",
                    p.x, p.y, robot_min_x_, robot_max_x_, robot_min_y_, robot_max_y_));
  if (start.has_ball) {
    const Vec2& b = start.ball;
    if (!std::isfinite(b.x()) || !std::isfinite(b.y()))
      throw InputError("", 0, "start.ball", "ball position is not finite");
    if (b.x() < ball_min_x_ || b.x() > ball_max_x_ || b.y() < ball_min_y_ || b.y() > ball_max_y_)
      throw InputError("", 0, "start.ball",
                       fmt::format("ball at ({:.4f}, {:.4f}) m is outside the pitch or overlaps a "
                                   "wall",
                                   b.x(), b.y()));
    const double gap = (b - p.Position()).norm() - contact_m_;
    if (gap < -1e-9)
      throw InputError("", 0, "start.ball",
                       fmt::format("ball overlaps the robot by {:.4f} m", -gap));
  }
  motion_rng_ = world::TrialRng(trial_seed, world::TrialStream::kMotion);
  ir_rng_ = world::TrialRng(trial_seed, world::TrialStream::kIr);
  ball_rng_ = world::TrialRng(trial_seed, world::TrialStream::kBall);
  sensor_rng_ = world::TrialRng(trial_seed, world::TrialStream::kSensor);
  obs_ = world::Observation{};
  obs_.robot = {p.x, p.y, WrapAngle(p.theta)};
  heading_cos_ = std::cos(obs_.robot.theta);
  heading_sin_ = std::sin(obs_.robot.theta);
  obs_.has_ball = start.has_ball;
  obs_.ball = start.has_ball ? start.ball : Vec2{-1.0, -1.0};
  obs_.ball_velocity = {0.0, 0.0};
  obs_.command = world::MotorCommand{};
  ball_velocity_ = {0.0, 0.0};
  start_pose_ = obs_.robot;
  start_ball_ = obs_.ball;
  d_left_m_ = d_right_m_ = 0.0;
  stepped_ = false;
  substeps_valid_ = false;
  (void)w;
  Sense();
}

void LutBackend::MoveBall(const Pose2& robot, world::Contacts* contacts) noexcept {
  const world::WorldParams& w = model_->params;
  const double dt = w.robot.control_step_s;
  const Vec2 before = obs_.ball;
  Vec2 b = before;
  // Rolling (ball-like models): move on, decelerate, wander.
  if (params_.ball_model != BallModel::kBox) {
    const double speed = ball_velocity_.norm();
    if (speed > 0.0) {
      b += ball_velocity_ * dt;
      const bool ball = params_.ball_model == BallModel::kBall;
      const double dec = ball ? params_.ball.deceleration_mps2 +
                                    params_.ball.deceleration_sd_mps2 * FastNormal(ball_rng_)
                              : params_.impossiball.deceleration_mps2;
      const double new_speed = std::max(0.0, speed - std::max(0.0, dec) * dt);
      const double heading_sd =
          DegToRad(ball ? params_.ball.heading_noise_deg : params_.impossiball.heading_noise_deg);
      ball_velocity_ = new_speed > 0.0
                           ? Rotate(ball_velocity_ * (new_speed / speed),
                                    heading_sd > 0.0 ? heading_sd * FastNormal(ball_rng_) : 0.0)
                           : Vec2{0.0, 0.0};
    }
  }
  // Pushing: the robot's end pose overlaps the ball -> the ball moves out along the contact normal.
  const Vec2 pos = robot.Position();
  Vec2 d = b - pos;
  double dist = d.norm();
  if (dist < contact_m_) {
    contacts->robot_ball = true;
    Vec2 n = dist > 1e-12 ? Vec2(d / dist) : robot.Heading();
    switch (params_.ball_model) {
      case BallModel::kBox:
        b = pos + n * contact_m_;
        break;
      case BallModel::kBall: {
        const double sd = DegToRad(params_.ball.push_direction_noise_deg);
        if (sd > 0.0) n = Rotate(n, sd * FastNormal(ball_rng_));
        const double sep = std::abs(params_.ball.separation_sd_m * FastNormal(ball_rng_));
        b = pos + n * (contact_m_ + sep);
        ball_velocity_ = (b - before) / dt;
        break;
      }
      case BallModel::kImpossiball: {
        const ImpossiballKinematics& k = params_.impossiball;
        n = Rotate(n, DegToRad(k.push_spread_deg) * ball_rng_.Uniform(-1.0, 1.0));
        b = pos + n * contact_m_;
        const double factor = ball_rng_.Uniform(k.speed_factor_min, k.speed_factor_max);
        ball_velocity_ = n * ((b - before).norm() / dt * factor);
        break;
      }
    }
  }
  // Walls stop the ball (the normal velocity component is lost).
  bool wall = false;
  double bx = b.x(), by = b.y();
  if (ClampInto(&bx, ball_min_x_, ball_max_x_)) {
    wall = true;
    ball_velocity_.x() = 0.0;
  }
  if (ClampInto(&by, ball_min_y_, ball_max_y_)) {
    wall = true;
    ball_velocity_.y() = 0.0;
  }
  b = {bx, by};
  contacts->ball_wall = wall;
  contacts->ball_in_goal = bx >= ball_max_x_ - 1e-9 &&
                           std::abs(by - 0.5 * w.pitch.width_m) <= 0.5 * w.pitch.goal_width_m;
  obs_.ball_velocity =
      params_.ball_model == BallModel::kBox ? Vec2((b - before) / dt) : ball_velocity_;
  obs_.ball = b;
}

void LutBackend::Step(const world::MotorCommand& command) noexcept {
  if (obs_.termination != world::Termination::kNone) return;
  const world::WorldParams& w = model_->params;
  const world::MotorCommand cmd = world::LimitTurnRate(command, w.robot);
  const world::WheelStats& e = model_->odometry->entries[cmd.left][cmd.right];
  double dl = e.left_mean_m, dr = e.right_mean_m;
  if (params_.odometry_noise) {
    dl += e.left_sd_m * FastNormal(motion_rng_);
    dr += e.right_sd_m * FastNormal(motion_rng_);
  }
  dl *= params_.wheel_left_gain;
  dr *= params_.wheel_right_gain;
  // The arc model of table 5.1 (as world::ArcMotion), sharing cos w and sin w with the update
  // of the cached heading direction so that a step needs one sincos.
  const double v = 0.5 * (dl + dr), wt = (dr - dl) / w.robot.wheel_base_m;
  const double cw = std::cos(wt), sw = std::sin(wt);
  double sx, sy;
  if (std::abs(wt) < 1e-4) {
    const double w2 = wt * wt;
    sx = 1.0 - w2 / 6.0 + w2 * w2 / 120.0;
    sy = wt * (0.5 - w2 / 24.0);
  } else {
    sx = sw / wt;
    sy = (1.0 - cw) / wt;
  }
  const double mx = v * sx, my = v * sy;
  start_pose_ = obs_.robot;
  start_ball_ = obs_.ball;
  d_left_m_ = dl;
  d_right_m_ = dr;
  stepped_ = true;
  substeps_valid_ = false;

  const double c = heading_cos_, s = heading_sin_;
  Pose2 pose{start_pose_.x + c * mx - s * my, start_pose_.y + s * mx + c * my,
             WrapOnce(start_pose_.theta + wt)};
  heading_cos_ = c * cw - s * sw;
  heading_sin_ = s * cw + c * sw;
  world::Contacts contacts;
  bool hit = ClampInto(&pose.x, robot_min_x_, robot_max_x_);
  hit = ClampInto(&pose.y, robot_min_y_, robot_max_y_) || hit;
  if (obs_.has_ball) {
    MoveBall(pose, &contacts);
    // A ball pinned against a wall blocks the robot: it stops in contact.
    const Vec2 d = pose.Position() - obs_.ball;
    const double dist = d.norm();
    if (dist < contact_m_ - 1e-12) {
      const Vec2 n = dist > 1e-12 ? Vec2(d / dist) : Vec2(-pose.Heading());
      pose.x = obs_.ball.x() + n.x() * contact_m_;
      pose.y = obs_.ball.y() + n.y() * contact_m_;
      hit = ClampInto(&pose.x, robot_min_x_, robot_max_x_) || hit;
      hit = ClampInto(&pose.y, robot_min_y_, robot_max_y_) || hit;
    }
  }
  contacts.robot_wall = hit;
  obs_.robot = pose;
  obs_.command = cmd;
  obs_.contacts = contacts;
  ++obs_.step;
  if (hit && params_.end_on_robot_wall) {
    obs_.termination = world::Termination::kRobotWall;
  } else if (contacts.ball_in_goal && params_.end_on_ball_in_goal) {
    obs_.termination = world::Termination::kBallInGoal;
  }
  if (!Finite(pose) || !std::isfinite(obs_.ball.x()) || !std::isfinite(obs_.ball.y()))
    obs_.termination = world::Termination::kNumericError;
  Sense();
}

void LutBackend::Sense() noexcept {
  const world::WorldParams& w = model_->params;
  world::ComputeIr(*model_->ir, w, obs_.robot, obs_.has_ball ? &obs_.ball : nullptr,
                   params_.ir_noise ? &ir_rng_ : nullptr, &obs_.ir, params_.ir_gain,
                   params_.ir_noise_scale);
  if (sensors_) {
    world::SenseContext ctx;
    ctx.world = &w;
    ctx.robot = obs_.robot;
    ctx.ball = obs_.ball;
    ctx.has_ball = obs_.has_ball;
    if (params_.sensor_substeps) ctx.substeps = substeps();
    obs_.sensors = sensors_->Sense(ctx, sensor_rng_);
  }
}

std::span<const world::Substep> LutBackend::substeps() const noexcept {
  if (!substeps_valid_) {
    const double dt = model_->params.robot.control_step_s;
    if (!stepped_) {
      substeps_[0] = {0.0, obs_.robot, obs_.ball};
      num_substeps_ = 1;
    } else {
      const int n = params_.substeps;
      for (int i = 0; i < n; ++i) {
        const double f = static_cast<double>(i) / (n - 1);
        world::Substep& s = substeps_[i];
        s.t_s = f * dt;
        if (i == 0) {
          s.robot = start_pose_;
          s.ball = start_ball_;
        } else if (i == n - 1) {
          s.robot = obs_.robot;
          s.ball = obs_.ball;
        } else {
          s.robot = start_pose_.Compose(
              world::ArcMotion(f * d_left_m_, f * d_right_m_, model_->params.robot.wheel_base_m));
          s.ball = start_ball_ + f * (obs_.ball - start_ball_);
        }
      }
      num_substeps_ = n;
    }
    substeps_valid_ = true;
  }
  return {substeps_.data(), static_cast<std::size_t>(num_substeps_)};
}

std::unique_ptr<world::Backend> MakeLutBackend(const LutParams& params,
                                               std::shared_ptr<const world::RobotModel> model) {
  return std::make_unique<LutBackend>(params, std::move(model));
}

}  // namespace evoball::sim
