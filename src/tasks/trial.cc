#include "tasks/trial.h"

#include <algorithm>

#include "core/rng.h"
#include "core/statistics.h"

namespace evoball::tasks {
namespace {

// Purpose key of the training-subset stream: Rng::Derive(run seed, {kSubsetKey, generation}).
constexpr std::uint64_t kSubsetKey = 0x5375627365745354ULL;

constexpr std::array<std::string_view, 4> kCombinationNames{"mean", "min", "median", "mean_of_min"};

TrajectoryPoint MakePoint(const world::Observation& obs, const world::MotorCommand& command,
                          int primitive, double fitness) {
  TrajectoryPoint p;
  p.step = obs.step;
  p.robot = obs.robot;
  p.ball = obs.ball;
  p.ir = obs.ir;
  p.sensors = obs.sensors;
  p.command = command;
  p.contacts = obs.contacts;
  p.primitive = primitive;
  p.fitness = fitness;
  return p;
}

}  // namespace

std::string_view CombinationName(Combination combination) noexcept {
  return kCombinationNames[static_cast<int>(combination)];
}

std::optional<Combination> ParseCombination(std::string_view name) noexcept {
  for (int i = 0; i < static_cast<int>(kCombinationNames.size()); ++i)
    if (kCombinationNames[i] == name) return static_cast<Combination>(i);
  return std::nullopt;
}

std::uint64_t TrialSeed(std::uint64_t run_seed, std::uint64_t generation, std::uint64_t individual,
                        std::uint64_t trial) noexcept {
  return DeriveSeed(run_seed, {generation, individual, trial});
}

void RunTrial(world::Backend& backend, Controller& controller, const world::WorldParams& world,
              const FitnessParams& fitness, const world::TrialStart& start, std::uint64_t seed,
              bool record_points, TrialRecord* record) {
  backend.Reset(start, seed);
  controller.Reset();
  record->seed = seed;
  if (record_points) {
    record->points.clear();
    record->points.reserve(static_cast<std::size_t>(fitness.steps) + 1);
  }
  Scorer scorer;
  scorer.Begin(fitness, world, backend.observation());
  bool stop = scorer.outcome().reached_ball;  // homing from inside tau: nothing left to do
  int t = 0;
  while (true) {
    const world::Observation& obs = backend.observation();
    const world::MotorCommand command = controller.Act(obs);
    if (record_points)
      record->points.push_back(
          MakePoint(obs, command, controller.active_primitive(), scorer.outcome().fitness));
    if (stop || t >= fitness.steps) break;
    backend.Step(command);
    ++t;
    stop = scorer.Step(t, backend.observation());
  }
  record->outcome = scorer.outcome();
}

double CombineFitness(Combination combination, const std::vector<double>& fitnesses,
                      std::vector<double>* scratch, int repeats) noexcept {
  if (fitnesses.empty()) return 0.0;
  switch (combination) {
    case Combination::kMeanOfMin: {
      const std::size_t group = static_cast<std::size_t>(std::max(1, repeats));
      double sum = 0.0;
      int groups = 0;
      for (std::size_t i = 0; i < fitnesses.size(); i += group, ++groups) {
        const std::size_t end = std::min(fitnesses.size(), i + group);
        sum += *std::min_element(fitnesses.begin() + static_cast<std::ptrdiff_t>(i),
                                 fitnesses.begin() + static_cast<std::ptrdiff_t>(end));
      }
      return sum / groups;
    }
    case Combination::kMin:
      return *std::min_element(fitnesses.begin(), fitnesses.end());
    case Combination::kMedian: {
      scratch->assign(fitnesses.begin(), fitnesses.end());
      std::sort(scratch->begin(), scratch->end());
      return SortedMedian(*scratch);
    }
    case Combination::kMean:
    default: {
      double sum = 0.0;
      for (double f : fitnesses) sum += f;
      return sum / static_cast<double>(fitnesses.size());
    }
  }
}

void SubsetStarts(std::uint64_t run_seed, std::uint64_t generation, int num_starts, int k,
                  std::vector<int>* starts) {
  starts->clear();
  for (int s = 0; s < num_starts; ++s) starts->push_back(s);
  if (k <= 0 || k >= num_starts) return;
  // partial Fisher-Yates: the first k places are a uniform draw without replacement
  Rng rng(DeriveSeed(run_seed, {kSubsetKey, generation}));
  for (int i = 0; i < k; ++i) {
    const int j = i + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(num_starts - i)));
    std::swap((*starts)[i], (*starts)[j]);
  }
  starts->resize(static_cast<std::size_t>(k));
  std::sort(starts->begin(), starts->end());
}

Evaluator::Evaluator(world::Backend& backend, const world::WorldParams& world, const TaskSpec& task)
    : backend_(backend), world_(world), task_(task) {
  const auto n = static_cast<std::size_t>(task.trials.NumTrials());
  outcomes_.reserve(n);
  fitnesses_.reserve(n);
  scratch_.reserve(n);
  trial_starts_.reserve(n);
  subset_.reserve(task.trials.starts.size());
}

void Evaluator::RunStart(Controller& controller, std::uint64_t run_seed, std::uint64_t generation,
                         std::uint64_t individual, int s, std::vector<TrialRecord>* records) {
  const TrialSpec& trials = task_.trials;
  for (int r = 0; r < trials.repeats; ++r) {
    const int index = s * trials.repeats + r;
    const std::uint64_t seed =
        TrialSeed(run_seed, generation, individual, static_cast<std::uint64_t>(index));
    TrialRecord* record = &record_;
    if (records) record = &records->emplace_back();
    record->trial = index;
    record->start = s;
    record->repeat = r;
    RunTrial(backend_, controller, world_, task_.fitness, trials.starts[s], seed,
             records != nullptr, record);
    outcomes_.push_back(record->outcome);
    fitnesses_.push_back(record->outcome.fitness);
    trial_starts_.push_back(s);
  }
}

double Evaluator::Evaluate(Controller& controller, std::uint64_t run_seed, std::uint64_t generation,
                           std::uint64_t individual, std::vector<TrialRecord>* records) {
  outcomes_.clear();
  fitnesses_.clear();
  trial_starts_.clear();
  if (records) records->clear();
  const TrialSpec& trials = task_.trials;
  for (int s = 0; s < static_cast<int>(trials.starts.size()); ++s)
    RunStart(controller, run_seed, generation, individual, s, records);
  return CombineFitness(trials.combination, fitnesses_, &scratch_, trials.repeats);
}

double Evaluator::EvaluateTraining(Controller& controller, std::uint64_t run_seed,
                                   std::uint64_t generation, std::uint64_t individual,
                                   std::uint64_t subset_seed) {
  const TrialSpec& trials = task_.trials;
  if (trials.subset_starts <= 0) return Evaluate(controller, run_seed, generation, individual);
  outcomes_.clear();
  fitnesses_.clear();
  trial_starts_.clear();
  SubsetStarts(subset_seed, generation, static_cast<int>(trials.starts.size()),
               trials.subset_starts, &subset_);
  for (int s : subset_) RunStart(controller, run_seed, generation, individual, s, nullptr);
  return CombineFitness(trials.combination, fitnesses_, &scratch_, trials.repeats);
}

bool Succeeded(Task task, const TrialOutcome& o) noexcept {
  switch (task) {
    case Task::kHoming:
      return o.reached_ball;
    case Task::kPushing:
      return o.pushed_into_wall;
    case Task::kSpiralling:
      return o.all_sectors;
    case Task::kPushToGoal:
      return o.scored;
  }
  return false;
}

Verdicts Judge(Task task, const std::vector<TrialOutcome>& outcomes) noexcept {
  Verdicts v;
  v.trials = static_cast<int>(outcomes.size());
  int successes = 0;
  double sum = 0.0;
  for (const TrialOutcome& o : outcomes) {
    v.reached_ball += o.reached_ball;
    v.pushed_into_wall += o.pushed_into_wall;
    v.all_sectors += o.all_sectors;
    v.scored += o.scored;
    v.robot_hit_wall += o.robot_hit_wall;
    successes += Succeeded(task, o);
    sum += o.fitness;
  }
  v.mean_fitness = v.trials > 0 ? sum / v.trials : 0.0;
  v.all_succeeded = v.trials > 0 && successes == v.trials;
  v.any_succeeded = successes > 0;
  return v;
}

}  // namespace evoball::tasks
