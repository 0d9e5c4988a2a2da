#include "app/run_session.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <limits>
#include <utility>

#include "app/experiment_factory.h"
#include "config/config_reader.h"
#include "config/randomise_config.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "io/best_file.h"
#include "io/checkpoint.h"
#include "io/files.h"
#include "tasks/hierarchy.h"

namespace evoball::app {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void OnInterrupt(int) {
  g_interrupted = 1;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C kills at once
}

}  // namespace

std::uint64_t HeldOutSeed(std::uint64_t run_seed) { return DeriveSeed(run_seed, {kHeldOutKey}); }

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  const auto total = static_cast<long long>(std::llround(seconds));
  const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  if (h > 0) return fmt::format("{}:{:02}:{:02}", h, m, s);
  if (m > 0) return fmt::format("{}:{:02}", m, s);
  return fmt::format("{}s", s);
}

std::string FormatProgress(const GenerationProgress& p) {
  return fmt::format("gen {}/{}  best {:.6g}  mean {:.6g}  {:.0f} evals/s  ETA {}", p.generation,
                     p.total, p.best, p.mean, p.evals_per_second, FormatDuration(p.eta_seconds));
}

RunSession::RunSession(const RunOptions& options, bool owner) : options_(options), owner_(owner) {
  if (!resuming() && options_.config.empty())
    throw InputError("", 0, "CONFIG", "evolve needs a CONFIG.yaml (or --resume DIR)");
  std::optional<config::ConfigReader> root;
  if (resuming()) {
    // the owner opens (and locks) the folder; other ranks only read the saved config.
    if (owner_) folder_ = io::RunFolder::Open(options_.resume);
    config_name_ = options_.resume + "/" + io::kConfigFile;
    config_text_ = owner_ ? folder_->Read(io::kConfigFile) : io::ReadFile(config_name_);
    if (!options_.config.empty()) {
      const config::ConfigReader given =
          config::LoadResolvedConfig(options_.config, options_.sets, options_.seed);
      config::RequireSameConfig(config_text_, config_name_, given.Dump(),
                                options_.config + " (with --set/--seed)");
    } else {
      config::RequireSameConfig(
          config_text_, config_name_,
          config::ResolveOver(config_text_, config_name_, options_.sets, options_.seed),
          "the --set/--seed flags");
    }
    root = config::ConfigReader::FromString(config_text_, config_name_);
    if (owner_) checkpoint_text_ = folder_->Read(io::kCheckpointFile);
  } else {
    config_name_ = options_.config;
    root = config::LoadResolvedConfig(options_.config, options_.sets, options_.seed);
    config_text_ = root->Dump();
  }
  std::vector<InputFile> inputs;
  experiment_ = MakeExperiment(*root, &inputs);
  for (const InputFile& f : inputs) inputs_.emplace_back(f.role, f.path);
  randomise_ = config::DescribeRandomise(*root);
  run_ = config::ReadRunConfig(*root);
  root->Finish();
  if (resuming() && owner_ && folder_->Has(io::kBestFile)) {
    // a hierarchical run continues over the children it was evolved over, or not at all.
    const std::string best_name = folder_->PathOf(io::kBestFile);
    std::string expected;
    for (const std::string& line : experiment_->ControllerRecord()) expected += "; " + line + "\n";
    tasks::CheckChildRecords(tasks::ParseChildRecords(folder_->Read(io::kBestFile), best_name),
                             tasks::ParseChildRecords(expected, config_name_), best_name);
  }
}

RunSession::~RunSession() = default;

std::optional<double> RunSession::TargetFitness() const {
  const double max = experiment_->MaxFitness();
  std::optional<double> target;
  if (run_.stop_at_max_fitness && max < std::numeric_limits<double>::infinity()) target = max;
  if (run_.stop_at_fitness > 0.0 && (!target || run_.stop_at_fitness < *target))
    target = run_.stop_at_fitness;
  return target;
}

void RunSession::Begin(int threads) {
  EVOBALL_CHECK(owner_, "only the owner of a run writes its folder");
  if (resuming()) {
    if (folder_->Has(io::kProvenanceFile)) {
      provenance_ = io::ParseProvenance(folder_->Read(io::kProvenanceFile),
                                        folder_->PathOf(io::kProvenanceFile));
    } else {
      provenance_.task = experiment_->name();
      provenance_.seed = run_.seed;
      provenance_.threads = threads;
    }
    provenance_.resumed_at.push_back(io::IsoUtcNow());
    provenance_.resume_command_lines.push_back(options_.command_line);
    provenance_.end_time.clear();
  } else {
    folder_ = io::RunFolder::Create(
        options_.out.empty() ? io::DefaultRunFolder(experiment_->name(), run_.seed) : options_.out,
        options_.force);
    folder_->Write(io::kConfigFile, config_text_);
    provenance_.version = options_.version;
    provenance_.commit = options_.commit;
    provenance_.task = experiment_->name();
    provenance_.seed = run_.seed;
    provenance_.threads = threads;
    provenance_.host = io::HostName();
    provenance_.command_line = options_.command_line;
    provenance_.start_time = io::IsoUtcNow();
    provenance_.inputs = io::HashInputFiles(inputs_);
  }
  provenance_.randomise = randomise_;
  WriteProvenance("running");
}

io::RunFolder& RunSession::folder() {
  EVOBALL_CHECK(folder_.has_value(), "the run folder is open after Begin");
  return *folder_;
}

void RunSession::Log(const std::string& line) { folder().AppendLog(line); }

void RunSession::Announce(const std::string& workers, int from_generation) {
  Message(resuming() ? fmt::format("resuming {} from generation {} (seed {}, {}) in {}",
                                   experiment_->name(), from_generation, run_.seed, workers,
                                   folder().path())
                     : fmt::format("evolving {} (seed {}, {}) into {}", experiment_->name(),
                                   run_.seed, workers, folder().path()));
}

void RunSession::Message(const std::string& line) {
  Log(io::IsoUtcNow() + " " + line);
  if (reporter_.message) reporter_.message(line);
}

void RunSession::ReportGeneration(const gp::GenerationStats& s, double best) {
  session_seconds_ += s.seconds;
  ++session_generations_;
  GenerationProgress p;
  p.generation = s.generation;
  p.total = experiment_->gp_params().generations;
  p.best = best;
  p.mean = s.mean;
  p.evaluations = static_cast<long long>(s.evaluations);
  p.seconds = s.seconds;
  p.evals_per_second = s.seconds > 0 ? static_cast<double>(s.evaluations) / s.seconds : 0.0;
  p.eta_seconds = session_seconds_ / session_generations_ * std::max(0, p.total - s.generation);
  Log(io::IsoUtcNow() + " " + FormatProgress(p));
  if (reporter_.progress) reporter_.progress(p);
}

void RunSession::RecordGeneration(const std::vector<gp::GenerationStats>& stats,
                                  const gp::Individual& best, int generation) {
  folder().WriteStats(stats);
  folder().Write(io::kBestFile,
                 io::BestFileText(best, *experiment_->primitives(), generation, "",
                                  experiment_->ControllerRecord()),
                 io::Durability::kRename);
}

void RunSession::WriteCheckpoint(const std::string& name, const std::string& content) {
  folder().Write(name, content);
}

std::string RunSession::Finish(const std::vector<gp::GenerationStats>& stats,
                               const gp::Individual& best_of_run, int generation) {
  folder().WriteStats(stats);
  // the evolution's best: the highest `best` of stats.csv, each on its own evaluation trials.
  double evolution_best = -std::numeric_limits<double>::infinity();
  int evolution_generation = 0;
  for (const gp::GenerationStats& s : stats) {
    if (s.best > evolution_best) {
      evolution_best = s.best;
      evolution_generation = s.generation;
    }
  }
  // computed once: the best-of-run on trials neither the evolution nor the selection saw.
  const std::uint64_t held_out = HeldOutSeed(run_.seed);
  const std::string check = experiment_->Summary(best_of_run, held_out);
  held_out_check_ = check;
  const bool solved = best_of_run.fitness >= experiment_->MaxFitness();
  const std::string label = "best of run, " + experiment_->SelectionLabel();
  const std::string evolution_line =
      fmt::format("{} (generation {}, on its own evaluation trials; stats.csv)", evolution_best,
                  evolution_generation);
  const std::string held_out_line =
      fmt::format("{} (trials seed {}, seen by neither evolution nor selection)", check, held_out);
  std::vector<std::string> extra = {"evolution best: " + evolution_line,
                                    "held out: " + held_out_line};
  for (const std::string& line : experiment_->ControllerRecord()) extra.push_back(line);
  folder().Write(io::kBestFile, io::BestFileText(best_of_run, *experiment_->primitives(),
                                                 generation, label, extra));
  for (const auto& [name, content] : experiment_->BestArtifacts(best_of_run, held_out))
    folder().Write(name, content);
  WriteProvenance("finished");
  const std::string lines =
      fmt::format("run folder: {}\nevolution best: {}\nbest fitness: {}{}; {}\nheld out: {}\n",
                  folder().path(), evolution_line, best_of_run.fitness,
                  solved ? " (maximum reached)" : "", label, held_out_line);
  Log(fmt::format("finished after generation {}", generation));
  std::size_t start = 0;
  while (start < lines.size()) {
    const std::size_t end = lines.find('\n', start);
    Log(lines.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string RunSession::Interrupt(const std::vector<gp::GenerationStats>& stats,
                                  const gp::Individual& best, int generation) {
  folder().WriteStats(stats);
  folder().Write(io::kBestFile, io::BestFileText(best, *experiment_->primitives(), generation, "",
                                                 experiment_->ControllerRecord()));
  WriteProvenance("interrupted");
  return fmt::format("interrupted after generation {}; continue with: evoball evolve --resume {}",
                     generation, folder().path());
}

void RunSession::Fail(const std::string& what) noexcept {
  if (!folder_) return;
  try {
    folder_->AppendLog(io::IsoUtcNow() + " failed: " + what);
    WriteProvenance("failed");
  } catch (const std::exception&) {
    // the original error is the one to report
  }
}

void RunSession::WriteProvenance(const std::string& status) {
  provenance_.status = status;
  provenance_.end_time = status == "running" ? "" : io::IsoUtcNow();
  folder().Write(io::kProvenanceFile, io::ProvenanceJson(provenance_));
}

RunSession::InterruptGuard::InterruptGuard() : previous_(std::signal(SIGINT, OnInterrupt)) {}

RunSession::InterruptGuard::~InterruptGuard() { std::signal(SIGINT, previous_); }

bool RunSession::Interrupted() { return g_interrupted != 0; }

LocalRun RunLocalEvolution(RunSession& session, int threads, const std::function<bool()>& stop) {
  tasks::Experiment& experiment = session.experiment();
  const config::RunConfig& run = session.run();
  ThreadPool pool(threads);
  gp::Evolution evolution(experiment.gp_params(), experiment.primitives(),
                          experiment.MakeFitness(pool.size()), &pool, run.seed);
  if (const auto target = session.TargetFitness()) evolution.SetTargetFitness(*target);
  const bool resuming = session.resuming();
  if (resuming) {
    const std::string name = session.folder().PathOf(io::kCheckpointFile);
    evolution.LoadState(
        io::DecodeCheckpoint(session.checkpoint_text(), session.config_text(), name), name);
  }
  session.Begin(threads);
  LocalRun result;
  try {
    session.Announce(fmt::format("{} thread{}", threads, threads == 1 ? "" : "s"),
                     evolution.generation());
    const std::string& config_text = session.config_text();
    int last_checkpoint = resuming ? evolution.generation() : -1;
    bool stopped = false;
    const auto after_generation = [&] {
      session.RecordGeneration(evolution.Stats(), evolution.Best(), evolution.generation());
      if (evolution.generation() % run.checkpoint_every == 0 || evolution.Done()) {
        session.WriteCheckpoint(
            io::kCheckpointFile,
            io::EncodeCheckpoint(evolution.generation(), config_text, evolution.SaveState()));
        last_checkpoint = evolution.generation();
      }
      session.ReportGeneration(evolution.Stats().back(), evolution.Best().fitness);
      if (stop && stop()) stopped = true;
    };
    if (!resuming) {
      evolution.Initialise();
      after_generation();
    }
    while (!evolution.Done() && !stopped && !RunSession::Interrupted()) {
      evolution.RunGeneration();
      after_generation();
    }
    if (last_checkpoint != evolution.generation())
      session.WriteCheckpoint(
          io::kCheckpointFile,
          io::EncodeCheckpoint(evolution.generation(), config_text, evolution.SaveState()));
    result.generation = evolution.generation();
    result.stats = evolution.Stats();
    result.interrupted = stopped || RunSession::Interrupted();
    if (result.interrupted) {
      // an interrupted run delivers the best so far, like the per-generation best.sexpr.
      result.best = evolution.Best();
      result.lines = session.Interrupt(result.stats, result.best, result.generation);
      session.Message(result.lines);
    } else {
      // a finished run delivers the experiment's selection (noisy tasks re-evaluate the final
      // candidates).
      result.best = experiment.SelectBestOfRun(evolution, run.seed);
      result.lines = session.Finish(result.stats, result.best, result.generation);
    }
  } catch (const std::exception& e) {
    session.Fail(e.what());
    throw;
  }
  return result;
}

}  // namespace evoball::app
