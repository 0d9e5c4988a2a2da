#pragma once
/// @file The study plan of `evoball study` (docs/studies.md): a study file (its fields are read
/// by config/study_config.h) expanded into controllers (globs expanded), conditions, factor
/// levels and the study's cells (controller x condition x factor level); and the per-cell trial
/// file that a killed study keeps (DIR/cells/).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/study_config.h"
#include "io/run_folder.h"

namespace evoball::io {

/// A named condition: the backend the controllers run in and its config overrides.
struct StudyCondition {
  std::string name;               ///< its name in the study file (e.g. "sim", "reality")
  std::string backend = "lut";    ///< "lut" or "bullet"
  std::vector<std::string> sets;  ///< "key=value" overrides, in file order
};

/// A factor: one config key swept over values in some or all conditions.
struct StudyFactor {
  std::string key;                      ///< the dotted config key (e.g. "camera.light_level")
  std::vector<std::string> values;      ///< its levels, as YAML scalars
  std::vector<std::string> conditions;  ///< the conditions it applies to (empty: all)
};

/// An `evolve:` block: runs of an experiment config that the study evolves itself, each into
/// DIR/runs/<name>/s<seed>; their best-of-run controllers enter the study.
struct StudyEvolve {
  std::string name;                  ///< its name (default: the config's file stem)
  std::string config;                ///< the experiment config the runs evolve with
  std::vector<std::uint64_t> seeds;  ///< run seeds (non-negative ints, so below 2^31)
  std::vector<std::string> sets;     ///< "key=value" overrides of the runs, in file order
  /// The run folder of seed index i under the study folder dir.
  std::string Folder(const std::string& dir, int i) const;
};

/// One level of a condition: a value (or "" = the config's own) for every factor.
struct StudyLevel {
  std::vector<std::string> values;  ///< one per factor, in factor order
};

/// One cell: a controller in a condition at a level.
struct StudyCell {
  int controller = 0;  ///< index into StudyPlan::controllers
  int condition = 0;   ///< index into StudyPlan::conditions
  int level = 0;       ///< index into StudyPlan::levels[condition]
};

/// A study file, parsed and expanded.
struct StudyPlan {
  std::string file;    ///< the study file
  std::string config;  ///< the experiment config every condition runs
  /// Controller files (globs expanded, sorted), then the evolved best-of-runs as
  /// "runs/<name>/s<seed>/best.sexpr" (relative to the study folder).
  std::vector<std::string> controllers;
  std::vector<StudyEvolve> evolve;              ///< evolve blocks, in file order
  int evolved_begin = 0;                        ///< index of the first evolved controller
  std::vector<StudyCondition> conditions;       ///< in file order; the first is the reference
  std::vector<StudyFactor> factors;             ///< in file order
  std::string design = "crossed";               ///< "crossed" or "one_at_a_time"
  int repeats = 0;                              ///< repeats per start (0: the config's)
  std::uint64_t seed = 1;                       ///< study seed the trial seeds derive from
  std::vector<std::string> metrics;             ///< metric columns, in file order
  int bootstrap = 2000;                         ///< bootstrap replicates per interval
  std::vector<std::vector<StudyLevel>> levels;  ///< per condition, its levels
  std::vector<StudyCell> cells;                 ///< controller-major, then condition, then level
  /// The overrides of a cell's experiment: condition sets, factor values, trials.repeats.
  std::vector<std::string> CellSets(const StudyCell& cell) const;
  /// The file of controller k when the study folder is dir.
  std::string ControllerPath(int k, const std::string& dir) const;
  /// True when factor f applies to condition c.
  bool Applies(int f, int c) const;
};

/// Reads and expands a study file (config::ReadStudyFile, then ExpandStudyPlan); unknown or
/// duplicate keys, bad values and globs that match nothing are InputError naming file, line and
/// key. Paths are relative to the working directory.
StudyPlan ReadStudyPlan(const std::string& path);

/// Expands a study file that was read: globs the controllers (sorted, deduplicated), checks that
/// the configs exist, names the evolved best-of-runs and makes the cells (at most
/// config::kMaxStudyCells); errors name the key's line through file.root.
StudyPlan ExpandStudyPlan(config::StudyFile& file);

/// A stable text of everything that decides the study's results (for --resume checks).
std::string StudyFingerprint(const StudyPlan& plan);

/// One recorded trial of a cell.
struct StudyTrial {
  int trial = 0;               ///< trial index within the cell
  int start = 0;               ///< start index
  int repeat = 0;              ///< repeat index
  std::uint64_t seed = 0;      ///< the trial's seed
  std::vector<double> values;  ///< one per plan metric (NaN where it does not apply)
};

/// The header of trials.csv (and of every cell file).
std::string StudyTrialsHeader(const StudyPlan& plan);
/// A cell's rows of trials.csv (no header), numbers in shortest round-trip form.
std::string FormatStudyTrialRows(const StudyPlan& plan, int cell,
                                 const std::vector<StudyTrial>& trials);
/// Parses a cell file (header plus rows) back; InputError naming the file on a mismatch.
std::vector<StudyTrial> ParseStudyCellFile(const StudyPlan& plan, int cell, const std::string& text,
                                           const std::string& path);
/// The cell file's path under the study folder: DIR/cells/NNNNN.csv.
std::string StudyCellPath(const std::string& dir, int cell);

}  // namespace evoball::io

namespace evoball::io {

/// Where a study's numbers came from, for summary.json and summary.md.
struct StudyProvenance {
  std::string commit;  ///< the evoball commit that ran it
  std::string task;    ///< the config's task name
  /// Key of the trial-seed stream: the study's evaluation seed is
  /// DeriveSeed(seed, {kStudySeedKey}).
  std::uint64_t evaluation_seed = 0;
  /// One resolved experiment config per condition level.
  struct Resolved {
    int condition = 0;               ///< condition index
    int level = 0;                   ///< level index
    std::string config_hash;         ///< FNV-1a 64 of the resolved YAML
    std::vector<InputRecord> files;  ///< the tables, sensors and children it read, hashed
  };
  std::vector<Resolved> resolved;  ///< in condition, level order
  /// Warnings about the inputs (a hierarchical controller that records no children).
  std::vector<std::string> warnings;
};

/// Key of the study's trial-seed stream ("STUDY" in ASCII); no evolution or selection stream
/// starts with it.
inline constexpr std::uint64_t kStudySeedKey = 0x5354554459ull;

}  // namespace evoball::io
