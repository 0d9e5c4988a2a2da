#pragma once
/// @file The robot experiments of chapter 8 as tasks::Experiment: a module's controller
/// language, GP parameters and a fitness function that runs every trial of the task on a
/// per-worker world::Backend. A hierarchical experiment evolves an arbitrator over primitives
/// loaded from files. Backends come from an injected factory (lut, bullet or a test fake).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gp/params.h"
#include "tasks/experiment.h"
#include "tasks/hierarchy.h"
#include "tasks/trial.h"
#include "world/backend.h"
#include "world/params.h"

namespace evoball::tasks {

/// Makes one backend (called once per worker, up front).
using BackendFactory = std::function<std::unique_ptr<world::Backend>()>;

/// The fixed facts of one named robot experiment.
struct RobotTaskKind {
  const char* name;   ///< value of `task:` ("ball_homing", ...)
  Task task;          ///< its fitness function
  Module module;      ///< the module whose language is evolved
  bool hierarchical;  ///< evolves an arbitrator over loaded primitives
};

/// The five experiments of chapter 8 (homing, pushing, spiralling, push-to-goal hierarchical
/// and monolithic).
const std::vector<RobotTaskKind>& RobotTaskKinds();
/// The kind named name, or null.
const RobotTaskKind* FindRobotTaskKind(std::string_view name);

/// Everything a robot experiment needs, parsed by io (io/task_config.h).
struct RobotTaskConfig {
  RobotTaskKind kind{"ball_homing", Task::kHoming, Module::kHoming, false};  ///< which one
  world::WorldParams world;         ///< scene geometry (as the backend uses it)
  TaskSpec task;                    ///< fitness parameters and trials
  gp::GpParams gp;                  ///< GP parameters
  std::string backend = "lut";      ///< backend name, for summaries
  std::vector<Primitive> children;  ///< hierarchical: the arbitrated primitives
  /// Evolve pixel-level controllers (MakePixelModuleLanguage, PixelController: IRs and the
  /// camera frame) instead of Lee's over the virtual sensors; not with hierarchical kinds.
  bool pixel = false;
};

/// Formats recorded trials into run-folder files (injected by io, which owns the formats).
using TrajectoryFormatter = std::function<std::vector<std::pair<std::string, std::string>>(
    const std::vector<TrialRecord>& records, const RobotTaskConfig& config, std::uint64_t seed)>;

/// A chapter-8 experiment.
class RobotExperiment final : public Experiment {
 public:
  /// Takes the config and the backend factory; formatter may be empty (no trajectory files).
  RobotExperiment(RobotTaskConfig config, BackendFactory backends,
                  TrajectoryFormatter formatter = {});
  ~RobotExperiment() override;

  std::string name() const override { return config_.kind.name; }  ///< the `task:` name
  /// The evolved module's language (an arbitrator language when hierarchical).
  std::shared_ptr<const gp::PrimitiveSet> primitives() const override { return language_; }
  /// The GP parameters.
  const gp::GpParams& gp_params() const override { return config_.gp; }
  /// One backend, controller and evaluator per worker, created here.
  gp::FitnessFn MakeFitness(int num_workers) override;
  /// The seed of the training subsets (trials.subset_starts) instead of EvalContext::seed.
  void SetRunSeed(std::uint64_t run_seed) override { run_seed_ = run_seed; }
  /// T: every fitness function of chapter 8 lies in [0, T].
  double MaxFitness() const override { return config_.task.fitness.steps; }
  /// "homing: 24/24 trials reached the ball, mean 171.3 of 200".
  std::string Summary(const gp::Individual& individual, std::uint64_t trial_seed) override;
  /// "re-evaluated: best of N candidates on M trials each", or the default label.
  std::string SelectionLabel() const override;
  /// Hierarchical: the children with their content hashes (FormatChildRecords); else none.
  std::vector<std::string> ControllerRecord() const override;
  /// With trials.select_candidates = n > 0: the run's best and the fittest distinct members of
  /// the final population, n in all, each re-evaluated on every start x trials.select_repeats
  /// (seeds TrialSeed(seed, kSelectionGeneration, candidate, trial)); the highest combined
  /// fitness wins (the earlier candidate on ties), its fitness set to that value. Else Best().
  gp::Individual SelectBestOfRun(const gp::Evolution& evolution, std::uint64_t seed) override;
  /// Generation key of the selection trials' seeds (no evolution reaches it).
  static constexpr std::uint64_t kSelectionGeneration = 0xFFFFFFFFull;
  /// best_primitive.txt (the controller as a primitive file), plus the formatter's files for
  /// the best individual's trials (trajectories and a per-trial summary).
  std::vector<std::pair<std::string, std::string>> BestArtifacts(const gp::Individual& individual,
                                                                 std::uint64_t seed) override;

  /// The config.
  const RobotTaskConfig& config() const { return config_; }
  /// Evaluates an individual once on every trial (generation and individual index 0, as
  /// BestArtifacts and `evoball eval` do) with trajectories; returns the combined fitness.
  double EvaluateRecorded(const gp::Individual& individual, std::uint64_t seed,
                          std::vector<TrialRecord>* records, std::vector<TrialOutcome>* outcomes);
  /// A controller running individual (an arbitrator over the children when hierarchical).
  std::unique_ptr<Controller> MakeController(
      std::shared_ptr<const gp::Individual> individual) const;

 private:
  struct Worker;

  RobotTaskConfig config_;
  BackendFactory backends_;
  TrajectoryFormatter formatter_;
  std::shared_ptr<const gp::PrimitiveSet> language_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::optional<std::uint64_t> run_seed_;
};

/// "homing: 22/24 trials succeeded (reached the ball), mean 165.2 of T = 200".
std::string DescribeVerdicts(Task task, const Verdicts& verdicts, int steps);

}  // namespace evoball::tasks
