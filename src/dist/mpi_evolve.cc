#include "dist/mpi_evolve.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sstream>

#include "app/run_session.h"
#include "config/run_config.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "gp/evolution.h"
#include "gp/sexpr.h"
#include "io/checkpoint.h"
#include "io/files.h"
#include "io/run_folder.h"

namespace evoball::dist {
namespace {

// message tags: one per kind of exchange, so that no message is taken for another.
enum Tag : int {
  kStatus = 1,
  kMigrants = 2,
  kGenerationReport = 3,
  kState = 4,
  kBest = 5,
  kHistory = 6,
  kResumeState = 7
};

constexpr const char* kManifestMagic = "evoball-mpi-checkpoint 1";

std::string Hex(double v) { return fmt::format("{:a}", v); }

double ParseHex(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0')
    throw std::runtime_error("corrupt " + what + ": '" + s + "'");
  return v;
}

// individuals on the wire: "<count>\n" then per individual "<fitness hex> <bytes>\n<sexpr>".
std::string EncodeIndividuals(const std::vector<gp::Individual>& list, const gp::PrimitiveSet& ps) {
  std::string out = std::to_string(list.size()) + "\n";
  for (const auto& ind : list) {
    const std::string sexpr = gp::ToSexpr(ind, ps);
    out += Hex(ind.fitness) + " " + std::to_string(sexpr.size()) + "\n" + sexpr;
  }
  return out;
}

std::vector<gp::Individual> DecodeIndividuals(const std::string& text, const gp::PrimitiveSet& ps) {
  std::vector<gp::Individual> out;
  std::size_t pos = text.find('\n');
  const int count = std::stoi(text.substr(0, pos));
  ++pos;
  for (int i = 0; i < count; ++i) {
    const std::size_t eol = text.find('\n', pos);
    std::istringstream head(text.substr(pos, eol - pos));
    std::string fitness;
    std::size_t bytes = 0;
    head >> fitness >> bytes;
    gp::Individual ind =
        gp::ParseSexpr(std::string_view(text).substr(eol + 1, bytes), ps, "migrant");
    ind.fitness = ParseHex(fitness, "migrant fitness");
    ind.evaluated = true;
    out.push_back(std::move(ind));
    pos = eol + 1 + bytes;
  }
  return out;
}

// one generation's report from an island: its stats row and every member's fitness, size, depth.
std::string EncodeReport(const gp::Evolution& evo) {
  std::string out = io::FormatStatsRow(evo.Stats().back()) + "\n";
  for (const auto& ind : evo.Population(0))
    out += Hex(ind.fitness) + " " + std::to_string(ind.Size()) + " " + std::to_string(ind.Depth()) +
           "\n";
  return out;
}

// merged statistics over every island's members (as the engine computes them for one island).
gp::GenerationStats MergeReports(const std::vector<std::string>& reports,
                                 std::vector<std::vector<gp::GenerationStats>>* island_stats) {
  std::vector<double> fitness;
  double size = 0.0, depth = 0.0;
  gp::GenerationStats merged;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    std::istringstream in(reports[r]);
    std::string row;
    std::getline(in, row);
    const auto parsed =
        io::ParseStatsCsv(std::string(io::kStatsHeader) + "\n" + row + "\n", "island report");
    (*island_stats)[r].push_back(parsed.at(0));
    merged.generation = parsed.at(0).generation;
    merged.evaluations += parsed.at(0).evaluations;
    merged.seconds = std::max(merged.seconds, parsed.at(0).seconds);
    std::string f;
    int s = 0, d = 0;
    while (in >> f >> s >> d) {
      fitness.push_back(ParseHex(f, "island fitness"));
      size += s;
      depth += d;
    }
  }
  EVOBALL_CHECK(!fitness.empty(), "empty island reports");
  const double n = static_cast<double>(fitness.size());
  std::vector<double> sorted = fitness;
  std::sort(sorted.begin(), sorted.end());
  merged.best = sorted.back();
  merged.worst = sorted.front();
  double sum = 0.0;
  for (double v : fitness) sum += v;
  merged.mean = sum / n;
  const std::size_t m = sorted.size();
  merged.median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
  merged.mean_size = size / n;
  merged.mean_depth = depth / n;
  return merged;
}

std::string IslandFile(int rank, int generation) {
  return fmt::format("island{}.g{}.state", rank, generation);
}

struct Manifest {
  int ranks = 0;
  int generation = -1;
};

Manifest ParseManifest(const std::string& text, const std::string& file) {
  Manifest m;
  std::istringstream in(text);
  std::string magic1, magic2, ranks, generation;
  in >> magic1 >> magic2 >> ranks >> generation;
  if (magic1 + " " + magic2 != kManifestMagic || ranks.rfind("ranks=", 0) != 0 ||
      generation.rfind("generation=", 0) != 0)
    throw InputError(file, 1, "", "not an MPI island checkpoint (made by plain evolve?)");
  m.ranks = std::stoi(ranks.substr(6));
  m.generation = std::stoi(generation.substr(11));
  return m;
}

}  // namespace

std::uint64_t IslandSeed(std::uint64_t run_seed, int rank) {
  return DeriveSeed(run_seed, {0x6d7069ULL, static_cast<std::uint64_t>(rank)});
}

int RunMpiEvolve(MpiSession& session, const MpiEvolveOptions& options) {
  const int rank = session.rank(), ranks = session.size();
  const double timeout = options.timeout_s;

  // every rank resolves the same config; bad input fails on every rank alike. Rank 0 owns the
  // run (app/run_session.h): with --resume it opens and locks the folder here.
  app::RunSession run_session(options.run, /*owner=*/rank == 0);
  tasks::Experiment* experiment = &run_session.experiment();
  const config::RunConfig& run = run_session.run();
  const std::string& config_text = run_session.config_text();
  const bool resume = run_session.resuming();
  gp::GpParams params = experiment->gp_params();
  if (params.islands.count != 1 && params.islands.count != ranks)
    throw InputError(run_session.config_name(), 0, "gp.islands.count",
                     fmt::format("is {} but the job has {} ranks: with --islands mpi each rank is "
                                 "one island (use 1 or {})",
                                 params.islands.count, ranks, ranks));
  params.islands.count = 1;
  const int interval = params.islands.migration_interval;
  const int migrants = params.islands.migrants;

  // rank 0 creates or continues the run folder and tells the others whether to go on.
  Manifest manifest;
  std::string status = "ok";
  if (rank == 0) {
    try {
      if (resume) {
        const std::string name = run_session.folder().PathOf(io::kCheckpointFile);
        manifest = ParseManifest(run_session.checkpoint_text(), name);
        if (manifest.ranks != ranks)
          throw InputError(name, 1, "ranks",
                           fmt::format("the run has {} islands but this job has {} ranks",
                                       manifest.ranks, ranks));
      }
      run_session.Begin(options.threads);
      run_session.SetReporter(options.reporter);
    } catch (const InputError& e) {
      status = std::string("error\n") + e.what();
    }
  }
  status = session.Broadcast(status, kStatus, timeout);
  if (status != "ok") {
    if (rank == 0) throw InputError(status.substr(6));
    return 2;
  }

  if (rank == 0)
    run_session.Announce(fmt::format("{} MPI islands, {} thread{} each", ranks, options.threads,
                                     options.threads == 1 ? "" : "s"),
                         manifest.generation);
  ThreadPool pool(options.threads);
  experiment->SetRunSeed(run.seed);  // the islands' training subsets: the same on every rank
  gp::Evolution evo(params, experiment->primitives(), experiment->MakeFitness(options.threads),
                    &pool, IslandSeed(run.seed, rank));
  evo.SetInternalMigration(false);
  if (const auto target = run_session.TargetFitness()) evo.SetTargetFitness(*target);

  std::vector<gp::GenerationStats> merged;
  std::vector<std::vector<gp::GenerationStats>> island_stats(static_cast<std::size_t>(ranks));
  io::RunFolder* folder = rank == 0 ? &run_session.folder() : nullptr;
  if (resume) {
    // rank 0 reads every island's state and hands it out; stats are cut back to the checkpoint.
    std::string mine;
    if (rank == 0) {
      for (int r = ranks - 1; r >= 0; --r) {
        const std::string name = IslandFile(r, manifest.generation);
        const std::string state =
            io::DecodeCheckpoint(folder->Read(name), config_text, folder->PathOf(name));
        if (r == 0)
          mine = state;
        else
          session.Send(r, kResumeState, state, timeout);
      }
      merged = io::ParseStatsCsv(folder->Read(io::kStatsFile), folder->PathOf(io::kStatsFile));
      merged.resize(std::min<std::size_t>(merged.size(), manifest.generation + 1));
    } else {
      mine = session.Receive(0, kResumeState, timeout);
    }
    evo.LoadState(mine, options.run.resume);
    const auto histories = session.Gather(io::FormatStatsCsv(evo.Stats()), kHistory, timeout);
    if (rank == 0)
      for (int r = 0; r < ranks; ++r)
        island_stats[r] = io::ParseStatsCsv(histories[r], "island history");
  } else {
    evo.Initialise();
    const auto reports = session.Gather(EncodeReport(evo), kGenerationReport, timeout);
    if (rank == 0) merged.push_back(MergeReports(reports, &island_stats));
  }
  // the run's best fitness so far over every island, for the progress lines.
  double best_so_far = -std::numeric_limits<double>::infinity();
  auto report = [&] {
    for (const gp::GenerationStats& s : merged) best_so_far = std::max(best_so_far, s.best);
    run_session.ReportGeneration(merged.back(), best_so_far);
  };
  if (rank == 0 && !resume) report();

  const gp::PrimitiveSet& ps = *experiment->primitives();
  // what the run delivers: each island's best so far, or (finished) each island's selection
  // (re-evaluated candidates for noisy tasks, Experiment::SelectBestOfRun); best over islands,
  // ties to the lowest rank. Every rank takes part; only rank 0 gets the answer.
  auto gather_best = [&](bool selection) {
    const gp::Individual mine_best =
        selection ? experiment->SelectBestOfRun(evo, run.seed) : evo.Best();
    const auto bests = session.Gather(EncodeIndividuals({mine_best}, ps), kBest, timeout);
    gp::Individual best;
    bool have = false;
    for (std::size_t r = 0; r < bests.size(); ++r) {
      gp::Individual b = DecodeIndividuals(bests[r], ps).at(0);
      if (!have || b.fitness > best.fitness) best = std::move(b), have = true;
    }
    return best;
  };
  // a consistent checkpoint: every island's state, the merged stats and the manifest.
  auto write_checkpoint = [&](const gp::Individual* best) {
    const auto states = session.Gather(evo.SaveState(), kState, timeout);
    if (rank != 0) return;
    const int g = merged.back().generation;
    for (int r = 0; r < ranks; ++r) {
      run_session.WriteCheckpoint(IslandFile(r, g),
                                  io::EncodeCheckpoint(g, config_text, states[r]));
      folder->Write(fmt::format("island{}.stats.csv", r), io::FormatStatsCsv(island_stats[r]));
    }
    if (best) run_session.RecordGeneration(merged, *best, g);
    run_session.WriteCheckpoint(
        io::kCheckpointFile, fmt::format("{} ranks={} generation={}\n", kManifestMagic, ranks, g));
    // older island states are no longer referenced by the manifest.
    for (int r = 0; r < ranks; ++r)
      for (int old = g - 1; old >= 0 && old >= g - 2 * run.checkpoint_every - 1; --old)
        io::RemoveFileIfExists(folder->PathOf(IslandFile(r, old)));
  };
  auto write_generation = [&] {
    const gp::Individual best = gather_best(false);
    write_checkpoint(&best);
  };

  // a run is done when every island is done (generation limit, or any island at the target), or
  // interrupted when any rank got Ctrl-C: each rank votes, rank 0 decides for all.
  const app::RunSession::InterruptGuard interrupt_guard;
  enum Verdict { kGoOn = 0, kDone = 1, kInterrupted = 2 };
  auto verdict = [&]() {
    const std::string mine = app::RunSession::Interrupted() ? "2" : (evo.Done() ? "1" : "0");
    const auto votes = session.Gather(mine, kStatus, timeout);
    std::string decided = "0";
    if (rank == 0) {
      const bool at_limit = evo.generation() >= params.generations;
      const auto has = [&](const char* v) {
        return std::any_of(votes.begin(), votes.end(),
                           [v](const std::string& x) { return x == v; });
      };
      decided = has("2") ? "2" : ((at_limit || has("1")) ? "1" : "0");
    }
    return static_cast<Verdict>(std::stoi(session.Broadcast(decided, kStatus, timeout)));
  };

  try {
    if (!resume) write_generation();
    Verdict v = kGoOn;
    while ((v = verdict()) == kGoOn) {
      evo.RunGeneration();
      const int g = evo.generation();
      if (ranks > 1 && migrants > 0 && g > 0 && g % interval == 0) {
        const std::string received =
            session.RingExchange(EncodeIndividuals(evo.Emigrants(0), ps), kMigrants, timeout);
        evo.Immigrate(0, DecodeIndividuals(received, ps));
      }
      const auto reports = session.Gather(EncodeReport(evo), kGenerationReport, timeout);
      if (rank == 0) {
        merged.push_back(MergeReports(reports, &island_stats));
        report();
      }
      if (g % run.checkpoint_every == 0) write_generation();
    }
    if (v == kInterrupted) {
      const gp::Individual best = gather_best(false);
      write_checkpoint(&best);
      if (rank == 0) {
        run_session.Message(run_session.Interrupt(merged, best, merged.back().generation));
      }
      return 130;
    }
    const gp::Individual best = gather_best(true);
    write_checkpoint(nullptr);
    if (rank == 0) {
      const std::string lines = run_session.Finish(merged, best, merged.back().generation);
      if (options.result) options.result(lines);
    }
    return 0;
  } catch (const std::exception& e) {
    if (rank == 0) run_session.Fail(e.what());
    throw;
  }
}

}  // namespace evoball::dist
