// The robustness run: random controllers from random starts, checked substep by substep.

#include "sim/bullet/robustness.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "core/thread_pool.h"
#include "sim/bullet/bullet_backend.h"

namespace evoball::sim {
namespace {

// One trial's outcome.
struct TrialRecord {
  std::int64_t steps = 0;
  std::int64_t substeps = 0;
  bool numeric_error = false;
  bool outside = false;
  bool below = false;
  bool too_deep = false;
  bool robot_wall_end = false;
  bool goal = false;
  bool ball_wall = false;
  bool robot_ball = false;
  double max_penetration_m = 0.0;
  double min_ball_z_m = 0.0;
  double max_ball_z_m = 0.0;
  world::Observation last;
};

TrialRecord RunTrial(BulletBackend& backend, const world::WorldParams& w,
                     const RobustnessOptions& o, std::uint64_t index) {
  Rng rng = Rng::Derive(o.seed, {index});
  const world::TrialStart start =
      rng.Bernoulli(o.near_ball_fraction) ? RandomNearStart(w, rng) : RandomStart(w, rng);
  backend.Reset(start, rng.Next());
  if (rng.Bernoulli(o.kick_fraction)) {
    const double speed = rng.Uniform(0.0, o.max_kick_mps), a = rng.Uniform(-kPi, kPi);
    backend.SetBallVelocity({speed * std::cos(a), speed * std::sin(a)}, true);
  }
  TrialRecord rec;
  const double tol = o.penetration_limit_m;
  const double rr = w.robot.radius_m, br = w.ball.radius_m;
  const double L = w.pitch.length_m, W = w.pitch.width_m;
  auto outside = [&](double x, double y, double r) {
    return x < r - tol || x > L - r + tol || y < r - tol || y > W - r + tol;
  };
  world::MotorCommand cmd{rng.UniformInt(0, 7), rng.UniformInt(0, 7)};
  for (int s = 0; s < o.steps; ++s) {
    if (backend.observation().termination != world::Termination::kNone) break;
    if (rng.Bernoulli(o.switch_probability)) cmd = {rng.UniformInt(0, 7), rng.UniformInt(0, 7)};
    backend.Step(cmd);
    ++rec.steps;
    const world::Observation& obs = backend.observation();
    for (const world::Substep& sub : backend.substeps()) {
      if (outside(sub.robot.x, sub.robot.y, rr)) rec.outside = true;
      if (obs.has_ball && outside(sub.ball.x(), sub.ball.y(), br)) rec.outside = true;
    }
    rec.ball_wall = rec.ball_wall || obs.contacts.ball_wall;
    rec.robot_ball = rec.robot_ball || obs.contacts.robot_ball;
    rec.goal = rec.goal || obs.contacts.ball_in_goal;
  }
  const BulletStats& st = backend.stats();
  const world::Observation& obs = backend.observation();
  rec.substeps = st.substeps;
  rec.numeric_error = obs.termination == world::Termination::kNumericError;
  rec.robot_wall_end = obs.termination == world::Termination::kRobotWall;
  rec.max_penetration_m = st.max_penetration_m;
  rec.min_ball_z_m = st.min_ball_z_m;
  rec.max_ball_z_m = st.max_ball_z_m;
  rec.below = obs.has_ball && st.min_ball_z_m < br - 0.001;
  rec.too_deep = st.max_penetration_m > tol;
  rec.last = obs;
  return rec;
}

}  // namespace

world::TrialStart RandomStart(const world::WorldParams& w, Rng& rng) {
  const double rr = w.robot.radius_m, br = w.ball.radius_m, gap = 0.001;
  const double L = w.pitch.length_m, W = w.pitch.width_m;
  world::TrialStart s;
  s.robot = {rng.Uniform(rr + gap, L - rr - gap), rng.Uniform(rr + gap, W - rr - gap),
             rng.Uniform(-kPi, kPi)};
  do {
    s.ball = {rng.Uniform(br + gap, L - br - gap), rng.Uniform(br + gap, W - br - gap)};
  } while ((s.ball - s.robot.Position()).norm() < rr + br + gap);
  return s;
}

world::TrialStart RandomNearStart(const world::WorldParams& w, Rng& rng) {
  const double rr = w.robot.radius_m, br = w.ball.radius_m, gap = 0.001;
  const double L = w.pitch.length_m, W = w.pitch.width_m;
  for (int attempt = 0; attempt < 20; ++attempt) {
    world::TrialStart s;
    s.robot = {rng.Uniform(rr + gap, L - rr - gap), rng.Uniform(rr + gap, W - rr - gap),
               rng.Uniform(-kPi, kPi)};
    const double d = rr + br + rng.Uniform(0.002, 0.08);
    const double a = s.robot.theta + rng.Uniform(-0.25 * kPi, 0.25 * kPi);
    s.ball = {s.robot.x + d * std::cos(a), s.robot.y + d * std::sin(a)};
    if (s.ball.x() >= br + gap && s.ball.x() <= L - br - gap && s.ball.y() >= br + gap &&
        s.ball.y() <= W - br - gap)
      return s;
  }
  return RandomStart(w, rng);
}

RobustnessReport RunRobustness(const BulletParams& params,
                               std::shared_ptr<const world::RobotModel> model,
                               const RobustnessOptions& o) {
  if (o.trials < 0 || o.steps < 0)
    throw InputError("bullet robustness: trials and steps must be >= 0");
  CheckThreadCount(o.threads, "bullet robustness: threads");
  ThreadPool pool(o.threads);
  // Two backends per worker: even trials in thesis mode, odd ones in physics mode.
  std::vector<std::unique_ptr<BulletBackend>> thesis, physics;
  BulletParams pt = params, pp = params;
  pt.mode = BulletMode::kThesis;
  pp.mode = BulletMode::kPhysics;
  for (int i = 0; i < pool.size(); ++i) {
    thesis.push_back(std::make_unique<BulletBackend>(pt, model));
    physics.push_back(std::make_unique<BulletBackend>(pp, model));
  }
  std::vector<TrialRecord> records(static_cast<std::size_t>(o.trials));
  pool.ParallelFor(records.size(), [&](std::size_t i, int worker) {
    BulletBackend& b = (i % 2 == 0) ? *thesis[worker] : *physics[worker];
    records[i] = RunTrial(b, model->params, o, i);
  });
  RobustnessReport rep;
  Fnv1a hash;
  rep.min_ball_z_m = model->params.ball.radius_m;
  rep.max_ball_z_m = model->params.ball.radius_m;
  for (const TrialRecord& r : records) {
    ++rep.trials;
    rep.steps += r.steps;
    rep.substeps += r.substeps;
    rep.numeric_errors += r.numeric_error;
    rep.outside_pitch += r.outside;
    rep.below_floor += r.below;
    rep.too_deep += r.too_deep;
    rep.robot_wall_ends += r.robot_wall_end;
    rep.goals += r.goal;
    rep.ball_wall_contacts += r.ball_wall;
    rep.robot_ball_contacts += r.robot_ball;
    rep.max_penetration_m = std::max(rep.max_penetration_m, r.max_penetration_m);
    rep.min_ball_z_m = std::min(rep.min_ball_z_m, r.min_ball_z_m);
    rep.max_ball_z_m = std::max(rep.max_ball_z_m, r.max_ball_z_m);
    hash.Add(static_cast<std::uint64_t>(r.last.step));
    hash.Add(static_cast<std::uint64_t>(r.last.termination));
    hash.Add(r.last.robot.x);
    hash.Add(r.last.robot.y);
    hash.Add(r.last.robot.theta);
    hash.Add(r.last.ball.x());
    hash.Add(r.last.ball.y());
    for (double v : r.last.ir) hash.Add(v);
  }
  rep.hash = hash.value();
  return rep;
}

}  // namespace evoball::sim
