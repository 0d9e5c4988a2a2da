#pragma once
/// @file `evoball sweep SWEEP.yaml`: many independent `evolve` runs (configs x seeds x backends),
/// each into its own run folder, handed out dynamically to MPI ranks (rank 0 schedules, the
/// others run) or run one after another without MPI. Resumable: finished runs are skipped and
/// interrupted ones continue from their checkpoint.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dist/mpi_session.h"

namespace evoball::dist {

/// One run of a sweep.
struct SweepJob {
  std::string config;      ///< the experiment config file
  std::string backend;     ///< "" for the config's own, else forced with --set backend=...
  std::uint64_t seed = 1;  ///< run seed
  std::string folder;      ///< its run folder
};

/// The most runs one sweep holds (configs x backends x seeds).
inline constexpr std::int64_t kMaxSweepRuns = 100000;

/// A parsed SWEEP.yaml.
struct SweepPlan {
  std::string out;                ///< root folder of the sweep
  std::vector<std::string> sets;  ///< --set overrides applied to every run
  int threads = 1;                ///< threads per run
  std::vector<SweepJob> jobs;     ///< every run, in plan order
};

/// Reads SWEEP.yaml (keys: out, configs, seeds or seed_range, backends, sets, threads);
/// InputError naming file, line and key.
SweepPlan ReadSweepPlan(const std::string& path);

/// How one job ended.
struct SweepOutcome {
  int job = 0;           ///< index into plan.jobs
  std::string status;    ///< "skipped" (already finished), "finished", "failed"
  int exit_code = 0;     ///< the evolve process's exit status
  double seconds = 0.0;  ///< wall time of the job (s)
};

/// Runs the plan: evolve_binary is this evoball executable. With session (several ranks) rank 0
/// schedules and ranks 1.. run jobs; without (nullptr or one rank) jobs run in order here.
/// Rank 0 returns every outcome (in job order) and writes out/sweep.csv; others return {}.
std::vector<SweepOutcome> RunSweep(const SweepPlan& plan, const std::string& evolve_binary,
                                   MpiSession* session,
                                   const std::function<void(const std::string&)>& progress);

}  // namespace evoball::dist
