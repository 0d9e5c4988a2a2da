// `evoball evolve`: runs an experiment's GP into a run folder, with checkpoints and --resume
// (docs/cli.md, docs/run-folder.md).

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/run_session.h"
#include "cli/build_info.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "config/run_config.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "dist/mpi_evolve.h"
#include "dist/mpi_session.h"
#include "gp/evolution.h"
#include "io/checkpoint.h"
#include "io/run_folder.h"
#include "tasks/experiment.h"

namespace evoball::cli {
namespace {

/// The flags of `evoball evolve`.
struct EvolveOptions {
  std::string config;             ///< CONFIG.yaml (optional with --resume)
  std::uint64_t seed = 0;         ///< --seed, when seed_given
  bool seed_given = false;        ///< --seed was on the command line
  int threads = 0;                ///< --threads; 0 = all hardware threads
  std::string out;                ///< --out DIR
  std::string resume;             ///< --resume DIR
  bool force = false;             ///< --force
  bool quiet = false;             ///< --quiet
  std::vector<std::string> sets;  ///< --set key=value, in order
  std::string islands = "local";  ///< --islands: local (in-process) or mpi (one per rank)
  double mpi_timeout_s = 600.0;   ///< --mpi-timeout-s: a silent rank ends the run after this
};

// shows a session's progress and messages on progress (the session logs them itself).
app::RunReporter ShowOn(Progress* progress) {
  app::RunReporter r;
  r.progress = [progress](const app::GenerationProgress& p) { progress->Update(p); };
  r.message = [progress](const std::string& line) { progress->Message(line); };
  return r;
}

app::RunOptions SessionOptions(const EvolveOptions& o, const std::vector<std::string>& argv) {
  app::RunOptions r;
  r.config = o.config;
  r.sets = o.sets;
  if (o.seed_given) r.seed = o.seed;
  r.out = o.out;
  r.resume = o.resume;
  r.force = o.force;
  r.command_line = argv;
  r.version = BuildVersion();
  r.commit = BuildCommit();
  return r;
}

// `--islands mpi`: one island per MPI rank (dist/mpi_evolve.h); progress from rank 0 only.
int RunMpi(const EvolveOptions& o, const std::vector<std::string>& argv) {
  dist::MpiSession session;
  dist::MpiEvolveOptions m;
  m.run = SessionOptions(o, argv);
  if (o.threads != 0) CheckThreadCount(o.threads, "--threads");
  m.threads = o.threads > 0 ? o.threads
                            : std::clamp(static_cast<int>(std::thread::hardware_concurrency()) /
                                             std::max(1, session.size()),
                                         1, kMaxThreads);
  m.timeout_s = o.mpi_timeout_s;
  // rank 0 shows progress and messages as plain evolve does; the other ranks show none.
  Progress progress(o.quiet || session.rank() != 0 ? ProgressMode::kQuiet : ProgressMode::kAuto,
                    {});
  m.reporter = ShowOn(&progress);
  if (session.rank() == 0)
    m.result = [&progress](const std::string& lines) {
      progress.Finish();
      fmt::print("{}", lines);
    };
  if (session.size() == 1)
    fmt::print(stderr,
               "evoball: warning: --islands mpi with a single MPI rank (not started by mpirun "
               "-np K?): running one island\n");
  try {
    const int status = dist::RunMpiEvolve(session, m);
    progress.Finish();
    if (session.rank() == 0 && status == 0)
      fmt::print("mpi islands: {} ranks done\n", session.size());
    return status;
  } catch (const dist::MpiTimeout& e) {
    fmt::print(stderr, "evoball: rank {}: {}; ending the job\n", session.rank(), e.what());
    session.Abort(3);
  } catch (const InputError& e) {
    // every rank meets the same bad input; one rank alone must not leave the others waiting.
    if (session.size() == 1) throw;
    fmt::print(stderr, "evoball: error: rank {}: {}\n", session.rank(), e.what());
    session.Abort(2);
  } catch (const std::exception& e) {
    fmt::print(stderr, "evoball: internal error: rank {}: {}\n", session.rank(), e.what());
    session.Abort(1);
  }
}

int RunEvolve(const EvolveOptions& o, const std::vector<std::string>& argv) {
  if (o.threads != 0) CheckThreadCount(o.threads, "--threads");
  // everything that can fail on bad input happens before anything is written.
  app::RunSession session(SessionOptions(o, argv), /*owner=*/true);
  const int threads =
      o.threads > 0
          ? o.threads
          : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxThreads);
  // the session logs every line into log.txt; Progress only shows them.
  Progress progress(o.quiet ? ProgressMode::kQuiet : ProgressMode::kAuto, {});
  session.SetReporter(ShowOn(&progress));
  const app::RunSession::InterruptGuard interrupt_guard;
  app::LocalRun run;
  try {
    run = app::RunLocalEvolution(session, threads, {});
  } catch (const std::exception&) {
    progress.Finish();
    throw;
  }
  progress.Finish();
  if (run.interrupted) return 130;
  fmt::print("{}", run.lines);
  return 0;
}

// digits only: CLI11 would otherwise wrap "-4" into a huge unsigned seed.
CLI::Validator NonNegativeInteger() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) return "";
        return "expected a non-negative integer, got '" + value + "'";
      },
      "UINT");
}

EVOBALL_REGISTER_COMMAND(10, [](CLI::App& app, int* exit_status) {
  auto options = std::make_shared<EvolveOptions>();
  CLI::App* sub = app.add_subcommand(
      "evolve", "Evolve a population for the experiment a config describes, into a run folder");
  sub->add_option("CONFIG", options->config,
                  "Experiment config (YAML); optional with --resume, where it must match the run");
  CLI::Option* seed = sub->add_option("--seed", options->seed,
                                      "Run seed (overrides the config's `seed`, default 1)")
                          ->check(Unsigned64())
                          ->type_name("N");
  sub->add_option(
         "--threads", options->threads,
         "Worker threads, at most 256 (default: all hardware threads; results do not depend on it)")
      ->check(NonNegativeInteger())
      ->type_name("N");
  CLI::Option* out =
      sub->add_option("--out", options->out,
                      "Run folder to create (default runs/<task>-<UTC time>-s<seed>)")
          ->check(NonEmptyPath())
          ->type_name("DIR");
  CLI::Option* resume = sub->add_option("--resume", options->resume,
                                        "Continue the run in this folder from its last checkpoint")
                            ->type_name("DIR");
  CLI::Option* force =
      sub->add_flag("--force", options->force, "Overwrite the run files in an existing --out");
  sub->add_option("--set", options->sets,
                  "Override a config value, e.g. --set gp.population=200 (repeatable)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_flag("--quiet,-q", options->quiet, "No progress on stderr (the log still has it)");
  sub->add_option("--islands", options->islands,
                  "local: islands (gp.islands) in this process; mpi: one island per MPI rank, "
                  "under mpirun (docs/mpi.md)")
      ->check(CLI::IsMember({"local", "mpi"}));
  sub->add_option("--mpi-timeout-s", options->mpi_timeout_s,
                  "With --islands mpi: seconds a rank may stay silent before the run ends")
      ->check(Positive());
  resume->excludes(out);
  resume->excludes(force);
  sub->final_callback([options, seed, out, exit_status] {
    if (out->count() > 0 && options->out.empty())
      throw InputError("", 0, "--out",
                       "is empty: name a folder, or leave --out out for the default "
                       "runs/<task>-<time>-s<seed>");
    options->seed_given = seed->count() > 0;
    std::vector<std::string> line = {"evoball", "evolve"};
    if (!options->config.empty()) line.push_back(options->config);
    if (options->seed_given) line.insert(line.end(), {"--seed", std::to_string(options->seed)});
    if (options->threads > 0)
      line.insert(line.end(), {"--threads", std::to_string(options->threads)});
    if (!options->out.empty()) line.insert(line.end(), {"--out", options->out});
    if (!options->resume.empty()) line.insert(line.end(), {"--resume", options->resume});
    if (options->force) line.push_back("--force");
    for (const auto& s : options->sets) line.insert(line.end(), {"--set", s});
    if (options->quiet) line.push_back("--quiet");
    if (options->islands == "mpi") {
      line.insert(line.end(), {"--islands", "mpi"});
      *exit_status = RunMpi(*options, line);
      return;
    }
    *exit_status = RunEvolve(*options, line);
  });
});

}  // namespace
}  // namespace evoball::cli
