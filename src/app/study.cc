#include "app/study.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>

#include "app/backend_setup.h"
#include "config/config_reader.h"
#include "config/run_config.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "io/files.h"
#include "tasks/behaviour.h"
#include "tasks/fitness.h"
#include "tasks/hierarchy.h"
#include "tasks/robot_experiment.h"
#include "tasks/transfer.h"

namespace evoball::app {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// the value of one metric of a trial.
double MetricValue(const std::string& name, const tasks::RobotTaskConfig& config,
                   const tasks::TrialRecord& r, const tasks::BehaviourMetrics& b) {
  const tasks::Task task = config.kind.task;
  if (name == "fitness") return r.outcome.fitness;
  if (name == "success") return tasks::Succeeded(task, r.outcome) ? 1.0 : 0.0;
  if (name == "steps") return b.steps;
  if (name == "steps_to_ball") return b.steps_to_ball;
  if (name == "ball_revolutions") return b.ball_revolutions;
  if (name == "spins") return b.spins;
  if (name == "spins_per_revolution") return b.spins_per_revolution;
  if (name == "steps_per_revolution") return b.steps_per_revolution;
  if (name == "ball_path_m") return b.ball_path_m;
  if (name == "straightness") return b.straightness;
  if (name == "ball_speed_mps") return b.ball_speed_mps;
  if (name == "scored") return b.scored ? 1.0 : 0.0;
  if (name == "steps_to_score") return b.steps_to_score;
  if (name == "turn_rate_dps") return b.turn_rate_dps;
  if (name == "goal_miss_turning")
    return tasks::GoalMissRateTurning(r, config.world, config.world.robot.control_step_s);
  return kNan;
}

}  // namespace

struct Study::Impl {
  struct Level {
    std::unique_ptr<tasks::RobotExperiment> experiment;
    std::string resolved;
  };
  std::vector<std::vector<Level>> levels;  // per condition
};

Study::Study(const std::string& study_file, const std::string& commit)
    : plan_(io::ReadStudyPlan(study_file)), impl_(std::make_unique<Impl>()) {
  provenance_.commit = commit;
  provenance_.evaluation_seed = DeriveSeed(plan_.seed, {io::kStudySeedKey});
  if (provenance_.evaluation_seed < (std::uint64_t{1} << 32))
    throw InputError(study_file, 0, "trials.seed",
                     "this seed's evaluation seed is below 2^32 and could equal a run seed: "
                     "choose another");
  for (int c = 0; c < static_cast<int>(plan_.conditions.size()); ++c) {
    impl_->levels.emplace_back();
    for (int l = 0; l < static_cast<int>(plan_.levels[static_cast<std::size_t>(c)].size()); ++l) {
      // the condition's backend goes into the resolved config, so configs/ records it.
      std::vector<std::string> sets{"backend=" +
                                    plan_.conditions[static_cast<std::size_t>(c)].backend};
      for (std::string& s : plan_.CellSets({0, c, l})) sets.push_back(std::move(s));
      config::ConfigReader root = config::LoadResolvedConfig(plan_.config, sets, std::nullopt);
      Impl::Level level;
      level.resolved = root.Dump();
      std::vector<InputFile> inputs;
      level.experiment = MakeRobotExperimentWith(
          root, plan_.conditions[static_cast<std::size_t>(c)].backend, &inputs);
      (void)config::ReadRunConfig(root);  // the run keys (seed, ...) belong to evolution
      root.Finish();
      const std::string task = level.experiment->config().kind.name;
      if (provenance_.task.empty()) provenance_.task = task;
      if (provenance_.task != task)
        throw InputError(study_file, 0, "conditions",
                         "condition '" + plan_.conditions[static_cast<std::size_t>(c)].name +
                             "' runs task " + task + ", the others " + provenance_.task);
      io::StudyProvenance::Resolved r;
      r.condition = c;
      r.level = l;
      r.config_hash = HashHex(level.resolved);
      std::vector<std::pair<std::string, std::string>> role_paths;
      for (const InputFile& f : inputs) role_paths.emplace_back(f.role, f.path);
      r.files = io::HashInputFiles(role_paths);
      provenance_.resolved.push_back(std::move(r));
      impl_->levels.back().push_back(std::move(level));
    }
  }
  // every evolve block must build an experiment of the same task before anything runs.
  for (const io::StudyEvolve& e : plan_.evolve) {
    config::ConfigReader root = config::LoadResolvedConfig(e.config, e.sets, e.seeds.front());
    const std::unique_ptr<tasks::RobotExperiment> experiment = MakeRobotExperimentWith(root, "");
    (void)config::ReadRunConfig(root);
    root.Finish();
    const std::string task = experiment->config().kind.name;
    if (task != provenance_.task)
      throw InputError(study_file, 0, "evolve",
                       "evolve block '" + e.name + "' (" + e.config + ") runs task " + task +
                           ", the study's conditions " + provenance_.task);
  }
  // every controller must load in the task's language, over the children it was evolved over,
  // in every condition level, before anything runs.
  for (const auto& condition : impl_->levels)
    for (const Impl::Level& level : condition)
      for (int k = 0; k < plan_.evolved_begin; ++k) {
        std::string warning;
        (void)LoadController(k, "", level.experiment->config(), &warning);
        if (!warning.empty() && std::find(provenance_.warnings.begin(), provenance_.warnings.end(),
                                          warning) == provenance_.warnings.end())
          provenance_.warnings.push_back(warning);
      }
}

tasks::Primitive Study::LoadController(int k, const std::string& out,
                                       const tasks::RobotTaskConfig& config,
                                       std::string* warning) const {
  return app::LoadController(plan_.ControllerPath(k, out), config, warning);
}

void Study::CheckEvolvedControllers(const std::string& out) const {
  std::string warning;  // evolved here, so their files record their children
  for (const auto& condition : impl_->levels)
    for (const Impl::Level& level : condition)
      for (int k = plan_.evolved_begin; k < static_cast<int>(plan_.controllers.size()); ++k)
        (void)LoadController(k, out, level.experiment->config(), &warning);
}

Study::~Study() = default;

const std::string& Study::ResolvedConfig(int c, int l) const {
  return impl_->levels[static_cast<std::size_t>(c)][static_cast<std::size_t>(l)].resolved;
}

Study::CellWork Study::RunCell(const std::string& out, int index) const {
  const io::StudyCell& cell = plan_.cells[static_cast<std::size_t>(index)];
  tasks::RobotExperiment& experiment =
      *impl_->levels[static_cast<std::size_t>(cell.condition)][static_cast<std::size_t>(cell.level)]
           .experiment;
  const tasks::RobotTaskConfig& config = experiment.config();
  std::string warning;  // collected by the constructor
  const tasks::Primitive primitive = LoadController(cell.controller, out, config, &warning);
  std::vector<tasks::TrialRecord> records;
  experiment.EvaluateRecorded(*primitive.individual, provenance_.evaluation_seed, &records,
                              nullptr);
  std::vector<io::StudyTrial> trials;
  CellWork work;
  for (const tasks::TrialRecord& r : records) {
    const tasks::BehaviourMetrics b = tasks::ComputeBehaviour(r, config.world.robot.control_step_s);
    work.control_steps += b.steps;
    io::StudyTrial t;
    t.trial = r.trial;
    t.start = r.start;
    t.repeat = r.repeat;
    t.seed = r.seed;
    for (const std::string& m : plan_.metrics) t.values.push_back(MetricValue(m, config, r, b));
    trials.push_back(std::move(t));
  }
  io::WriteFileAtomic(
      io::StudyCellPath(out, index),
      io::StudyTrialsHeader(plan_) + io::FormatStudyTrialRows(plan_, index, trials));
  work.trials = static_cast<int>(trials.size());
  return work;
}

std::vector<int> Study::PendingCells(const std::string& out) const {
  std::vector<int> pending;
  for (int i = 0; i < static_cast<int>(plan_.cells.size()); ++i)
    if (!io::FileExists(io::StudyCellPath(out, i))) pending.push_back(i);
  return pending;
}

void Study::RunCells(const std::string& out, int threads,
                     const std::function<void(const StudyProgress&)>& progress) {
  const std::vector<int> pending = PendingCells(out);
  const int total = static_cast<int>(plan_.cells.size());
  StudyProgress p;
  p.cells_total = total;
  p.cells_done = total - static_cast<int>(pending.size());
  p.cells_pending = static_cast<int>(pending.size());
  std::mutex mutex;
  const auto start = std::chrono::steady_clock::now();
  ThreadPool pool(threads);
  pool.ParallelFor(pending.size(), [&](std::size_t item, int) {
    const CellWork work = RunCell(out, pending[item]);
    std::lock_guard<std::mutex> lock(mutex);
    ++p.cells_done;
    --p.cells_pending;
    ++p.cells_run;
    p.trials_run += work.trials;
    p.control_steps += work.control_steps;
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress) progress(p);
  });
}

std::vector<std::vector<io::StudyTrial>> Study::LoadCells(const std::string& out) const {
  std::vector<std::vector<io::StudyTrial>> cells;
  for (int i = 0; i < static_cast<int>(plan_.cells.size()); ++i) {
    const std::string path = io::StudyCellPath(out, i);
    cells.push_back(io::ParseStudyCellFile(plan_, i, io::ReadFile(path), path));
  }
  return cells;
}

io::FolderLock PrepareStudyFolder(const Study& study, const std::string& out, bool resume) {
  const std::string lock = out + "/study.lock";
  const std::string fingerprint = io::StudyFingerprint(study.plan());
  const io::PathState state = io::InspectPath(out);
  if (state == io::PathState::kNotADirectory)
    throw InputError("--out", 0, "", "'" + out + "' is not a directory");
  if (state == io::PathState::kNonEmptyDirectory && io::FolderLock::IsHeld(out))
    io::FolderLock::Acquire(out, "--out");  // throws, naming the holder's pid
  if (state == io::PathState::kNonEmptyDirectory) {
    if (!resume)
      throw InputError("--out", 0, "",
                       "'" + out + "' is not empty (use --resume to continue a study)");
    if (!io::FileExists(lock) || io::ReadFile(lock) != fingerprint)
      throw InputError(lock, 0, "",
                       "'" + out + "' holds another study (or none): its study.lock differs");
  }
  io::FolderLock folder_lock = io::FolderLock::AcquireCreating(out, "--out");
  io::RemoveTemporaryFiles(out);  // of a writer killed mid-write
  // the fingerprint first: a study killed from here on can be resumed.
  io::WriteFileAtomic(lock, fingerprint);
  io::EnsureDirectory(out + "/cells");
  io::EnsureDirectory(out + "/configs");
  io::RemoveTemporaryFiles(out + "/cells");
  io::RemoveTemporaryFiles(out + "/configs");
  for (int c = 0; c < static_cast<int>(study.plan().conditions.size()); ++c)
    for (int l = 0; l < static_cast<int>(study.plan().levels[static_cast<std::size_t>(c)].size());
         ++l)
      io::WriteFileAtomic(fmt::format("{}/configs/{}-{}.yaml", out,
                                      study.plan().conditions[static_cast<std::size_t>(c)].name, l),
                          study.ResolvedConfig(c, l));
  return folder_lock;
}

}  // namespace evoball::app
