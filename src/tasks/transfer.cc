#include "tasks/transfer.h"

#include <cmath>
#include <limits>

#include "core/statistics.h"
#include "core/types.h"
#include "world/visibility.h"

namespace evoball::tasks {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void Count(bool fired, bool visible, Confusion* c) {
  if (fired && visible) ++c->true_positive;
  if (fired && !visible) ++c->false_positive;
  if (!fired && !visible) ++c->true_negative;
  if (!fired && visible) ++c->false_negative;
}

}  // namespace

double Confusion::Accuracy() const {
  const int n = true_positive + false_positive + true_negative + false_negative;
  return n ? static_cast<double>(true_positive + true_negative) / n : kNan;
}

double Confusion::MissRate() const {
  const int visible = true_positive + false_negative;
  return visible ? static_cast<double>(false_negative) / visible : kNan;
}

SensorAgreement MeasureSensorAgreement(const std::vector<TrialRecord>& records,
                                       const world::WorldParams& world, double control_step_s) {
  SensorAgreement a;
  const double turn_per_step = kTurningRateRadPerS * control_step_s;
  for (const TrialRecord& r : records) {
    // point 0 is the initial state: its readings were taken before any step, like the others.
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const TrajectoryPoint& p = r.points[i];
      const world::CameraView view = world::ComputeView(world, p.robot, &p.ball);
      const bool goal_fired = p.sensors.goal_detector > 0.5;
      Count(p.sensors.ball_detector > 0.5, view.ball.visible(), &a.ball);
      Count(goal_fired, view.goal.visible(), &a.goal);
      const bool turning =
          i > 0 &&
          std::abs(WrapAngle(p.robot.theta - r.points[i - 1].robot.theta)) >= turn_per_step;
      Count(goal_fired, view.goal.visible(), turning ? &a.goal_turning : &a.goal_steady);
    }
  }
  return a;
}

double GoalMissRateTurning(const TrialRecord& record, const world::WorldParams& world,
                           double control_step_s) {
  return MeasureSensorAgreement({record}, world, control_step_s).goal_turning.MissRate();
}

std::vector<double> BackendRun::Fitnesses() const {
  std::vector<double> f;
  for (const TrialRecord& r : records) f.push_back(r.outcome.fitness);
  return f;
}

void AnalyseTransfer(Task task, const world::WorldParams& world, double control_step_s,
                     ControllerTransfer* transfer) {
  for (BackendRun* run : {&transfer->from, &transfer->to}) {
    run->behaviour.clear();
    std::vector<TrialOutcome> outcomes;
    for (const TrialRecord& r : run->records) {
      run->behaviour.push_back(ComputeBehaviour(r, control_step_s));
      outcomes.push_back(r.outcome);
    }
    run->verdicts = Judge(task, outcomes);
    run->sensors = MeasureSensorAgreement(run->records, world, control_step_s);
    const std::vector<double> f = run->Fitnesses();
    run->mean = Mean(f);
    run->sd = SampleSd(f);
  }
  const std::vector<double> a = transfer->from.Fitnesses(), b = transfer->to.Fitnesses();
  if (a.size() >= 2 && b.size() >= 2) {
    const WelchResult w = WelchTTest(a, b);
    transfer->t = w.t;
    transfer->df = w.df;
    transfer->p = w.p_two_sided;
    transfer->hedges_g = HedgesG(a, b);
  } else {
    transfer->t = transfer->df = transfer->hedges_g = kNan;
    transfer->p = kNan;
  }
}

Sim2Real Sim2RealCorrelation(const std::vector<ControllerTransfer>& transfers) {
  Sim2Real s;
  s.n = static_cast<int>(transfers.size());
  std::vector<double> x, y;
  for (const auto& t : transfers) {
    x.push_back(t.from.mean);
    y.push_back(t.to.mean);
  }
  if (s.n < 3 || SampleSd(x) == 0.0 || SampleSd(y) == 0.0) {
    s.r = kNan;
    s.p = kNan;
    return s;
  }
  s.r = PearsonR(x, y);
  s.p = PearsonP(s.r, s.n);
  return s;
}

}  // namespace evoball::tasks
