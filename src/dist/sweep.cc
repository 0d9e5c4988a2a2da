#include "dist/sweep.h"

#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/archive.h"
#include "config/config_reader.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "dist/scheduler.h"
#include "io/files.h"
#include "io/folder_lock.h"
#include "io/run_folder.h"

extern char** environ;

namespace evoball::dist {
namespace {

constexpr double kSchedulerTimeout_s = 7 * 24 * 3600.0;  // jobs may run for days

// SWEEP.yaml as written (docs/cli.md, `evoball sweep`), before the plan expands it into jobs.
struct SweepFile {
  std::string out;                    // root folder of the sweep
  std::vector<std::string> configs;   // experiment configs
  std::vector<int> seeds;             // run seeds, or
  std::vector<int> seed_range;        // [first, last]
  std::vector<std::string> backends;  // lut and/or bullet (none: each config's own)
  std::vector<std::string> sets;      // --set overrides for every run
  int threads = 1;                    // threads per run
};

// The keys of SWEEP.yaml (config/archive.h); ReadSweepPlan checks the values once all are read.
template <class Archive>
void Serialize(Archive* a, SweepFile* f) {
  a->RequiredField("out", &f->out);
  a->RequiredField("configs", &f->configs);
  a->Field("seeds", &f->seeds);
  a->Field("seed_range", &f->seed_range);
  a->Field("backends", &f->backends);
  a->Field("sets", &f->sets);
  a->Field("threads", &f->threads);
}

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// runs one job as a child evolve process; returns its outcome.
SweepOutcome RunJob(const SweepPlan& plan, int index, const std::string& binary) {
  const SweepJob& job = plan.jobs[static_cast<std::size_t>(index)];
  SweepOutcome outcome;
  outcome.job = index;
  const std::string provenance = job.folder + "/" + io::kProvenanceFile;
  if (io::FileExists(provenance)) {
    try {
      if (io::ParseProvenance(io::ReadFile(provenance), provenance).status == "finished") {
        outcome.status = "skipped";
        return outcome;
      }
    } catch (const InputError&) {
      // an unreadable provenance counts as unfinished: the run is redone below.
    }
  }
  std::vector<std::string> args{binary, "evolve"};
  if (io::FileExists(job.folder + "/" + io::kCheckpointFile) &&
      io::FileExists(job.folder + "/" + io::kConfigFile)) {
    args.insert(args.end(), {"--resume", job.folder});
  } else {
    args.insert(args.end(),
                {job.config, "--seed", std::to_string(job.seed), "--out", job.folder, "--force"});
    for (const auto& s : plan.sets) args.insert(args.end(), {"--set", s});
    if (!job.backend.empty()) args.insert(args.end(), {"--set", "backend=" + job.backend});
  }
  args.insert(args.end(), {"--threads", std::to_string(plan.threads), "--quiet"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int status = 0;
  if (posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ) != 0 ||
      waitpid(pid, &status, 0) != pid) {
    outcome.status = "failed";
    outcome.exit_code = -1;
  } else {
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    outcome.status = outcome.exit_code == 0 ? "finished" : "failed";
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

std::string Describe(const SweepPlan& plan, const SweepOutcome& o) {
  const SweepJob& j = plan.jobs[static_cast<std::size_t>(o.job)];
  return fmt::format("sweep: job {}/{} {} seed {}{}: {} ({:.1f} s)", o.job + 1, plan.jobs.size(),
                     j.config, j.seed, j.backend.empty() ? "" : " backend " + j.backend, o.status,
                     o.seconds);
}

// out/sweep.csv, one row per job.
void WriteSweepCsv(const SweepPlan& plan, const std::vector<SweepOutcome>& outcomes) {
  std::string csv = "job,config,backend,seed,folder,status,exit_code,seconds\n";
  for (const auto& o : outcomes) {
    const SweepJob& j = plan.jobs[static_cast<std::size_t>(o.job)];
    csv += fmt::format("{},{},{},{},{},{},{},{:.3f}\n", o.job, j.config,
                       j.backend.empty() ? "config" : j.backend, j.seed, j.folder, o.status,
                       o.exit_code, o.seconds);
  }
  io::WriteFileAtomic(plan.out + "/sweep.csv", csv);
}

}  // namespace

SweepPlan ReadSweepPlan(const std::string& path) {
  config::ConfigReader root = config::ConfigReader::FromFile(path);
  SweepFile file;
  config::ReadArchive archive(&root);
  Serialize(&archive, &file);
  root.Finish();
  SweepPlan plan;
  plan.out = file.out;
  plan.sets = file.sets;
  plan.threads = file.threads;
  const std::vector<std::string>& configs = file.configs;
  std::vector<std::string>& backends = file.backends;
  std::vector<int>& seeds = file.seeds;
  const std::vector<int>& seed_range = file.seed_range;
  root.Require(!configs.empty(), "configs", "needs at least one config");
  root.Require(plan.threads >= 1 && plan.threads <= kMaxThreads, "threads",
               "must be between 1 and " + std::to_string(kMaxThreads));
  if (!seed_range.empty()) {
    root.Require(seeds.empty(), "seed_range", "give seeds or seed_range, not both");
    root.Require(seed_range.size() == 2 && seed_range[0] >= 0 && seed_range[0] <= seed_range[1],
                 "seed_range", "must be [first, last] with 0 <= first <= last");
    const std::int64_t count = std::int64_t{seed_range[1]} - seed_range[0] + 1;
    root.Require(count <= kMaxSweepRuns, "seed_range",
                 fmt::format("{} seeds: a sweep has at most {} runs", count, kMaxSweepRuns));
    for (std::int64_t s = seed_range[0]; s <= seed_range[1]; ++s)
      seeds.push_back(static_cast<int>(s));
  }
  root.Require(!seeds.empty(), "seeds", "needs seeds or seed_range");
  for (int s : seeds) root.Require(s >= 0, "seeds", "seeds must be non-negative");
  for (const auto& b : backends)
    root.Require(b == "lut" || b == "bullet", "backends",
                 "backends are lut or bullet, not '" + b + "'");
  if (backends.empty()) backends.push_back("");
  const std::int64_t runs = static_cast<std::int64_t>(configs.size()) *
                            static_cast<std::int64_t>(backends.size()) *
                            static_cast<std::int64_t>(seeds.size());
  root.Require(runs <= kMaxSweepRuns, "seeds",
               fmt::format("{} configs x {} backends x {} seeds = {} runs: a sweep has at most {}",
                           configs.size(), backends.size(), seeds.size(), runs, kMaxSweepRuns));
  for (const auto& c : configs) {
    if (!io::FileExists(c)) root.Fail("configs", "no such config file '" + c + "'");
    for (const auto& b : backends)
      for (int s : seeds) {
        SweepJob job;
        job.config = c;
        job.backend = b;
        job.seed = static_cast<std::uint64_t>(s);
        job.folder = fmt::format("{}/{}{}/s{}", plan.out, Stem(c), b.empty() ? "" : "-" + b, s);
        plan.jobs.push_back(job);
      }
  }
  return plan;
}

std::vector<SweepOutcome> RunSweep(const SweepPlan& plan, const std::string& evolve_binary,
                                   MpiSession* session,
                                   const std::function<void(const std::string&)>& progress) {
  const int n = static_cast<int>(plan.jobs.size());
  std::vector<SweepOutcome> outcomes(static_cast<std::size_t>(n));
  const bool distributed = session != nullptr && session->size() > 1;
  if (!distributed) {
    io::EnsureDirectory(plan.out);
    // one scheduler per sweep folder: a second sweep into it is refused, naming this pid.
    const io::FolderLock lock = io::FolderLock::Acquire(plan.out, "--out");
    for (int i = 0; i < n; ++i) {
      outcomes[static_cast<std::size_t>(i)] = RunJob(plan, i, evolve_binary);
      if (progress) progress(Describe(plan, outcomes[static_cast<std::size_t>(i)]));
    }
    WriteSweepCsv(plan, outcomes);
    return outcomes;
  }
  std::optional<io::FolderLock> lock;
  if (session->rank() == 0) {
    io::EnsureDirectory(plan.out);
    lock.emplace(io::FolderLock::Acquire(plan.out, "--out"));
  }
  ScheduleJobs(
      *session, n,
      [&](int job) {
        const SweepOutcome o = RunJob(plan, job, evolve_binary);
        return fmt::format("{} {} {}", o.status, o.exit_code, o.seconds);
      },
      [&](int job, const std::string& text) {
        SweepOutcome o;
        o.job = job;
        char status[32] = {};
        if (std::sscanf(text.c_str(), "%31s %d %lf", status, &o.exit_code, &o.seconds) != 3)
          throw std::runtime_error("sweep: malformed report of job " + std::to_string(job));
        o.status = status;
        outcomes[static_cast<std::size_t>(job)] = o;
        if (progress) progress(Describe(plan, o));
      },
      kSchedulerTimeout_s);
  if (session->rank() != 0) return {};
  WriteSweepCsv(plan, outcomes);
  return outcomes;
}

}  // namespace evoball::dist
