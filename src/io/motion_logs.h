#pragma once
/// @file Logs of real motion for calibration (docs/formats.md, "Odometry log" and "Ball
/// roll-out log"): an overhead tracker's robot poses with the commanded wheel levels, and
/// tracked ball positions of free roll-outs and wall bounces. Readers check the whole file and
/// name file, line and column on bad input.

#include <string>
#include <vector>

#include "sim/bullet/ball_fit.h"
#include "sim/lut/odometry_fit.h"

namespace evoball::io {

/// Reads an odometry log: header `t_s,x_m,y_m,theta_rad,left,right` (any order), one row per
/// tracked pose; left/right are speed-level indices 0..7 or `-` (no command: the robot was
/// moved by hand or stopped logging). Times must increase.
std::vector<sim::OdometryLogRow> ReadOdometryLog(const std::string& path);

/// Formats rows as an odometry log (for tests and simulated logs).
std::string FormatOdometryLog(const std::vector<sim::OdometryLogRow>& rows);

/// Reads a ball log: header `run,t_s,x_m,y_m` (any order), one row per tracked ball position;
/// rows of a run are contiguous and their times increase.
std::vector<sim::BallLogRow> ReadBallLog(const std::string& path);

/// Formats rows as a ball log.
std::string FormatBallLog(const std::vector<sim::BallLogRow>& rows);

/// A YAML document with a `bullet:` section from a ball fit (the estimated keys only, each with
/// its interval as a comment) under comment lines of provenance, which config::ReadBulletParams
/// reads. Throws InputError (file log_name) when the estimates are out of the backend's ranges.
std::string FormatBallFitYaml(const sim::BallFit& fit, double inertia_factor,
                              const std::string& provenance, const std::string& log_name);

}  // namespace evoball::io
