// `evoball eval CONTROLLER --config X`: runs a controller (a primitive file, or the bare
// "(ROOT ...)" S-expression `evolve` writes) on every trial of a robot-task config and writes
// per-trial trajectories and a per-trial summary (docs/experiments.md). With --select-from RUN
// it first chooses the controller from a finished run by re-evaluating its final candidates
// (RobotExperiment::SelectBestOfRun, trials.select_candidates / select_repeats).

#include <fmt/core.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/backend_setup.h"
#include "cli/command.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "core/error.h"
#include "gp/evolution.h"
#include "io/checkpoint.h"
#include "io/files.h"
#include "io/primitive_file.h"
#include "io/run_folder.h"
#include "io/trajectory.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"

namespace evoball::cli {
namespace {

struct EvalOptions {
  std::string controller;
  std::string config;
  std::string backend;
  std::string out;
  std::string format = "csv";
  std::vector<std::string> sets;
  std::string select_from;
  int repeats = 0;
  std::optional<std::uint64_t> seed;
};

int RunEval(const EvalOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (o.repeats > 0) sets.push_back(fmt::format("trials.repeats={}", o.repeats));
  config::ConfigReader root = config::LoadResolvedConfig(o.config, sets, o.seed);
  auto experiment = app::MakeRobotExperimentWith(root, o.backend);
  const config::RunConfig run = config::ReadRunConfig(root);
  root.Finish();
  const tasks::RobotTaskConfig& config = experiment->config();
  std::shared_ptr<const gp::Individual> individual;
  std::string controller_name = o.controller;
  std::string selected_file;
  if (!o.select_from.empty()) {
    // the run's final state; its config must be the one this experiment was built from
    const std::string run_config = io::ReadFile(o.select_from + "/config.yaml");
    const std::string checkpoint = o.select_from + "/checkpoint.state";
    const std::string state =
        io::DecodeCheckpoint(io::ReadFile(checkpoint), run_config, checkpoint);
    gp::Evolution evolution(experiment->gp_params(), experiment->primitives(),
                            experiment->MakeFitness(1), nullptr, run.seed);
    evolution.LoadState(state, checkpoint);
    individual = std::make_shared<gp::Individual>(experiment->SelectBestOfRun(evolution, run.seed));
    controller_name = "selected from " + o.select_from;
    selected_file = tasks::FormatPrimitive(
        *individual, config.kind.module, *experiment->primitives(),
        fmt::format("re-selected best of run {} ({} candidates x {} repeats, run seed {})",
                    o.select_from, config.task.trials.select_candidates,
                    config.task.trials.select_repeats, run.seed));
  } else {
    if (o.controller.empty()) throw InputError("", 0, "controller", "needs a controller file");
    std::string warning;
    individual = app::LoadController(o.controller, config, &warning).individual;
    if (!warning.empty()) fmt::print(stderr, "evoball: warning: {}\n", warning);
  }

  std::vector<tasks::TrialRecord> records;
  std::vector<tasks::TrialOutcome> outcomes;
  const double fitness = experiment->EvaluateRecorded(*individual, run.seed, &records, &outcomes);
  const tasks::Verdicts verdicts = tasks::Judge(config.kind.task, outcomes);

  io::TrajectoryMeta meta;
  meta.task = config.kind.name;
  meta.backend = config.backend;
  meta.controller = controller_name;
  meta.seed = run.seed;
  meta.steps = config.task.fitness.steps;
  meta.fitness = fitness;
  const std::string out =
      o.out.empty() ? fmt::format("runs/eval-{}-{}", config.kind.name, io::CompactUtcNow()) : o.out;
  io::EnsureDirectory(out);
  if (!selected_file.empty()) io::WriteFileAtomic(out + "/selected_primitive.txt", selected_file);
  if (o.format == "json") {
    io::WriteFileAtomic(out + "/trajectory.json",
                        io::FormatTrajectoryJson(records, config.kind.task, meta, true));
  } else {
    io::WriteFileAtomic(out + "/trajectory.csv", io::FormatTrajectoryCsv(records, meta));
    io::WriteFileAtomic(out + "/trials.csv",
                        io::FormatTrialSummaryCsv(records, config.kind.task, meta));
  }
  io::WriteFileAtomic(out + "/trials.json",
                      io::FormatTrajectoryJson(records, config.kind.task, meta, false));

  for (const tasks::TrialRecord& r : records)
    fmt::print("trial {:3d} start {:2d} repeat {:2d}: fitness {:8.3f} steps {:4d}{}\n", r.trial,
               r.start, r.repeat, r.outcome.fitness, r.outcome.steps_run,
               tasks::Succeeded(config.kind.task, r.outcome) ? "  success" : "");
  fmt::print("{}\n", tasks::DescribeVerdicts(config.kind.task, verdicts, meta.steps));
  fmt::print("combined ({}) fitness {:.3f}; success in every trial: {}\n",
             tasks::CombinationName(config.task.trials.combination), fitness,
             verdicts.all_succeeded ? "yes" : "no");
  fmt::print("wrote {}\n", out);
  return 0;
}

EVOBALL_REGISTER_COMMAND(30, [](CLI::App& app, int* exit_status) {
  auto opts = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Run a controller on every trial of a robot-task config; write trajectories");
  sub->add_option("controller", opts->controller,
                  "Controller: a primitive file, or a (ROOT ...) S-expression such as best.sexpr");
  sub->add_option("--config,-c", opts->config, "Robot-task config (configs/*.yaml)")->required();
  sub->add_option("--backend", opts->backend, "Override the config's backend: lut or bullet")
      ->check(CLI::IsMember({"lut", "bullet"}));
  sub->add_option("--trials", opts->repeats, "Repeats of every start (overrides trials.repeats)")
      ->check(Positive());
  sub->add_option("--seed", opts->seed, "Run seed the trial seeds are derived from")
      ->check(Unsigned64());
  sub->add_option("--out,-o", opts->out, "Output folder (default runs/eval-<task>-<time>)")
      ->check(NonEmptyPath());
  sub->add_option("--format", opts->format, "Trajectory format: csv or json")
      ->check(CLI::IsMember({"csv", "json"}));
  sub->add_option("--set", opts->sets, "Config override key=value (repeatable)");
  sub->add_option("--select-from", opts->select_from,
                  "Instead of a controller: choose one from this finished run folder by "
                  "re-evaluating its candidates (trials.select_candidates, select_repeats; "
                  "writes selected_primitive.txt); --config must be the run's config.yaml");
  sub->final_callback([opts, exit_status] { *exit_status = RunEval(*opts); });
});

}  // namespace
}  // namespace evoball::cli
