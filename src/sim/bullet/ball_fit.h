#pragma once
/// @file The bullet ball's rolling resistance, wall restitution and floor (sliding) friction
/// from tracked ball positions (docs/bullet.md, "Calibration from a roll-out log"). The fit
/// estimates the parameters as the backend uses them: a rolling ball decelerates at
/// a = Crr g / (1 + k) (k = ball_inertia_factor); at a wall its normal speed reverses and is
/// scaled by e; the rebounding ball, still spinning towards the wall, slides, and floor friction
/// decelerates it at mu g until it rolls again; a ball launched without spin slides at mu g
/// until it rolls, which is where mu is measured (a rebound's slide lasts milliseconds).

#include <span>
#include <string>
#include <vector>

#include "core/types.h"

namespace evoball::sim {

/// One tracked ball position.
struct BallLogRow {
  int run = 0;           ///< roll-out number (in order of appearance)
  std::string run_name;  ///< the run as written in the log
  double t_s = 0.0;      ///< time, s
  Vec2 position{0, 0};   ///< ball centre on the pitch, m
  int line = 0;          ///< line in the log file
};

/// Geometry and settings of the fit.
struct BallFitOptions {
  double inertia_factor = 2.0 / 3.0;   ///< k = I / (m r^2) of the ball (bullet.ball_inertia_factor)
  double ball_radius_m = 0.0325;       ///< ball radius, m
  double pitch_length_m = 0.8;         ///< walls at x = 0 and x = length, m
  double pitch_width_m = 0.7;          ///< walls at y = 0 and y = width, m
  double contact_margin_m = 0.01;      ///< a closest approach within radius + this is a bounce, m
  int min_rolling_points = 10;         ///< fewest positions of a free-rolling segment
  double min_impact_speed_mps = 0.25;  ///< slower bounces are skipped (biased fits), m/s
  double gravity_mps2 = 9.81;          ///< g, m/s^2
};

/// An estimate with its 95% confidence interval over the independent pieces it pools.
struct FitEstimate {
  double value = 0.0;  ///< mean of the per-piece estimates
  double lo = 0.0;     ///< lower end of the 95% interval (Student t over pieces)
  double hi = 0.0;     ///< upper end
  int pieces = 0;      ///< rolling segments or bounces pooled (0: not estimated)
};

/// One bounce's fit.
struct BounceFit {
  int run = 0;              ///< roll-out
  double t_impact_s = 0;    ///< impact time, s
  double v_in_mps = 0.0;    ///< normal approach speed at impact, m/s
  double v_out_mps = 0.0;   ///< normal rebound speed just after impact, m/s
  double flight_s = 0.0;    ///< time at the rebound speed before the ball rolls, s
  double v_roll_mps = 0.0;  ///< normal speed once rolling again, m/s
};

/// One sliding start (a ball launched without spin).
struct SlideFit {
  int run = 0;              ///< roll-out
  double slide_s = 0.0;     ///< sliding time from the first position, s
  double decel_mps2 = 0.0;  ///< deceleration while sliding (mu g), m/s^2
};

/// The fit of a log.
struct BallFit {
  FitEstimate deceleration_mps2;              ///< rolling deceleration a, m/s^2
  FitEstimate rolling_resistance;             ///< Crr = a (1 + k) / g
  FitEstimate restitution;                    ///< ball-wall restitution e
  FitEstimate floor_friction;                 ///< ball-floor Coulomb friction mu
  int runs = 0;                               ///< roll-outs in the log
  std::vector<double> segment_decelerations;  ///< per free-rolling segment, m/s^2
  std::vector<BounceFit> bounces;             ///< per bounce
  std::vector<SlideFit> slides;               ///< per sliding start
  std::vector<std::string> warnings;          ///< pieces skipped and why
};

/// Two-sided 95% Student t quantile for df degrees of freedom (df >= 1).
double StudentT975(int df) noexcept;

/// Mean and 95% t-interval of independent estimates (one value: a zero-width interval).
FitEstimate PoolEstimates(std::span<const double> values);

/// Fits the log. Throws InputError (the log's name as file) when no free-rolling segment is
/// long enough to estimate the deceleration.
BallFit FitBallLog(std::span<const BallLogRow> rows, const BallFitOptions& options,
                   const std::string& log_name);

}  // namespace evoball::sim
