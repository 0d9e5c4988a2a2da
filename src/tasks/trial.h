#pragma once
/// @file The trial runner: a controller on a world::Backend for up to T control steps from a
/// start, scored by a fitness function; several trials (starts x repeats) per individual,
/// combined by mean, min or median. Every trial's randomness comes from
/// Rng::Derive(run seed, {generation, individual, trial}). Trajectories are recorded only when
/// asked for.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tasks/controller.h"
#include "tasks/fitness.h"
#include "world/backend.h"

namespace evoball::tasks {

/// How the trial fitnesses of one individual are combined (section 3.4).
enum class Combination : int {
  kMean = 0,    ///< the thesis's choice (section 8.1)
  kMin = 1,     ///< the worst trial
  kMedian = 2,  ///< the median trial (mean of the two middle ones for an even count)
  /// The worst repeat of each start, averaged over the starts: robust to the per-trial noise
  /// the repeats sample, graded over the starts (docs/experiments.md, "Reliability").
  kMeanOfMin = 3,
};

/// Stable name of a combination ("mean", "min", "median", "mean_of_min").
std::string_view CombinationName(Combination combination) noexcept;
/// Parses a combination name; nullopt when unknown.
std::optional<Combination> ParseCombination(std::string_view name) noexcept;

/// The trials every individual is evaluated on.
struct TrialSpec {
  std::vector<world::TrialStart> starts;         ///< start states (robot and ball poses)
  int repeats = 1;                               ///< runs of each start
  Combination combination = Combination::kMean;  ///< how trial fitnesses are combined
  /// Best-of-run selection (Experiment::SelectBestOfRun): re-evaluate this many candidates (the
  /// run's best and the fittest distinct members of the final population); 0 = off.
  int select_candidates = 0;
  /// Repeats of every start in that re-evaluation (combined by `combination`).
  int select_repeats = 10;
  /// Starts drawn per generation for the evolution's fitness (Evaluator::EvaluateTraining):
  /// every individual of a generation runs the same k starts, each with all its repeats;
  /// 0 = every start. Everything else (re-selection, eval, transfer, studies) runs every start.
  int subset_starts = 0;
  /// Number of trials: starts x repeats; trial index = start * repeats + repeat.
  int NumTrials() const { return static_cast<int>(starts.size()) * repeats; }
};

/// A task: fitness parameters and trials.
struct TaskSpec {
  FitnessParams fitness;  ///< the fitness function and its parameters (T is fitness.steps)
  TrialSpec trials;       ///< start states and repeats
};

/// One recorded control step.
struct TrajectoryPoint {
  int step = 0;                            ///< control steps since reset (0: initial state)
  Pose2 robot;                             ///< robot pose, m and rad
  Vec2 ball{0.0, 0.0};                     ///< ball centre, m
  std::array<double, world::kNumIr> ir{};  ///< IR readings the controller saw, [0, 1]
  world::VirtualReadings sensors;          ///< virtual-sensor outputs the controller saw
  world::MotorCommand command;             ///< command chosen from these readings
  world::Contacts contacts;                ///< contacts in the step that led here
  int primitive = 0;                       ///< active primitive (hierarchies), else 0
  double fitness = 0.0;                    ///< the trial's fitness so far
};

/// One trial with its outcome and (when recorded) its trajectory.
struct TrialRecord {
  int trial = 0;                        ///< trial index
  int start = 0;                        ///< start index
  int repeat = 0;                       ///< repeat index
  std::uint64_t seed = 0;               ///< the trial seed handed to Backend::Reset
  TrialOutcome outcome;                 ///< fitness and verdicts
  std::vector<TrajectoryPoint> points;  ///< per step, when recorded
};

/// The seed of one trial: DeriveSeed(run seed, {generation, individual, trial}).
std::uint64_t TrialSeed(std::uint64_t run_seed, std::uint64_t generation, std::uint64_t individual,
                        std::uint64_t trial) noexcept;

/// The starts of generation `generation`'s training subset: k of num_starts drawn without
/// replacement by Rng::Derive(run_seed, {key, generation}) (a fixed key), in ascending order,
/// into *starts (cleared first; no allocation once its capacity is num_starts). k <= 0 or
/// k >= num_starts gives every start.
void SubsetStarts(std::uint64_t run_seed, std::uint64_t generation, int num_starts, int k,
                  std::vector<int>* starts);

/// Runs one trial; fills record->outcome and, when record_points, record->points. Throws
/// InputError from Backend::Reset for a bad start.
void RunTrial(world::Backend& backend, Controller& controller, const world::WorldParams& world,
              const FitnessParams& fitness, const world::TrialStart& start, std::uint64_t seed,
              bool record_points, TrialRecord* record);

/// Combines trial fitnesses (trial index = start x repeats + repeat; repeats matters only for
/// kMeanOfMin, where a trailing partial group counts as one start); scratch is reused (no
/// allocation once warm).
double CombineFitness(Combination combination, const std::vector<double>& fitnesses,
                      std::vector<double>* scratch, int repeats = 1) noexcept;

/// Evaluates controllers on a task with one backend: the per-worker evaluation state.
class Evaluator {
 public:
  /// Keeps references to backend, world and task; they must outlive the evaluator.
  Evaluator(world::Backend& backend, const world::WorldParams& world, const TaskSpec& task);

  /// Runs every trial of the task and returns the combined fitness. Trial t of (generation,
  /// individual) uses TrialSeed(run_seed, generation, individual, t). When records is not
  /// null it receives one TrialRecord per trial with trajectories.
  double Evaluate(Controller& controller, std::uint64_t run_seed, std::uint64_t generation,
                  std::uint64_t individual, std::vector<TrialRecord>* records = nullptr);

  /// The evolution's fitness: with trials.subset_starts = k > 0 only generation's subset of k
  /// starts (SubsetStarts(subset_seed, generation, ...)), each with all its repeats; trial t
  /// keeps its full-set index (start x repeats + repeat) and seed TrialSeed(run_seed,
  /// generation, individual, t), and trials.combination applies to the subset's trials. With
  /// k = 0 exactly Evaluate (subset_seed unused).
  double EvaluateTraining(Controller& controller, std::uint64_t run_seed, std::uint64_t generation,
                          std::uint64_t individual, std::uint64_t subset_seed);

  /// The outcomes of the last Evaluate, one per trial.
  const std::vector<TrialOutcome>& outcomes() const { return outcomes_; }
  /// The start index of each of the last evaluation's trials (parallel to outcomes()).
  const std::vector<int>& trial_starts() const { return trial_starts_; }
  /// The backend.
  world::Backend& backend() { return backend_; }

 private:
  // Runs start s's repeats with full-set trial indices; appends outcomes and fitnesses.
  void RunStart(Controller& controller, std::uint64_t run_seed, std::uint64_t generation,
                std::uint64_t individual, int s, std::vector<TrialRecord>* records);

  world::Backend& backend_;
  const world::WorldParams& world_;
  const TaskSpec& task_;
  std::vector<TrialOutcome> outcomes_;
  std::vector<double> fitnesses_;
  std::vector<double> scratch_;
  std::vector<int> trial_starts_;
  std::vector<int> subset_;
  TrialRecord record_;
};

/// The verdicts over a set of trials (an individual's evaluation).
struct Verdicts {
  int trials = 0;             ///< number of trials
  int reached_ball = 0;       ///< trials in which the ball was reached (homing)
  int pushed_into_wall = 0;   ///< trials in which the ball was pushed forwards into a wall
  int all_sectors = 0;        ///< trials in which every sector was visited
  int scored = 0;             ///< trials in which a goal was scored
  int robot_hit_wall = 0;     ///< trials that ended by the robot hitting a wall
  double mean_fitness = 0.0;  ///< mean trial fitness
  /// True when the task's own verdict holds in every trial (reached / pushed / all sectors /
  /// scored): the controller solves the task from every start.
  bool all_succeeded = false;
  /// True when the verdict holds in at least one trial.
  bool any_succeeded = false;
};

/// Counts the verdicts of outcomes for a task.
Verdicts Judge(Task task, const std::vector<TrialOutcome>& outcomes) noexcept;

/// The task's own success verdict for one trial.
bool Succeeded(Task task, const TrialOutcome& outcome) noexcept;

}  // namespace evoball::tasks
