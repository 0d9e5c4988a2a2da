// `evoball evolve`: runs an experiment's GP into a run folder, with checkpoints and --resume
// (docs/cli.md, docs/run-folder.md).

#include <fmt/core.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/experiment_factory.h"
#include "cli/build_info.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "dist/mpi_evolve.h"
#include "dist/mpi_session.h"
#include "gp/evolution.h"
#include "io/best_file.h"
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

// `--islands mpi`: one island per MPI rank (dist/mpi_evolve.h); progress from rank 0 only.
int RunMpi(const EvolveOptions& o, const std::vector<std::string>& argv) {
  dist::MpiSession session;
  dist::MpiEvolveOptions m;
  m.config_path = o.config;
  m.sets = o.sets;
  if (o.seed_given) m.seed = o.seed;
  if (o.threads != 0) CheckThreadCount(o.threads, "--threads");
  m.threads = o.threads > 0 ? o.threads
                            : std::clamp(static_cast<int>(std::thread::hardware_concurrency()) /
                                             std::max(1, session.size()),
                                         1, kMaxThreads);
  m.out = o.out;
  m.resume = o.resume;
  m.force = o.force;
  m.timeout_s = o.mpi_timeout_s;
  m.command_line = argv;
  m.version = BuildVersion();
  m.commit = BuildCommit();
  if (!o.quiet && session.rank() == 0)
    m.progress = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
  try {
    const int status = dist::RunMpiEvolve(session, m);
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

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void OnInterrupt(int) {
  g_interrupted = 1;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C kills at once
}

int RunEvolve(const EvolveOptions& o, const std::vector<std::string>& argv) {
  const bool resuming = !o.resume.empty();
  if (o.threads != 0) CheckThreadCount(o.threads, "--threads");
  if (!resuming && o.config.empty())
    throw InputError("", 0, "CONFIG", "evolve needs a CONFIG.yaml (or --resume DIR)");
  const std::optional<std::uint64_t> seed_flag =
      o.seed_given ? std::optional<std::uint64_t>(o.seed) : std::nullopt;

  // 1. everything that can fail on bad input happens before anything is written.
  std::optional<io::RunFolder> folder;
  std::string config_text;
  std::string checkpoint_text;
  std::optional<config::ConfigReader> root;
  if (resuming) {
    folder = io::RunFolder::Open(o.resume);
    const std::string saved_name = folder->PathOf(io::kConfigFile);
    config_text = folder->Read(io::kConfigFile);
    if (!o.config.empty()) {
      const config::ConfigReader given = config::LoadResolvedConfig(o.config, o.sets, seed_flag);
      config::RequireSameConfig(config_text, saved_name, given.Dump(),
                                o.config + " (with --set/--seed)");
    } else {
      config::RequireSameConfig(config_text, saved_name,
                                config::ResolveOver(config_text, saved_name, o.sets, seed_flag),
                                "the --set/--seed flags");
    }
    root = config::ConfigReader::FromString(config_text, saved_name);
    checkpoint_text = folder->Read(io::kCheckpointFile);
  } else {
    root = config::LoadResolvedConfig(o.config, o.sets, seed_flag);
    config_text = root->Dump();
  }
  std::unique_ptr<tasks::Experiment> experiment = app::MakeExperiment(*root);
  const config::RunConfig run = config::ReadRunConfig(*root);
  root->Finish();

  const int threads =
      o.threads > 0
          ? o.threads
          : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxThreads);
  ThreadPool pool(threads);
  const auto primitives = experiment->primitives();
  gp::Evolution evolution(experiment->gp_params(), primitives, experiment->MakeFitness(pool.size()),
                          &pool, run.seed);
  if (run.stop_at_max_fitness) evolution.SetTargetFitness(experiment->MaxFitness());

  io::Provenance provenance;
  provenance.version = BuildVersion();
  provenance.commit = BuildCommit();
  provenance.task = experiment->name();
  provenance.seed = run.seed;
  provenance.threads = threads;
  provenance.host = io::HostName();
  provenance.command_line = argv;
  provenance.start_time = io::IsoUtcNow();
  if (resuming) {
    const std::string checkpoint_name = folder->PathOf(io::kCheckpointFile);
    evolution.LoadState(io::DecodeCheckpoint(checkpoint_text, config_text, checkpoint_name),
                        checkpoint_name);
    if (folder->Has(io::kProvenanceFile)) {
      provenance = io::ParseProvenance(folder->Read(io::kProvenanceFile),
                                       folder->PathOf(io::kProvenanceFile));
    }
    provenance.resumed_at.push_back(io::IsoUtcNow());
    provenance.resume_command_lines.push_back(argv);
    provenance.end_time.clear();
  } else {
    folder = io::RunFolder::Create(
        o.out.empty() ? io::DefaultRunFolder(experiment->name(), run.seed) : o.out, o.force);
    folder->Write(io::kConfigFile, config_text);
  }
  provenance.status = "running";
  folder->Write(io::kProvenanceFile, io::ProvenanceJson(provenance));

  // 2. the run. A failure from here on marks the provenance "failed" and is re-thrown.
  Progress progress(o.quiet ? ProgressMode::kQuiet : ProgressMode::kAuto,
                    [&folder](const std::string& line) { folder->AppendLog(line); });
  const int total = experiment->gp_params().generations;
  const auto previous_handler = std::signal(SIGINT, OnInterrupt);
  try {
    if (resuming) {
      progress.Message(fmt::format("resuming {} from generation {} (seed {}, {} thread{}) in {}",
                                   experiment->name(), evolution.generation(), run.seed, threads,
                                   threads == 1 ? "" : "s", folder->path()));
    } else {
      progress.Message(fmt::format("evolving {} (seed {}, {} thread{}) into {}", experiment->name(),
                                   run.seed, threads, threads == 1 ? "" : "s", folder->path()));
    }
    double session_seconds = 0.0;
    int session_generations = 0;
    int last_checkpoint = resuming ? evolution.generation() : -1;
    const auto after_generation = [&] {
      const gp::GenerationStats& s = evolution.Stats().back();
      session_seconds += s.seconds;
      ++session_generations;
      folder->WriteStats(evolution.Stats());
      folder->Write(io::kBestFile,
                    io::BestFileText(evolution.Best(), *experiment, evolution.generation()),
                    io::Durability::kRename);
      if (evolution.generation() % run.checkpoint_every == 0 || evolution.Done()) {
        folder->Write(io::kCheckpointFile, io::EncodeCheckpoint(evolution.generation(), config_text,
                                                                evolution.SaveState()));
        last_checkpoint = evolution.generation();
      }
      ProgressSample p;
      p.generation = evolution.generation();
      p.total = total;
      p.best = evolution.Best().fitness;
      p.mean = s.mean;
      p.evals_per_second = s.seconds > 0 ? static_cast<double>(s.evaluations) / s.seconds : 0.0;
      p.eta_seconds =
          session_seconds / session_generations * std::max(0, total - evolution.generation());
      progress.Update(p);
    };
    if (!resuming) {
      evolution.Initialise();
      after_generation();
    }
    while (!evolution.Done() && !g_interrupted) {
      evolution.RunGeneration();
      after_generation();
    }
    if (last_checkpoint != evolution.generation()) {
      folder->Write(io::kCheckpointFile, io::EncodeCheckpoint(evolution.generation(), config_text,
                                                              evolution.SaveState()));
    }
    folder->WriteStats(evolution.Stats());
    const bool interrupted = g_interrupted != 0;
    // a finished run delivers the experiment's selection (noisy tasks re-evaluate the final
    // candidates); an interrupted one the best so far, like the per-generation best.sexpr.
    const gp::Individual best =
        interrupted ? evolution.Best() : experiment->SelectBestOfRun(evolution, run.seed);
    folder->Write(io::kBestFile, io::BestFileText(best, *experiment, evolution.generation()));
    if (!interrupted) {
      for (const auto& [name, content] : experiment->BestArtifacts(best, run.seed))
        folder->Write(name, content);
    }
    provenance.status = interrupted ? "interrupted" : "finished";
    provenance.end_time = io::IsoUtcNow();
    folder->Write(io::kProvenanceFile, io::ProvenanceJson(provenance));
    std::signal(SIGINT, previous_handler);
    const std::string summary = experiment->Summary(best);
    progress.Finish();
    if (interrupted) {
      progress.Message(
          fmt::format("interrupted after generation {}; continue with: evoball "
                      "evolve --resume {}",
                      evolution.generation(), folder->path()));
      return 130;
    }
    const bool solved = best.fitness >= experiment->MaxFitness();
    progress.Message(fmt::format("finished after generation {}: best fitness {}{}; {}",
                                 evolution.generation(), best.fitness, solved ? " (maximum)" : "",
                                 summary));
    fmt::print("run folder: {}\nbest fitness: {}{}\nbest: {}\n", folder->path(), best.fitness,
               solved ? " (maximum reached)" : "", summary);
    return 0;
  } catch (const std::exception& e) {
    std::signal(SIGINT, previous_handler);
    progress.Finish();
    provenance.status = "failed";
    provenance.end_time = io::IsoUtcNow();
    try {
      folder->AppendLog(io::IsoUtcNow() + " failed: " + e.what());
      folder->Write(io::kProvenanceFile, io::ProvenanceJson(provenance));
    } catch (const std::exception&) {
      // the original error is the one to report
    }
    throw;
  }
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
                          ->check(NonNegativeInteger())
                          ->type_name("N");
  sub->add_option(
         "--threads", options->threads,
         "Worker threads, at most 256 (default: all hardware threads; results do not depend on it)")
      ->check(NonNegativeInteger())
      ->type_name("N");
  CLI::Option* out =
      sub->add_option("--out", options->out,
                      "Run folder to create (default runs/<task>-<UTC time>-s<seed>)")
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
      ->check(CLI::PositiveNumber);
  resume->excludes(out);
  resume->excludes(force);
  sub->final_callback([options, seed, exit_status] {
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
