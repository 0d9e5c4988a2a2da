#pragma once
/// @file The results folder of `evoball transfer` (docs/transfer.md): per-trial and
/// per-controller CSV tables and a Markdown summary with the table the thesis would print.

#include <string>
#include <vector>

#include "tasks/fitness.h"
#include "tasks/transfer.h"

namespace evoball::report {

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
};

/// trials.csv: one row per controller, backend and trial with fitness, verdict and behaviour.
std::string FormatTransferTrialsCsv(const std::vector<tasks::ControllerTransfer>& transfers,
                                    tasks::Task task);
/// controllers.csv: one row per controller: both backends' mean and sd, Welch's t, df, p,
/// Hedges' g, success counts, behaviour medians and detector accuracies.
std::string FormatTransferControllersCsv(const std::vector<tasks::ControllerTransfer>& transfers,
                                         tasks::Task task);
/// summary.md: the study, the per-controller table, the Sim2Real correlation.
std::string FormatTransferSummary(const std::vector<tasks::ControllerTransfer>& transfers,
                                  tasks::Task task, const tasks::Sim2Real& sim2real,
                                  const TransferStudyInfo& info);

}  // namespace evoball::report
