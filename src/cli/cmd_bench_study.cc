// `evoball bench study [STUDY] --repeats N --threads T`: the wall time of a whole `evoball
// study` (the real command, run as a child process into a fresh folder each time), its CPU
// time, and, when the study records the `steps` metric, its control steps per CPU second (per
// core) and per wall second; medians, minima and maxima over the repeats.

#include <fmt/core.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/self_path.h"
#include "core/error.h"
#include "core/statistics.h"
#include "core/thread_pool.h"
#include "io/files.h"

extern char** environ;

namespace evoball::cli {
namespace {

struct BenchStudyOptions {
  std::string study = "configs/studies/homing_transfer.yaml";
  int repeats = 5;
  int threads = 2;
};

// the sum of trials.csv's `steps` column; -1 when it has none.
std::int64_t ControlSteps(const std::string& trials_csv) {
  std::istringstream in(trials_csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
  const auto it = std::find(header.begin(), header.end(), "steps");
  if (it == header.end()) return -1;
  const std::size_t at = static_cast<std::size_t>(it - header.begin());
  std::int64_t total = 0;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string f;
    for (std::size_t i = 0; i <= at && std::getline(ls, f, ','); ++i) {
    }
    total += std::atoll(f.c_str());
  }
  return total;
}

struct Sample {
  double wall_s = 0, cpu_s = 0;
  std::int64_t steps = -1;
};

Sample RunOnce(const BenchStudyOptions& o, const std::string& out) {
  std::vector<std::string> args{
      SelfExecutable(),          "study",  o.study, "--out", out, "--threads",
      std::to_string(o.threads), "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("bench study: cannot start " + args[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("bench study: `evoball study " + o.study + "` failed");
  Sample s;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  s.steps = ControlSteps(io::ReadFile(out + "/trials.csv"));
  return s;
}

std::string Spread(std::vector<double> v, const char* format) {
  std::sort(v.begin(), v.end());
  return fmt::format("median {} (min {}, max {})", fmt::format(fmt::runtime(format), Median(v)),
                     fmt::format(fmt::runtime(format), v.front()),
                     fmt::format(fmt::runtime(format), v.back()));
}

void Run(const BenchStudyOptions& o, int* exit_status) {
  CheckThreadCount(o.threads, "--threads");
  if (o.repeats < 1) throw InputError("--repeats", 0, "", "must be >= 1");
  if (!io::FileExists(o.study)) throw InputError(o.study, 0, "", "no such study file");
  const std::string root =
      (std::filesystem::temp_directory_path() / fmt::format("evoball_bench_study_{}", getpid()))
          .string();
  std::filesystem::remove_all(root);
  std::vector<double> wall, cpu, per_core, per_wall;
  std::int64_t steps = -1;
  fmt::print("bench study: {} x {} with --threads {}\n", o.repeats, o.study, o.threads);
  for (int r = 0; r < o.repeats; ++r) {
    const Sample s = RunOnce(o, fmt::format("{}/r{}", root, r));
    std::filesystem::remove_all(fmt::format("{}/r{}", root, r));
    wall.push_back(s.wall_s);
    cpu.push_back(s.cpu_s);
    steps = s.steps;
    if (s.steps > 0) {
      per_core.push_back(static_cast<double>(s.steps) / s.cpu_s);
      per_wall.push_back(static_cast<double>(s.steps) / s.wall_s);
    }
    fmt::print("  repeat {}: {:.2f} s wall, {:.2f} s CPU\n", r + 1, s.wall_s, s.cpu_s);
  }
  std::filesystem::remove_all(root);
  fmt::print("  wall time          {} s\n", Spread(wall, "{:.2f}"));
  fmt::print("  CPU time           {} s\n", Spread(cpu, "{:.2f}"));
  if (steps > 0) {
    fmt::print("  control steps      {} per study\n", steps);
    fmt::print("  per CPU second     {} control steps (per core)\n", Spread(per_core, "{:.0f}"));
    fmt::print("  per wall second    {} control steps\n", Spread(per_wall, "{:.0f}"));
  } else {
    fmt::print("  control steps      not recorded (add `steps` to the study's metrics)\n");
  }
  *exit_status = 0;
}

EVOBALL_REGISTER_COMMAND(74, [](CLI::App& app, int* exit_status) {
  CLI::App* bench = GetOrAddGroup(app, "bench", "Benchmarks and robustness runs");
  CLI::App* sub = bench->add_subcommand(
      "study", "A whole `evoball study`: wall and CPU time, control steps per second per core");
  auto opt = std::make_shared<BenchStudyOptions>();
  sub->add_option("STUDY", opt->study, "study file (default configs/studies/homing_transfer.yaml)");
  sub->add_option("--repeats", opt->repeats, "runs of the study (default 5)")->check(Positive());
  sub->add_option("--threads", opt->threads, "--threads of each run (default 2)")
      ->check(Positive());
  sub->final_callback([opt, exit_status] { Run(*opt, exit_status); });
});

}  // namespace
}  // namespace evoball::cli
