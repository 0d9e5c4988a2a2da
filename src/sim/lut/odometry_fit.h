#pragma once
/// @file The odometry table from tracked robot poses (thesis section 5.3's protocol with an
/// overhead tracker in place of the on-board odometry): every control step of a log is turned
/// back into the two wheel movements of the arc model (table 5.1), and per command the mean and
/// standard deviation of each wheel's movement make the 8 x 8 table lut and bullet read.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"
#include "world/odometry_model.h"
#include "world/params.h"

namespace evoball::sim {

/// One row of an odometry log: a tracked pose and the command that follows it.
struct OdometryLogRow {
  double t_s = 0.0;  ///< time of the pose, s
  Pose2 pose;        ///< robot centre and heading on the pitch, m and rad
  int left = -1;     ///< left speed-level index 0..7 commanded from t_s to the next row (-1: none)
  int right = -1;    ///< right speed-level index 0..7 (-1 with left: no command)
  int line = 0;      ///< line in the log file (for messages)
};

/// How the log is read.
struct OdometryFitOptions {
  double step_s = 0.2;          ///< the control step, s: consecutive rows must be this far apart
  double step_tolerance = 0.1;  ///< accepted relative deviation of a row interval from step_s
  double wheel_base_m = 0.053;  ///< distance between the wheels, m (world.robot.wheel_base_m)
  double tracker_sd_m = 0.0;    ///< tracker position noise per axis, m (its variance is removed)
  double tracker_sd_rad = 0.0;  ///< tracker heading noise, rad
  int min_samples = 10;         ///< fewer steps of a command than this give a warning
};

/// The fit of one command.
struct OdometryCellFit {
  int samples = 0;           ///< steps of this command used
  double arc_mean_m = 0.0;   ///< mean path length of the centre per step, m
  double arc_sd_m = 0.0;     ///< its standard deviation, m (as measured, tracker noise included)
  double turn_mean_rad = 0;  ///< mean heading change per step, rad
  double turn_sd_rad = 0.0;  ///< its standard deviation, rad (as measured)
};

/// The fitted table and what went into it.
struct OdometryFit {
  world::OdometryTable table;  ///< wheel movements per command (sd with tracker noise removed)
  std::array<std::array<OdometryCellFit, world::kNumSpeedLevels>, world::kNumSpeedLevels>
      cells{};                        ///< [left][right]
  int steps_used = 0;                 ///< steps that went into the table
  int steps_skipped = 0;              ///< rows whose interval was not one control step
  std::vector<std::string> warnings;  ///< thin cells, noise larger than the spread
};

/// Wheel movements (m) of one step from the poses at its start and end, inverting the arc
/// model: the centre's path length by least squares on both displacement components, the turn
/// from the headings.
void WheelMovementsFromPoses(const Pose2& start, const Pose2& end, double wheel_base_m,
                             double* d_left_m, double* d_right_m, double* arc_m,
                             double* turn_rad) noexcept;

/// Fits the table. Throws InputError (the log's name as file, the line of the first row) when
/// a command never occurs: every cell must be measured.
OdometryFit FitOdometryTable(std::span<const OdometryLogRow> rows,
                             const OdometryFitOptions& options, const std::string& log_name);

}  // namespace evoball::sim
