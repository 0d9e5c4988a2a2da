#pragma once
/// @file `evoball report` (docs/replay.md): one self-contained HTML page for a run folder
/// (docs/run-folder.md: fitness curves of stats.csv as figure 8.2 in inline SVG, the best-of-run
/// trials table, the best trajectory in the replay viewer) or a study folder (docs/results/<study>
/// or an `evoball transfer --out` folder: summary.md, its CSV tables, the first controller's
/// trajectories in both backends).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gp/evolution.h"
#include "report/replay_page.h"
#include "world/params.h"

namespace evoball::report {

/// What a report folder holds.
enum class ReportKind {
  kRun,    ///< an `evoball evolve` run folder (stats.csv)
  kStudy,  ///< a study folder (summary.md and/or CSV tables, no stats.csv)
};

/// The kind of folder dir is; InputError naming the folder when it is missing, not a folder, or
/// has neither stats.csv nor summary.md nor any *.csv.
ReportKind DetectReportKind(const std::string& dir);

/// A CSV file as text cells: '#' comment lines before the header, the header and the rows.
struct CsvTable {
  std::vector<std::string> comments;           ///< leading '#' lines without the '#'
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< data rows (each as long as the header)
};

/// Parses CSV text (double-quoted fields allowed); InputError(name, line) for a row whose field
/// count differs from the header's or a file without a header.
CsvTable ParseCsvTable(std::string_view text, const std::string& name);

/// An HTML table of at most max_rows rows (a note says how many were left out); numbers are
/// right-aligned and shortened to 4 significant digits past the point.
std::string CsvTableHtml(const CsvTable& table, std::size_t max_rows);

/// Inline SVG of best, mean and median fitness per generation (thesis figure 8.2), with axes,
/// ticks and a legend. InputError when stats is empty.
std::string FitnessCurvesSvg(const std::vector<gp::GenerationStats>& stats, std::string_view title);

/// The Markdown subset evoball writes (headings, paragraphs, '-' lists, pipe tables, `code`,
/// **bold**) as HTML; everything else is shown as escaped text.
std::string MarkdownToHtml(std::string_view markdown);

/// Trajectory files a report embeds: a run's best_trajectory.csv (when present); a study's
/// trajectories/<controller>-<backend>.csv of its first controller (all its backends), if any.
std::vector<std::string> ReportTrajectoryFiles(const std::string& dir, ReportKind kind);

/// The config the report's camera frames are rendered with: a run's config.yaml; for a study
/// the "- config: `X`" line of its summary.md when X exists, else "" (defaults).
std::string ReportConfigPath(const std::string& dir, ReportKind kind);

/// The whole page for dir (reads its files); tracks are the trajectories of
/// ReportTrajectoryFiles, with or without frames, shown in the replay viewer over world, with the
/// goal's first stripe black when goal_starts_black (the scene's appearance), else blue.
std::string FormatReportPage(const std::string& dir, ReportKind kind,
                             const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, bool goal_starts_black);

}  // namespace evoball::report
