#include "config/task_config.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "config/world_config.h"
#include "core/error.h"

namespace evoball::config {
namespace {

/// Reads one start: robot x_m, y_m, heading_deg; ball absolute (ball_x_m, ball_y_m), relative
/// (ball_distance_m, ball_bearing_deg), or the trials' default ball.
world::TrialStart ReadStart(ConfigReader& s, const world::WorldParams& world, Vec2 default_ball) {
  world::TrialStart start;
  double x = 0, y = 0, heading_deg = 0;
  s.ReadRequired("x_m", &x);
  s.ReadRequired("y_m", &y);
  s.Read("heading_deg", &heading_deg);
  start.robot = {x, y, WrapAngle(DegToRad(heading_deg))};
  const bool absolute = s.Has("ball_x_m") || s.Has("ball_y_m");
  const bool relative = s.Has("ball_distance_m") || s.Has("ball_bearing_deg");
  if (absolute && relative)
    s.Fail("ball_distance_m",
           "give the ball either as ball_x_m/ball_y_m or as "
           "ball_distance_m/ball_bearing_deg, not both");
  start.ball = default_ball;
  if (absolute) {
    double bx = default_ball.x(), by = default_ball.y();
    s.ReadRequired("ball_x_m", &bx);
    s.ReadRequired("ball_y_m", &by);
    start.ball = {bx, by};
  } else if (relative) {
    double d = 0, bearing_deg = 0;
    s.ReadRequired("ball_distance_m", &d);
    s.Read("ball_bearing_deg", &bearing_deg);
    const double a = start.robot.theta + DegToRad(bearing_deg);
    start.ball = start.robot.Position() + d * Vec2(std::cos(a), std::sin(a));
  }
  bool has_ball = true;
  s.Read("has_ball", &has_ball);
  start.has_ball = has_ball;
  const double L = world.pitch.length_m, W = world.pitch.width_m;
  const double r = world.robot.radius_m, br = world.ball.radius_m;
  s.Require(x >= r && x <= L - r, "x_m",
            fmt::format("robot x {} m is outside the pitch (must be in [{}, {}] m for a {} m "
                        "robot radius)",
                        x, r, L - r, r));
  s.Require(y >= r && y <= W - r, "y_m",
            fmt::format("robot y {} m is outside the pitch (must be in [{}, {}] m)", y, r, W - r));
  if (start.has_ball) {
    const char* key = relative ? "ball_distance_m" : absolute ? "ball_x_m" : "x_m";
    s.Require(start.ball.x() >= br && start.ball.x() <= L - br && start.ball.y() >= br &&
                  start.ball.y() <= W - br,
              key,
              fmt::format("ball at ({:.4f}, {:.4f}) m is outside the pitch", start.ball.x(),
                          start.ball.y()));
    const double sep = (start.ball - start.robot.Position()).norm();
    s.Require(sep >= r + br - 1e-9, key,
              fmt::format("ball centre {:.4f} m from the robot centre overlaps the robot (needs "
                          ">= {:.4f} m)",
                          sep, r + br));
  }
  s.Finish();
  return start;
}

}  // namespace

tasks::TrialSpec ReadTrialSpec(ConfigReader& section, const world::WorldParams& world, int* steps) {
  tasks::TrialSpec spec;
  ReadArchive a(&section);
  a.Field("steps", steps, Check::InRange(1, 1000000).With("(control steps)"));
  Serialize(&a, &spec);
  Vec2 ball = world.pitch.CentreSpot();
  std::vector<double> ball_m;
  section.Read("ball_m", &ball_m);
  if (!ball_m.empty()) {
    section.Require(ball_m.size() == 2, "ball_m", "must be [x, y] in metres");
    ball = {ball_m[0], ball_m[1]};
  }
  if (!section.Has("starts")) section.Fail("starts", "is required (a list of start states)");
  for (ConfigReader& s : section.ChildList("starts"))
    spec.starts.push_back(ReadStart(s, world, ball));
  section.Require(!spec.starts.empty(), "starts", "needs at least one start state");
  section.Require(spec.subset_starts <= static_cast<int>(spec.starts.size()), "subset_starts",
                  fmt::format("is {}, more than the {} starts (0: every start)", spec.subset_starts,
                              spec.starts.size()));
  section.Finish();
  return spec;
}

tasks::FitnessParams ReadFitnessParams(ConfigReader& s, const tasks::FitnessParams& defaults) {
  tasks::FitnessParams p = defaults;
  ReadSection(s, &p);
  return p;
}

}  // namespace evoball::config
