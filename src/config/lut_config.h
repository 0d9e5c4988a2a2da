#pragma once
/// @file Config for the lut backend: the `lut:` section (docs/lut.md), the table paths of a
/// `tables:` section, and the reference model of
/// `evoball calibrate` (data/reference_model.yaml). Errors name file, line and key.

#include <memory>
#include <string>

#include "config/config_reader.h"
#include "sim/lut/calibration.h"
#include "sim/lut/factory.h"
#include "world/model.h"
#include "world/params.h"

namespace evoball::config {

/// Reads a `lut:` mapping over the defaults (ball_model: box|ball|impossiball, `ball:` and
/// `impossiball:` children, noise switches, ...); checks ranges; calls section.Finish().
sim::LutParams ReadLutParams(ConfigReader& section);

/// Paths of the four tables a RobotModel needs.
struct TablePaths {
  std::string ir_wall = "data/ir_wall.txt";    ///< IR table of the wall
  std::string ir_ball = "data/ir_ball.txt";    ///< IR table of the ball
  std::string ir_noise = "data/ir_noise.txt";  ///< IR noise table
  std::string odometry = "data/odometry.txt";  ///< odometry table
};

/// Reads a `tables:` mapping (ir_wall, ir_ball, ir_noise, odometry: paths, relative to the
/// working directory) over the defaults data/ir_*.txt, data/odometry.txt; calls Finish().
TablePaths ReadTablePaths(ConfigReader& section);

/// Reads the reference model (`ir:` and `wheels:` children) over the built-in defaults.
sim::ReferenceModel ReadReferenceModel(ConfigReader& root);
/// Reads a reference-model YAML file; calls Finish().
sim::ReferenceModel LoadReferenceModel(const std::string& path);
/// The reference model as YAML (readable by LoadReferenceModel), with a provenance comment.
std::string FormatReferenceModel(const sim::ReferenceModel& model, const std::string& provenance);

}  // namespace evoball::config
