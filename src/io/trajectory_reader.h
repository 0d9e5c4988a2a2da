#pragma once
/// @file Reading trajectory files back (`evoball eval --out`, `evoball transfer --out`,
/// best_trajectory.csv of `evoball evolve`): the CSV `evoball_trajectory_csv` and the JSON
/// `evoball_trajectory_json` with points, both of format version kTrajectoryFormatVersion
/// (docs/experiments.md). Any other name or version, a missing column or a bad number is an
/// InputError naming the file, line and column.

#include <string>
#include <string_view>
#include <vector>

#include "io/trajectory.h"
#include "tasks/trial.h"

namespace evoball::io {

/// A trajectory file as read: its meta line and each trial's recorded steps (outcome fields are
/// left at their defaults; the trajectory formats do not carry them).
struct TrajectoryFile {
  std::string name;                        ///< where it came from (path or label)
  TrajectoryMeta meta;                     ///< task, backend, controller, seed, steps, fitness
  std::vector<tasks::TrialRecord> trials;  ///< trials in file order, each with >= 1 point
};

/// Parses trajectory text: JSON when its first non-blank character is '{', else CSV. name is
/// used in errors.
TrajectoryFile ParseTrajectory(std::string_view text, const std::string& name);

/// Reads and parses a trajectory file.
TrajectoryFile LoadTrajectory(const std::string& path);

}  // namespace evoball::io
