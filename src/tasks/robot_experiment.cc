#include "tasks/robot_experiment.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace evoball::tasks {

const std::vector<RobotTaskKind>& RobotTaskKinds() {
  static const std::vector<RobotTaskKind> kinds{
      {"ball_homing", Task::kHoming, Module::kHoming, false},
      {"ball_pushing", Task::kPushing, Module::kPushing, false},
      {"ball_spiralling", Task::kSpiralling, Module::kSpiralling, false},
      {"push_to_goal_hierarchical", Task::kPushToGoal, Module::kPushToGoal, true},
      {"push_to_goal_monolithic", Task::kPushToGoal, Module::kMonolithic, false},
  };
  return kinds;
}

const RobotTaskKind* FindRobotTaskKind(std::string_view name) {
  for (const RobotTaskKind& k : RobotTaskKinds())
    if (name == k.name) return &k;
  return nullptr;
}

namespace {
void PointController(Controller* controller, const gp::Individual* individual);
}  // namespace

/// Per-worker evaluation state: a backend, a controller over it and an evaluator.
struct RobotExperiment::Worker {
  std::unique_ptr<world::Backend> backend;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Evaluator> evaluator;

  void Point(const gp::Individual* individual) { PointController(controller.get(), individual); }
};

namespace {

// Points a controller of MakeController at another individual.
void PointController(Controller* controller, const gp::Individual* individual) {
  if (auto* single = dynamic_cast<GpController*>(controller)) single->SetIndividual(individual);
  if (auto* pixel = dynamic_cast<PixelController*>(controller)) pixel->SetIndividual(individual);
  if (auto* hierarchy = dynamic_cast<HierarchicalController*>(controller))
    hierarchy->SetIndividual(0, individual);
}

}  // namespace

RobotExperiment::RobotExperiment(RobotTaskConfig config, BackendFactory backends,
                                 TrajectoryFormatter formatter)
    : config_(std::move(config)), backends_(std::move(backends)), formatter_(std::move(formatter)) {
  EVOBALL_CHECK(static_cast<bool>(backends_), "RobotExperiment needs a backend factory");
  EVOBALL_CHECK(!(config_.pixel && config_.kind.hierarchical),
                "pixel-level controllers are primitives, not arbitrators");
  if (config_.pixel) {
    language_ = MakePixelModuleLanguage(config_.kind.module, kMotorTrees);
  } else if (config_.kind.hierarchical) {
    EVOBALL_CHECK(config_.children.size() >= 2, "a hierarchical experiment needs >= 2 children");
    language_ = MakeModuleLanguage(config_.kind.module,
                                   ArbitratorTrees(static_cast<int>(config_.children.size())));
  } else {
    language_ = MakeModuleLanguage(config_.kind.module, kMotorTrees);
  }
}

RobotExperiment::~RobotExperiment() = default;

std::unique_ptr<Controller> RobotExperiment::MakeController(
    std::shared_ptr<const gp::Individual> individual) const {
  if (config_.pixel)
    return std::make_unique<PixelController>(std::move(individual), config_.kind.module);
  if (!config_.kind.hierarchical)
    return std::make_unique<GpController>(std::move(individual), config_.kind.module);
  std::vector<HierarchyNode> nodes;
  HierarchyNode root;
  root.module = config_.kind.module;
  root.individual = std::move(individual);
  for (std::size_t i = 0; i < config_.children.size(); ++i)
    root.children.push_back(static_cast<int>(i) + 1);
  nodes.push_back(root);
  for (const Primitive& p : config_.children) {
    HierarchyNode leaf;
    leaf.module = p.module;
    leaf.individual = p.individual;
    nodes.push_back(leaf);
  }
  return std::make_unique<HierarchicalController>(std::move(nodes), 0);
}

gp::FitnessFn RobotExperiment::MakeFitness(int num_workers) {
  EVOBALL_CHECK(num_workers >= 1, "MakeFitness needs at least one worker");
  workers_.clear();
  for (int i = 0; i < num_workers; ++i) {
    auto w = std::make_unique<Worker>();
    w->backend = backends_();
    w->controller = MakeController(nullptr);
    w->evaluator = std::make_unique<Evaluator>(*w->backend, config_.world, config_.task);
    workers_.push_back(std::move(w));
  }
  return [this](const gp::Individual& individual, const gp::EvalContext& ctx) {
    Worker& w = *workers_[ctx.worker];
    w.Point(&individual);
    const double f = w.evaluator->EvaluateTraining(
        *w.controller, ctx.seed, static_cast<std::uint64_t>(ctx.generation),
        static_cast<std::uint64_t>(ctx.individual), run_seed_.value_or(ctx.seed));
    w.Point(nullptr);
    return f;
  };
}

double RobotExperiment::EvaluateRecorded(const gp::Individual& individual, std::uint64_t seed,
                                         std::vector<TrialRecord>* records,
                                         std::vector<TrialOutcome>* outcomes) {
  auto backend = backends_();
  auto shared = std::make_shared<const gp::Individual>(individual);
  auto controller = MakeController(shared);
  Evaluator evaluator(*backend, config_.world, config_.task);
  const double f = evaluator.Evaluate(*controller, seed, 0, 0, records);
  if (outcomes) *outcomes = evaluator.outcomes();
  return f;
}

gp::Individual RobotExperiment::SelectBestOfRun(const gp::Evolution& evolution,
                                                std::uint64_t seed) {
  const int n = config_.task.trials.select_candidates;
  if (n <= 0) return evolution.Best();
  // candidates: the run's best, then the final population by fitness (stable), distinct trees
  std::vector<const gp::Individual*> members;
  for (int i = 0; i < evolution.num_islands(); ++i)
    for (const gp::Individual& m : evolution.Population(i)) members.push_back(&m);
  std::stable_sort(
      members.begin(), members.end(),
      [](const gp::Individual* a, const gp::Individual* b) { return a->fitness > b->fitness; });
  std::vector<const gp::Individual*> candidates{&evolution.Best()};
  for (const gp::Individual* m : members) {
    if (static_cast<int>(candidates.size()) >= n) break;
    bool seen = false;
    for (const gp::Individual* c : candidates) seen = seen || c->SameTrees(*m);
    if (!seen) candidates.push_back(m);
  }
  TaskSpec task = config_.task;
  task.trials.repeats = std::max(1, task.trials.select_repeats);
  auto backend = backends_();
  auto controller = MakeController(nullptr);
  Evaluator evaluator(*backend, config_.world, task);
  int chosen = 0;
  double chosen_fitness = 0.0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    PointController(controller.get(), candidates[k]);
    const double f = evaluator.Evaluate(*controller, seed, kSelectionGeneration, k);
    if (k == 0 || f > chosen_fitness) {
      chosen = static_cast<int>(k);
      chosen_fitness = f;
    }
  }
  gp::Individual best = *candidates[chosen];
  best.fitness = chosen_fitness;
  return best;
}

std::string DescribeVerdicts(Task task, const Verdicts& v, int steps) {
  const char* what = "";
  int n = 0;
  switch (task) {
    case Task::kHoming:
      what = "reached the ball";
      n = v.reached_ball;
      break;
    case Task::kPushing:
      what = "pushed the ball forwards into a wall";
      n = v.pushed_into_wall;
      break;
    case Task::kSpiralling:
      what = "visited all sectors";
      n = v.all_sectors;
      break;
    case Task::kPushToGoal:
      what = "scored";
      n = v.scored;
      break;
  }
  return fmt::format("{}: {}/{} trials {}, {} hit a wall, mean fitness {:.2f} of T = {}",
                     TaskName(task), n, v.trials, what, v.robot_hit_wall, v.mean_fitness, steps);
}

std::string RobotExperiment::Summary(const gp::Individual& individual, std::uint64_t trial_seed) {
  std::vector<TrialOutcome> outcomes;
  EvaluateRecorded(individual, trial_seed, nullptr, &outcomes);
  const Verdicts v = Judge(config_.kind.task, outcomes);
  return DescribeVerdicts(config_.kind.task, v, config_.task.fitness.steps) +
         fmt::format(", {} nodes", individual.Size());
}

std::string RobotExperiment::SelectionLabel() const {
  const TrialSpec& t = config_.task.trials;
  if (t.select_candidates <= 0) return Experiment::SelectionLabel();
  return fmt::format("re-evaluated: best of up to {} candidates on {} trials each",
                     t.select_candidates,
                     static_cast<int>(t.starts.size()) * std::max(1, t.select_repeats));
}

std::vector<std::string> RobotExperiment::ControllerRecord() const {
  if (!config_.kind.hierarchical) return {};
  return FormatChildRecords(config_.children);
}

std::vector<std::pair<std::string, std::string>> RobotExperiment::BestArtifacts(
    const gp::Individual& individual, std::uint64_t seed) {
  std::vector<std::pair<std::string, std::string>> files;
  std::string provenance = fmt::format(
      "best of run of task {} (backend {}, trials seed {}){}", config_.kind.name, config_.backend,
      seed, config_.kind.hierarchical ? "; an arbitrator over these children:" : "");
  for (const std::string& line : ControllerRecord()) provenance += "\n" + line;
  files.emplace_back("best_primitive.txt",
                     FormatPrimitive(individual, config_.kind.module, *language_, provenance));
  if (formatter_) {
    std::vector<TrialRecord> records;
    EvaluateRecorded(individual, seed, &records, nullptr);
    for (auto& f : formatter_(records, config_, seed)) files.push_back(std::move(f));
  }
  return files;
}

}  // namespace evoball::tasks
