#pragma once
/// @file Reading and writing the virtual-sensor characterisation tables (world/
/// sensor_characterisation.h) as YAML, one file per sensor. Format: docs/formats.md, section
/// "Virtual-sensor tables"; defaults and their provenance: data/sensors/ and data/README.md.
/// Errors (wrong dimensions, probabilities outside [0, 1], unknown class or factor names, a
/// class no entry covers) are InputError naming file, line and key.

#include <memory>
#include <string>
#include <string_view>

#include "config/config_reader.h"
#include "world/sensor_characterisation.h"

namespace evoball::io {

/// Parses a detector table; `sensor` ("ball_detector" or "goal_detector") must match the file's
/// `sensor:` key. name is used in messages in place of a file name.
world::DetectorCharacterisation ParseDetectorTable(const std::string& text, const std::string& name,
                                                   std::string_view sensor);
/// Parses a ball-position table (`sensor: ball_position`).
world::PositionCharacterisation ParsePositionTable(const std::string& text,
                                                   const std::string& name);

/// Reads a detector table file (see ParseDetectorTable).
world::DetectorCharacterisation ReadDetectorTable(const std::string& path, std::string_view sensor);
/// Reads a ball-position table file.
world::PositionCharacterisation ReadPositionTable(const std::string& path);

/// YAML text of a detector table, one explicit entry per image class (reads back identically).
std::string FormatDetectorTable(const world::DetectorCharacterisation& table,
                                std::string_view sensor);
/// YAML text of a ball-position table, one explicit entry per image class.
std::string FormatPositionTable(const world::PositionCharacterisation& table);

/// Writes a detector table atomically (temporary file, then rename).
void WriteDetectorTable(const std::string& path, const world::DetectorCharacterisation& table,
                        std::string_view sensor);
/// Writes a ball-position table atomically.
void WritePositionTable(const std::string& path, const world::PositionCharacterisation& table);

/// Where the three tables are; the defaults are the shipped tables, relative to the project root.
struct SensorTablePaths {
  std::string ball_detector = "data/sensors/default_ball_detector.yaml";  ///< ball detector
  std::string goal_detector = "data/sensors/default_goal_detector.yaml";  ///< goal detector
  std::string ball_position = "data/sensors/default_ball_position.yaml";  ///< position sensor
};

/// Reads a `sensor_tables:` config mapping (keys ball_detector, goal_detector, ball_position:
/// file paths) over the defaults; unknown keys are errors.
SensorTablePaths ReadSensorTablePaths(config::ConfigReader& section);

/// Loads all three tables, ready to share between workers.
std::shared_ptr<const world::SensorCharacterisation> LoadSensorCharacterisation(
    const SensorTablePaths& paths);

}  // namespace evoball::io
