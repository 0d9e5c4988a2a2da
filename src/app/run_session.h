#pragma once
/// @file The run lifecycle of `evoball evolve`, for plain and MPI island runs alike: validation
/// before anything is written, the run folder (created or resumed, and locked), provenance,
/// stats.csv, best.sexpr, checkpoints, the best-of-run's labelled figures and artifacts, Ctrl-C,
/// and the finish and failure paths (docs/run-folder.md). The engine loop stays with the caller.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/run_config.h"
#include "gp/evolution.h"
#include "gp/tree.h"
#include "io/run_folder.h"
#include "tasks/experiment.h"

namespace evoball::app {

/// The key the held-out check's trial seed is derived with (Rng::Derive(run seed, {key})).
inline constexpr std::uint64_t kHeldOutKey = 0x68656c646f7574ULL;  // "heldout"

/// The trial seed of the held-out check of a run with run_seed: disjoint from the trials of the
/// evolution and of the best-of-run selection.
std::uint64_t HeldOutSeed(std::uint64_t run_seed);

/// One generation's progress, as every evolve (local, MPI, Python) shows and logs it.
struct GenerationProgress {
  int generation = 0;             ///< last completed generation
  int total = 0;                  ///< last generation of the run
  double best = 0.0;              ///< best fitness of the run so far
  double mean = 0.0;              ///< mean fitness of the current population
  double evals_per_second = 0.0;  ///< fitness evaluations per second of wall time [1/s]
  double eta_seconds = -1.0;      ///< estimated time to the end [s]; negative when unknown
  long long evaluations = 0;      ///< fitness evaluations of this generation
  double seconds = 0.0;           ///< wall time of this generation [s]
};

/// "1:02:03", "4:05" or "7s" for a duration [s]; "?" when negative.
std::string FormatDuration(double seconds);
/// The progress text without line ending, e.g. "gen 12/50  best 60  mean 41.25  830 evals/s
/// ETA 42s".
std::string FormatProgress(const GenerationProgress& progress);

/// Where a session shows what it logs (either may be empty; log.txt gets every line anyway).
struct RunReporter {
  std::function<void(const GenerationProgress&)> progress;  ///< after every generation
  std::function<void(const std::string&)> message;          ///< start and interruption lines
};

/// What a run starts from (the flags of `evoball evolve`).
struct RunOptions {
  std::string config;                     ///< CONFIG.yaml; optional when resuming
  std::vector<std::string> sets;          ///< --set key=value, in order
  std::optional<std::uint64_t> seed;      ///< --seed
  std::string out;                        ///< --out DIR; empty: the default folder
  std::string resume;                     ///< --resume DIR; empty: a new run
  bool force = false;                     ///< --force
  std::vector<std::string> command_line;  ///< argv for the provenance
  std::string version;                    ///< build version for the provenance
  std::string commit;                     ///< build commit for the provenance
};

/// One run of an experiment into a run folder. The owner (plain evolve, or MPI rank 0) writes
/// the folder; other MPI ranks only validate and evolve.
class RunSession {
 public:
  /// Validates everything a run needs without writing: resolves the config (new, or the saved
  /// one of --resume against the flags), builds the experiment, reads the run keys. An owner that
  /// resumes also opens (and locks) the folder and reads its checkpoint. InputError on bad input.
  RunSession(const RunOptions& options, bool owner);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  /// The experiment the config describes.
  tasks::Experiment& experiment() { return *experiment_; }
  /// The run keys (seed, checkpoint interval, stop rule).
  const config::RunConfig& run() const { return run_; }
  /// The resolved config's text (config.yaml).
  const std::string& config_text() const { return config_text_; }
  /// The name errors about the config carry.
  const std::string& config_name() const { return config_name_; }
  /// True for --resume.
  bool resuming() const { return !options_.resume.empty(); }
  /// The saved checkpoint.state text (owner, resuming only).
  const std::string& checkpoint_text() const { return checkpoint_text_; }
  /// The fitness at which the run stops: the lower of the experiment's maximum (when
  /// stop_at_max_fitness and the maximum is finite) and stop_at_fitness (when > 0); none when
  /// neither applies (an unbounded task without stop_at_fitness never stops early).
  std::optional<double> TargetFitness() const;

  /// Owner: creates (new run) or continues (resume) the folder and records provenance
  /// "running" with threads worker threads. InputError (nothing touched) when the folder is
  /// refused or held by another process.
  void Begin(int threads);
  /// The run folder (after Begin).
  io::RunFolder& folder();
  /// Appends a line to the run's log.
  void Log(const std::string& line);
  /// Where progress and messages are shown from now on.
  void SetReporter(RunReporter reporter) { reporter_ = std::move(reporter); }
  /// Logs (time-stamped) and shows the start line: "evolving TASK (seed S, WORKERS) into DIR",
  /// or "resuming TASK from generation G (seed S, WORKERS) in DIR"; workers e.g. "2 threads".
  void Announce(const std::string& workers, int from_generation);
  /// Logs (time-stamped) and shows a message line.
  void Message(const std::string& line);
  /// Logs (time-stamped) and shows one generation's progress: s is its statistics row (merged
  /// over islands under MPI), best the run's best fitness so far. The ETA comes from this
  /// process's mean generation time.
  void ReportGeneration(const gp::GenerationStats& s, double best);

  /// After each generation: stats.csv and best.sexpr (generation and fitness only: nothing is
  /// re-simulated).
  void RecordGeneration(const std::vector<gp::GenerationStats>& stats, const gp::Individual& best,
                        int generation);
  /// Writes a checkpoint file (fsynced, atomic).
  void WriteCheckpoint(const std::string& name, const std::string& content);

  /// The finished run: judges best_of_run once on held-out trials, writes best.sexpr with the
  /// labelled figures, the experiment's artifacts (over the same held-out trials) and provenance
  /// "finished", and logs the figures. Returns the labelled lines for stdout ("run folder:",
  /// "evolution best:", "best fitness:", "held out:").
  std::string Finish(const std::vector<gp::GenerationStats>& stats,
                     const gp::Individual& best_of_run, int generation);
  /// An interrupted run: stats.csv, best.sexpr (best so far), provenance "interrupted". Returns
  /// the message telling how to continue.
  std::string Interrupt(const std::vector<gp::GenerationStats>& stats, const gp::Individual& best,
                        int generation);
  /// A failed run: logs what and marks the provenance "failed" (never throws).
  void Fail(const std::string& what) noexcept;
  /// The finished run's held-out check (Experiment::Summary on the held-out trials), after
  /// Finish; empty before.
  const std::string& held_out_check() const { return held_out_check_; }

  /// Installs the Ctrl-C handler for its lifetime: the first SIGINT sets Interrupted(), a second
  /// one kills at once.
  class InterruptGuard {
   public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

   private:
    void (*previous_)(int);
  };
  /// True once SIGINT arrived under an InterruptGuard.
  static bool Interrupted();

 private:
  void WriteProvenance(const std::string& status);

  RunOptions options_;
  bool owner_;
  std::string config_text_;
  std::string config_name_;
  std::string checkpoint_text_;
  std::unique_ptr<tasks::Experiment> experiment_;
  config::RunConfig run_;
  std::optional<io::RunFolder> folder_;
  io::Provenance provenance_;
  std::vector<std::string> randomise_;  // the config's randomise: entries, for the provenance
  std::vector<std::pair<std::string, std::string>> inputs_;  // (role, path) the experiment read
  RunReporter reporter_;
  double session_seconds_ = 0.0;  // wall time of the generations this process ran [s]
  int session_generations_ = 0;   // generations this process ran
  std::string held_out_check_;
};

/// What RunLocalEvolution delivered.
struct LocalRun {
  bool interrupted = false;  ///< stopped by Ctrl-C or by stop()
  std::string lines;         ///< Finish's labelled lines, or (shown as a message) how to continue
  gp::Individual best;       ///< the selected best of run (best so far if stopped)
  int generation = 0;        ///< last completed generation
  std::vector<gp::GenerationStats> stats;  ///< every generation's statistics
};

/// Runs a session's evolution in this process, as `evoball evolve` does (docs/run-folder.md):
/// the population (or, resuming, the checkpoint's), Begin, then after every generation
/// stats.csv, best.sexpr, a checkpoint every run.checkpoint_every and ReportGeneration; Finish
/// with the experiment's best-of-run selection, or Interrupt when RunSession::Interrupted() or
/// stop (may be empty; called after every generation) says so. A failure marks the run failed
/// and is re-thrown.
LocalRun RunLocalEvolution(RunSession& session, int threads, const std::function<bool()>& stop);

}  // namespace evoball::app
