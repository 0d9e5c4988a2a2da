#pragma once
/// @file The results folder of `evoball transfer` (docs/transfer.md): per-trial and
/// per-controller CSV tables and a Markdown summary with the table the thesis would print.

#include <string>
#include <vector>

#include "tasks/fitness.h"
#include "tasks/transfer.h"

namespace evoball::report {

/// A data file one side of a study read (a table, a sensor table, a trained sensor).
struct StudyInput {
  std::string role;  ///< its config key, e.g. "tables.ir_wall", "sensors.goal_detector"
  std::string path;  ///< the file read
  std::string hash;  ///< FNV-1a 64 of its bytes, 16 hex digits
};

/// What the study was (printed at the top of the summary).
struct TransferStudyInfo {
  std::string config;                   ///< the experiment config
  std::string task;                     ///< its task name
  std::string command;                  ///< the command line that made it
  std::uint64_t seed = 0;               ///< run seed
  std::vector<std::string> from_sets;   ///< overrides applied to the `from` backend
  std::vector<std::string> to_sets;     ///< overrides applied to the `to` backend
  std::vector<std::string> ablations;   ///< ablation flags that were on (e.g. "--no-blur")
  std::string from_sensors = "tables";  ///< the `from` backend's sensors.source (tables, live)
  std::string to_sensors = "tables";    ///< the `to` backend's sensors.source
  std::vector<StudyInput> from_inputs;  ///< the files the `from` backend read
  std::vector<StudyInput> to_inputs;    ///< the files the `to` backend read
  /// Flags or overrides that could not change one side ("`--no-blur`: no effect on lut: ...").
  std::vector<std::string> warnings;
};

/// trials.csv: one row per controller, backend and trial with fitness, verdict and behaviour.
std::string FormatTransferTrialsCsv(const std::vector<tasks::ControllerTransfer>& transfers,
                                    tasks::Task task);
/// controllers.csv: one row per controller: both backends' mean and sd, Welch's t, df, p,
/// Hedges' g, success counts, behaviour medians and detector accuracies.
std::string FormatTransferControllersCsv(const std::vector<tasks::ControllerTransfer>& transfers,
                                         tasks::Task task);
/// summary.md: the study (with its warnings), the per-controller table, the Sim2Real
/// correlation and the files each side read, with their hashes.
std::string FormatTransferSummary(const std::vector<tasks::ControllerTransfer>& transfers,
                                  tasks::Task task, const tasks::Sim2Real& sim2real,
                                  const TransferStudyInfo& info);

}  // namespace evoball::report
