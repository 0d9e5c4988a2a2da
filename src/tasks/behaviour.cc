#include "tasks/behaviour.h"

#include <cmath>
#include <limits>

namespace evoball::tasks {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinRevolutions = 0.1;  // below this, per-revolution figures are meaningless

}  // namespace

BehaviourMetrics ComputeBehaviour(const TrialRecord& record, double control_step_s) {
  BehaviourMetrics m;
  const auto& pts = record.points;
  const TrialOutcome& o = record.outcome;
  m.steps = o.steps_run;
  m.steps_to_ball = o.reached_ball ? o.reach_step : kNan;
  m.scored = o.scored;
  m.steps_to_score = o.scored ? o.score_step : kNan;
  if (pts.empty()) return m;

  // unwrapped bearing of the robot from the ball, and heading relative to that bearing.
  double bearing_turn = 0.0, relative_turn = 0.0;
  auto bearing = [](const TrajectoryPoint& p) {
    return std::atan2(p.robot.y - p.ball.y(), p.robot.x - p.ball.x());
  };
  double prev_bearing = bearing(pts.front());
  double prev_relative = WrapAngle(pts.front().robot.theta - prev_bearing);
  double heading_turn = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    heading_turn += std::fabs(WrapAngle(pts[i].robot.theta - pts[i - 1].robot.theta));
    const double b = bearing(pts[i]);
    bearing_turn += WrapAngle(b - prev_bearing);
    const double r = WrapAngle(pts[i].robot.theta - b);
    relative_turn += WrapAngle(r - prev_relative);
    prev_bearing = b;
    prev_relative = r;
    m.ball_path_m += (pts[i].ball - pts[i - 1].ball).norm();
  }
  m.ball_revolutions = std::fabs(bearing_turn) / (2.0 * kPi);
  m.spins = std::fabs(relative_turn) / (2.0 * kPi);
  const bool revolved = m.ball_revolutions >= kMinRevolutions;
  m.spins_per_revolution = revolved ? m.spins / m.ball_revolutions : kNan;
  m.steps_per_revolution = revolved ? m.steps / m.ball_revolutions : kNan;
  m.ball_displacement_m = (pts.back().ball - pts.front().ball).norm();
  m.straightness = m.ball_path_m > 1e-9 ? m.ball_displacement_m / m.ball_path_m : kNan;
  const double duration_s = m.steps * control_step_s;
  m.ball_speed_mps = duration_s > 0.0 ? m.ball_path_m / duration_s : 0.0;
  const double turned_s = static_cast<double>(pts.size() - 1) * control_step_s;
  m.turn_rate_dps = turned_s > 0.0 ? heading_turn * 180.0 / kPi / turned_s : 0.0;
  return m;
}

}  // namespace evoball::tasks
