// `evoball transfer CONTROLLER... --config X --from lut --to bullet`: evaluates controllers in two
// backends and writes the reality-gap tables (docs/transfer.md).

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "app/backend_setup.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "config/task_config.h"
#include "core/error.h"
#include "core/hash.h"
#include "io/files.h"
#include "io/primitive_file.h"
#include "io/run_folder.h"
#include "io/trajectory.h"
#include "report/transfer_report.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "tasks/transfer.h"

namespace evoball::cli {
namespace {

struct TransferOptions {
  std::vector<std::string> controllers;
  std::string config;
  std::string from = "lut";
  std::string to = "bullet";
  int repeats = 0;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::vector<std::string> sets, from_sets, to_sets;
  std::string lut_ball_model;
  bool no_ir_noise = false;
  bool no_odometry_noise = false;
  bool no_blur = false;
  bool no_iris = false;
  bool no_camera_noise = false;
  bool force = false;
};

// one backend side of the study: its experiment, built from the config with its overrides.
struct Side {
  std::string backend;  // lut or bullet
  std::unique_ptr<tasks::RobotExperiment> experiment;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string sensors = "tables";      // sensors.source
  std::vector<app::InputFile> inputs;  // the tables and sensor files its model read
};

// the camera ablations that are on (they act only where frames are rendered).
std::vector<std::string> CameraAblations(const TransferOptions& o) {
  std::vector<std::string> a;
  if (o.no_blur) a.push_back("--no-blur");
  if (o.no_iris) a.push_back("--no-iris");
  if (o.no_camera_noise) a.push_back("--no-camera-noise");
  return a;
}

// Camera ablations with no side rendering frames cannot change a thing: an error, before
// anything is written. With one side rendering they act on it alone: a warning per other side,
// printed and kept for the summary.
std::vector<std::string> CheckCameraAblations(const TransferOptions& o, const Side& from,
                                              const Side& to, const std::string& from_label,
                                              const std::string& to_label) {
  const std::vector<std::string> flags = CameraAblations(o);
  if (flags.empty()) return {};
  if (from.sensors != "live" && to.sensors != "live")
    throw InputError(
        "", 0, flags.front(),
        fmt::format("changes nothing here: no frames are rendered (sensors.source is '{}' for {} "
                    "and '{}' for {}: the virtual sensors come from characterisation tables); "
                    "render them with --set sensors.source=live (or --set-to for one side)",
                    from.sensors, from_label, to.sensors, to_label));
  std::vector<std::string> warnings;
  for (const auto& [side, label] : {std::pair{&from, &from_label}, std::pair{&to, &to_label}})
    if (side->sensors != "live")
      for (const std::string& f : flags)
        warnings.push_back(
            fmt::format("`{}`: no effect on {}: no frames rendered (sensors.source: "
                        "{})",
                        f, *label, side->sensors));
  for (const std::string& w : warnings) fmt::print(stderr, "evoball: warning: {}\n", w);
  return warnings;
}

// why an override KEY=VALUE cannot change a side ("" when it may): keys of the other backend's
// section, and camera and sensor keys that only matter where frames are rendered.
std::string NoEffect(const std::string& assignment, const Side& side) {
  const std::string key = assignment.substr(0, assignment.find('='));
  const auto under = [&key](const char* section) {
    const std::string s = section;
    return key == s || key.rfind(s + ".", 0) == 0;
  };
  if (side.backend == "lut" && under("bullet")) return "the lut backend reads no `bullet:` keys";
  if (side.backend == "bullet" && under("lut")) return "the bullet backend reads no `lut:` keys";
  if (side.sensors != "live")
    for (const char* live : {"camera.blur", "camera.iris", "camera.noise", "sensors.ball_detector",
                             "sensors.goal_detector", "sensors.ball_position", "sensors.appearance",
                             "sensors.light_level"})
      if (under(live))
        return fmt::format(
            "no frames rendered (sensors.source: {}): the virtual sensors come "
            "from characterisation tables",
            side.sensors);
  return "";
}

// Overrides and lut ablations that cannot change a side: an error when aimed at that side alone
// (--set-from, --set-to) or when they change neither side; a warning per unaffected side for
// --set (meant for both), printed and kept for the summary. The lut ablations name their side.
std::vector<std::string> CheckOverrides(const TransferOptions& o, const Side& from, const Side& to,
                                        const std::string& from_label,
                                        const std::string& to_label) {
  for (const auto& [flag, sets, side, label] :
       {std::tuple{"--set-from", &o.from_sets, &from, &from_label},
        std::tuple{"--set-to", &o.to_sets, &to, &to_label}})
    for (const std::string& s : *sets)
      if (const std::string why = NoEffect(s, *side); !why.empty())
        throw InputError("", 0, flag,
                         fmt::format("'{}' changes nothing on {}: {}", s, *label, why));
  std::vector<std::string> warnings;
  for (const std::string& s : o.sets) {
    const std::string why_from = NoEffect(s, from), why_to = NoEffect(s, to);
    if (!why_from.empty() && !why_to.empty())
      throw InputError("", 0, "--set",
                       fmt::format("'{}' changes nothing: on {} {}; on {} {}", s, from_label,
                                   why_from, to_label, why_to));
    for (const auto& [why, label] :
         {std::pair{&why_from, &from_label}, std::pair{&why_to, &to_label}})
      if (!why->empty())
        warnings.push_back(fmt::format("`--set {}`: no effect on {}: {}", s, *label, *why));
  }
  std::vector<std::string> lut_flags;
  if (!o.lut_ball_model.empty()) lut_flags.push_back("--lut-ball-model");
  if (o.no_ir_noise) lut_flags.push_back("--no-ir-noise");
  if (o.no_odometry_noise) lut_flags.push_back("--no-odometry-noise");
  if (!lut_flags.empty() && from.backend != "lut" && to.backend != "lut")
    throw InputError("", 0, lut_flags.front(),
                     fmt::format("changes nothing here: it acts on the lut backend and both sides "
                                 "are {}",
                                 from.backend));
  for (const std::string& w : warnings) fmt::print(stderr, "evoball: warning: {}\n", w);
  return warnings;
}

// the files a side read, with the FNV-1a 64 hashes of their bytes.
std::vector<report::StudyInput> HashedInputs(const std::vector<app::InputFile>& inputs) {
  std::vector<report::StudyInput> out;
  for (const app::InputFile& f : inputs)
    out.push_back({f.role, f.path, HashHex(io::ReadFile(f.path))});
  return out;
}

// the ablation flags that are on, as they appear on the command line.
std::vector<std::string> Ablations(const TransferOptions& o) {
  std::vector<std::string> a;
  if (!o.lut_ball_model.empty()) a.push_back("--lut-ball-model " + o.lut_ball_model);
  if (o.no_ir_noise) a.push_back("--no-ir-noise");
  if (o.no_odometry_noise) a.push_back("--no-odometry-noise");
  if (o.no_blur) a.push_back("--no-blur");
  if (o.no_iris) a.push_back("--no-iris");
  if (o.no_camera_noise) a.push_back("--no-camera-noise");
  return a;
}

Side MakeSide(const TransferOptions& o, const std::string& backend,
              const std::vector<std::string>& side_sets) {
  Side side;
  side.backend = backend;
  side.sets = o.sets;
  if (o.repeats > 0) side.sets.push_back(fmt::format("trials.repeats={}", o.repeats));
  if (backend == "lut") {
    if (!o.lut_ball_model.empty()) side.sets.push_back("lut.ball_model=" + o.lut_ball_model);
    if (o.no_ir_noise) side.sets.push_back("lut.ir_noise=false");
    if (o.no_odometry_noise) side.sets.push_back("lut.odometry_noise=false");
  }
  // the camera ablations act wherever frames are rendered (`sensors.source: live`).
  if (o.no_blur) side.sets.push_back("camera.blur.enabled=false");
  if (o.no_iris) side.sets.push_back("camera.iris.enabled=false");
  if (o.no_camera_noise) {
    side.sets.push_back("camera.noise.temporal_sd=0");
    side.sets.push_back("camera.noise.prnu_sd=0");
  }
  side.sets.insert(side.sets.end(), side_sets.begin(), side_sets.end());
  config::ConfigReader root = config::LoadResolvedConfig(o.config, side.sets, o.seed);
  if (root.Has("sensors")) {
    config::ConfigReader s = root.Child("sensors");
    if (s.Has("source")) s.Read("source", &side.sensors);
  }
  side.experiment = app::MakeRobotExperimentWith(root, backend, &side.inputs);
  side.seed = config::ReadRunConfig(root).seed;
  root.Finish();
  return side;
}

// loads a controller for one side (checked against its children); a warning about the file goes
// to *warnings, once.
tasks::Primitive LoadFor(const Side& side, const std::string& controller,
                         std::vector<std::string>* warnings) {
  std::string warning;
  tasks::Primitive primitive = app::LoadController(controller, side.experiment->config(), &warning);
  if (!warning.empty() &&
      std::find(warnings->begin(), warnings->end(), warning) == warnings->end()) {
    fmt::print(stderr, "evoball: warning: {}\n", warning);
    warnings->push_back(warning);
  }
  return primitive;
}

tasks::BackendRun Run(Side& side, const std::string& backend, const tasks::Primitive& primitive) {
  tasks::BackendRun run;
  run.backend = backend;
  std::vector<tasks::TrialOutcome> outcomes;
  side.experiment->EvaluateRecorded(*primitive.individual, side.seed, &run.records, &outcomes);
  return run;
}

std::string Slug(const std::string& path) {
  std::string s = std::filesystem::path(path).parent_path().filename().string();
  const std::string stem = std::filesystem::path(path).stem().string();
  s = s.empty() ? stem : s + "-" + stem;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

int RunTransfer(const TransferOptions& o, const std::string& command) {
  for (const auto& b : {o.from, o.to})
    if (b != "lut" && b != "bullet")
      throw InputError("--from/--to", 0, "", "backends are lut or bullet, not '" + b + "'");
  Side from = MakeSide(o, o.from, o.from_sets);
  Side to = MakeSide(o, o.to, o.to_sets);
  const tasks::RobotTaskConfig& config = from.experiment->config();
  if (config.kind.name != to.experiment->config().kind.name)
    throw InputError(o.config, 0, "task", "the two backends' configs name different tasks");
  const std::string out =
      o.out.empty() ? fmt::format("runs/transfer-{}-{}", config.kind.name, io::CompactUtcNow())
                    : o.out;
  if (io::InspectPath(out) == io::PathState::kNonEmptyDirectory && !o.force)
    throw InputError("--out", 0, "", "'" + out + "' exists and is not empty (use --force)");

  // the same backend on both sides (e.g. bullet with blur against bullet without): label them.
  const bool same = o.from == o.to;
  const std::string from_label = same ? o.from + "-from" : o.from;
  const std::string to_label = same ? o.to + "-to" : o.to;
  std::vector<std::string> warnings = CheckCameraAblations(o, from, to, from_label, to_label);
  for (std::string& w : CheckOverrides(o, from, to, from_label, to_label))
    warnings.push_back(std::move(w));
  // every controller loads (and matches its children) on both sides before anything runs.
  std::vector<std::pair<tasks::Primitive, tasks::Primitive>> loaded;
  for (const std::string& controller : o.controllers)
    loaded.emplace_back(LoadFor(from, controller, &warnings), LoadFor(to, controller, &warnings));
  std::vector<tasks::ControllerTransfer> transfers;
  // progress on stderr before each side of each controller (live-sensor runs take minutes)
  const int total_runs = 2 * static_cast<int>(o.controllers.size());
  int runs_done = 0;
  const auto started = std::chrono::steady_clock::now();
  auto run_side = [&](Side& side, const std::string& label, const std::string& controller,
                      const tasks::Primitive& primitive) {
    const tasks::TrialSpec& trials = side.experiment->config().task.trials;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double eta = runs_done == 0 ? -1.0 : elapsed / runs_done * (total_runs - runs_done);
    fmt::print(stderr, "transfer: [{}/{}] {} in {} ({} trials, sensors: {})  {} elapsed, ETA {}\n",
               runs_done + 1, total_runs, controller, label,
               trials.starts.size() * static_cast<std::size_t>(std::max(1, trials.repeats)),
               side.sensors, FormatDuration(elapsed), FormatDuration(eta));
    std::fflush(stderr);
    tasks::BackendRun run = Run(side, label, primitive);
    ++runs_done;
    return run;
  };
  for (std::size_t i = 0; i < o.controllers.size(); ++i) {
    const std::string& controller = o.controllers[i];
    tasks::ControllerTransfer t;
    t.controller = controller;
    t.from = run_side(from, from_label, controller, loaded[i].first);
    t.to = run_side(to, to_label, controller, loaded[i].second);
    tasks::AnalyseTransfer(config.kind.task, config.world, config.world.robot.control_step_s, &t);
    fmt::print(stderr, "transfer: {}: {} {:.1f} +- {:.1f}, {} {:.1f} +- {:.1f}, Welch p {:.3g}\n",
               controller, from_label, t.from.mean, t.from.sd, to_label, t.to.mean, t.to.sd, t.p);
    transfers.push_back(std::move(t));
  }
  fmt::print(
      stderr, "transfer: {} runs in {}\n", total_runs,
      FormatDuration(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()));
  const tasks::Sim2Real sim2real = tasks::Sim2RealCorrelation(transfers);

  io::EnsureDirectory(out);
  io::EnsureDirectory(out + "/trajectories");
  for (const auto& t : transfers)
    for (const tasks::BackendRun* run : {&t.from, &t.to}) {
      io::TrajectoryMeta meta;
      meta.task = config.kind.name;
      meta.backend = run == &t.from ? o.from : o.to;
      meta.controller = t.controller;
      meta.seed = from.seed;
      meta.steps = config.task.fitness.steps;
      meta.fitness = run->mean;
      io::WriteFileAtomic(
          fmt::format("{}/trajectories/{}-{}.csv", out, Slug(t.controller), run->backend),
          io::FormatTrajectoryCsv(run->records, meta));
    }
  io::WriteFileAtomic(out + "/trials.csv",
                      report::FormatTransferTrialsCsv(transfers, config.kind.task));
  io::WriteFileAtomic(out + "/controllers.csv",
                      report::FormatTransferControllersCsv(transfers, config.kind.task));
  report::TransferStudyInfo info;
  info.config = o.config;
  info.task = config.kind.name;
  info.command = command;
  info.seed = from.seed;
  info.from_sets = from.sets;
  info.to_sets = to.sets;
  info.ablations = Ablations(o);
  info.from_sensors = from.sensors;
  info.to_sensors = to.sensors;
  info.from_inputs = HashedInputs(from.inputs);
  info.to_inputs = HashedInputs(to.inputs);
  info.warnings = warnings;
  const std::string summary =
      report::FormatTransferSummary(transfers, config.kind.task, sim2real, info);
  io::WriteFileAtomic(out + "/summary.md", summary);
  fmt::print("{}\nwrote {}\n", summary, out);
  return 0;
}

EVOBALL_REGISTER_COMMAND(40, [](CLI::App& app, int* exit_status) {
  auto o = std::make_shared<TransferOptions>();
  CLI::App* sub = app.add_subcommand(
      "transfer",
      "Evaluate controllers in two backends (evolve in one, measure in the other): per-trial "
      "fitness, Welch's t-test, effect size, behaviour metrics, Sim2Real correlation");
  sub->add_option("CONTROLLER", o->controllers,
                  "Controller files (best.sexpr of a run, or primitive files)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--config", o->config, "The experiment config both backends run")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--from", o->from, "Backend the controllers were evolved in (default lut)");
  sub->add_option("--to", o->to, "Backend they are carried to (default bullet)");
  sub->add_option("--trials", o->repeats,
                  "Repeats per start state (default: the config's trials.repeats)")
      ->check(Positive());
  sub->add_option("--seed", o->seed, "Run seed the trial seeds derive from (default: config)")
      ->check(Unsigned64());
  sub->add_option("--out", o->out, "Results folder (default runs/transfer-<task>-<time>)")
      ->check(NonEmptyPath());
  sub->add_flag("--force", o->force, "Write into a non-empty --out");
  sub->add_option("--set", o->sets, "Override a config value for both backends (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--set-from", o->from_sets, "Override for the --from backend only")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--set-to", o->to_sets, "Override for the --to backend only")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--lut-ball-model", o->lut_ball_model,
                  "Ablation: the lut side's ball model (box, ball, impossiball)")
      ->check(CLI::IsMember({"box", "ball", "impossiball"}));
  sub->add_flag("--no-ir-noise", o->no_ir_noise, "Ablation: no IR noise in lut");
  sub->add_flag("--no-odometry-noise", o->no_odometry_noise, "Ablation: no odometry noise in lut");
  sub->add_flag("--no-blur", o->no_blur,
                "Ablation: no motion blur (camera.blur.enabled=false: a still frame at each "
                "step's end) where frames are rendered");
  sub->add_flag("--no-iris", o->no_iris,
                "Ablation: fixed integration time (camera.iris.enabled=false)");
  sub->add_flag("--no-camera-noise", o->no_camera_noise,
                "Ablation: no camera noise (camera.noise.temporal_sd=0, prnu_sd=0)");
  sub->final_callback([o, exit_status] {
    std::string command = "evoball transfer";
    for (const auto& c : o->controllers) command += " " + c;
    command += " --config " + o->config + " --from " + o->from + " --to " + o->to;
    if (o->repeats) command += fmt::format(" --trials {}", o->repeats);
    if (o->seed) command += fmt::format(" --seed {}", *o->seed);
    for (const auto& s : o->sets) command += " --set " + s;
    for (const auto& s : o->from_sets) command += " --set-from " + s;
    for (const auto& s : o->to_sets) command += " --set-to " + s;
    for (const auto& a : Ablations(*o)) command += " " + a;
    *exit_status = RunTransfer(*o, command);
  });
});

}  // namespace
}  // namespace evoball::cli
