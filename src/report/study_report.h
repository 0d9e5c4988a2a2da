#pragma once
/// @file The summaries of `evoball study` (docs/studies.md): cells.csv (per-cell means with
/// percentile-bootstrap intervals), and summary.json / summary.md with the per-controller tests
/// between each condition and the reference condition (Welch, Mann-Whitney with Holm's
/// correction over the controllers, Hedges' g with its interval) and the transferability rank
/// correlation (Spearman over controllers) with its interval, plus provenance.

#include <string>
#include <vector>

#include "io/study_file.h"

namespace evoball::report {

/// The study's trials, per cell (as Study::LoadCells returns them).
using StudyCells = std::vector<std::vector<io::StudyTrial>>;

/// cells.csv: one row per cell with n, mean, sd and the 95% bootstrap interval of each metric.
std::string FormatStudyCellsCsv(const io::StudyPlan& plan, const StudyCells& cells);
/// summary.json: plan, provenance, per-cell statistics and the comparisons.
std::string FormatStudySummaryJson(const io::StudyPlan& plan, const io::StudyProvenance& provenance,
                                   const StudyCells& cells);
/// summary.md: the same, as tables.
std::string FormatStudySummaryMarkdown(const io::StudyPlan& plan,
                                       const io::StudyProvenance& provenance,
                                       const StudyCells& cells);
/// The sentence that says how trial seeds are derived and why they are held out.
std::string StudySeedStatement(const io::StudyPlan& plan, const io::StudyProvenance& provenance);

}  // namespace evoball::report
