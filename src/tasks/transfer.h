#pragma once
/// @file Reality-gap analysis (thesis 8.3.1, 8.4.1, 8.5.1, 8.6.1, 8.7): the same controllers
/// evaluated in two backends, compared per controller (fitness per trial, Welch's t-test, effect
/// size, behaviour metrics, virtual-sensor confusion against geometric ground truth) and across
/// controllers (the Sim2Real correlation of mean fitness).

#include <string>
#include <vector>

#include "tasks/behaviour.h"
#include "tasks/fitness.h"
#include "tasks/trial.h"
#include "world/params.h"

namespace evoball::tasks {

/// A detector's confusion counts against ground truth, step by step.
struct Confusion {
  int true_positive = 0;   ///< fired, object visible
  int false_positive = 0;  ///< fired, object not visible
  int true_negative = 0;   ///< silent, object not visible
  int false_negative = 0;  ///< silent, object visible
  /// Proportion correct (NaN with no steps).
  double Accuracy() const;
  /// Share of visible-object steps missed (NaN when never visible).
  double MissRate() const;
};

/// Turning rate from which a step counts as turning for SensorAgreement, rad/s (45 deg/s).
inline constexpr double kTurningRateRadPerS = 0.7853981633974483;

/// Ball and goal detector confusion along recorded trajectories.
struct SensorAgreement {
  Confusion ball;          ///< ball detector against world::ComputeView's ball visibility
  Confusion goal;          ///< goal detector against the goal's visibility
  Confusion goal_turning;  ///< goal detector on steps turning at >= kTurningRateRadPerS
  Confusion goal_steady;   ///< goal detector on the other steps (and each trial's first point)
};

/// Compares each recorded step's detector outputs with what the geometry says is visible; a
/// step's turning rate is its heading change since the previous point over control_step_s (s).
SensorAgreement MeasureSensorAgreement(const std::vector<TrialRecord>& records,
                                       const world::WorldParams& world,
                                       double control_step_s = 0.2);

/// The goal detector's miss rate on one trial's turning steps (as SensorAgreement::goal_turning:
/// steps turning at >= kTurningRateRadPerS with the goal visible); NaN when there is none.
double GoalMissRateTurning(const TrialRecord& record, const world::WorldParams& world,
                           double control_step_s = 0.2);

/// One controller's trials in one backend.
struct BackendRun {
  std::string backend;                      ///< "lut" or "bullet"
  std::vector<TrialRecord> records;         ///< every trial, with trajectories
  std::vector<BehaviourMetrics> behaviour;  ///< per trial
  Verdicts verdicts;                        ///< the task's verdicts over the trials
  SensorAgreement sensors;                  ///< virtual-sensor confusion along the trajectories
  double mean = 0.0;                        ///< mean trial fitness
  double sd = 0.0;                          ///< sample sd of trial fitness
  /// Trial fitnesses in trial order.
  std::vector<double> Fitnesses() const;
};

/// One controller in both backends.
struct ControllerTransfer {
  std::string controller;  ///< its file
  BackendRun from;         ///< the backend it was evolved in
  BackendRun to;           ///< the backend it is carried to
  double t = 0.0;          ///< Welch's t (from - to)
  double df = 0.0;         ///< Welch-Satterthwaite degrees of freedom
  double p = 1.0;          ///< two-sided p-value
  double hedges_g = 0.0;   ///< effect size (from - to), pooled sd, small-sample corrected
};

/// Fills the statistics of a transfer from its two runs (behaviour, verdicts, sensors, tests).
void AnalyseTransfer(Task task, const world::WorldParams& world, double control_step_s,
                     ControllerTransfer* transfer);

/// The Sim2Real correlation over controllers: Pearson r of mean fitness in `from` against
/// `to`, and its p-value (r = NaN with fewer than three controllers or constant fitness).
struct Sim2Real {
  double r = 0.0;  ///< Pearson correlation
  double p = 1.0;  ///< two-sided p-value
  int n = 0;       ///< controllers
};

/// Sim2Real correlation of the controllers' mean fitnesses.
Sim2Real Sim2RealCorrelation(const std::vector<ControllerTransfer>& transfers);

}  // namespace evoball::tasks
