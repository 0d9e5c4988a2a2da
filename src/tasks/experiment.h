#pragma once
/// @file The interface `evoball evolve` runs: an experiment supplies its GP language, GP
/// parameters and a fitness function; io builds experiments from configs
/// (io/experiment_factory.h) and writes what BestArtifacts returns into the run folder.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gp/evolution.h"
#include "gp/params.h"
#include "gp/primitives.h"
#include "gp/tree.h"

namespace evoball::tasks {

/// One evolutionary experiment (a benchmark or a robot task) configured from a file.
class Experiment {
 public:
  virtual ~Experiment() = default;

  /// Task name as in the config's `task:` key (e.g. "multiplexer6").
  virtual std::string name() const = 0;
  /// The GP language, finalised and shared read-only.
  virtual std::shared_ptr<const gp::PrimitiveSet> primitives() const = 0;
  /// The GP parameters (validated).
  virtual const gp::GpParams& gp_params() const = 0;
  /// A fitness function for up to num_workers concurrent callers (per-worker state is indexed
  /// by EvalContext::worker, 0 <= worker < num_workers).
  virtual gp::FitnessFn MakeFitness(int num_workers) = 0;
  /// The run seed, for what must be the same on every island of a run whose islands evolve
  /// with their own seeds (MPI islands): the robot tasks draw their per-generation training
  /// subsets from it. Call before MakeFitness; without it, EvalContext::seed is used.
  virtual void SetRunSeed([[maybe_unused]] std::uint64_t run_seed) {}
  /// The best possible fitness (a run may stop when reached); +infinity when unbounded.
  virtual double MaxFitness() const = 0;
  /// A one-line human summary of an individual (e.g. "64/64 hits, 37 nodes"); noisy tasks judge
  /// it over the trials derived from trial_seed (generation 0, individual 0), deterministic ones
  /// ignore the seed. The run session calls it once, at the end, with a held-out seed.
  virtual std::string Summary(const gp::Individual& individual, std::uint64_t trial_seed) = 0;
  /// What SelectBestOfRun does, for labels (e.g. "re-evaluated: best of 10 candidates on 80
  /// trials each"). Default: the evolution's best, as is.
  virtual std::string SelectionLabel() const { return "the evolution's best, not re-evaluated"; }
  /// The best-of-run to deliver once the run is over. Default: evolution.Best() (the highest
  /// fitness of any single evaluation). Noisy tasks may re-evaluate final candidates instead
  /// (RobotExperiment with `trials.select_candidates`); seed is the run seed.
  virtual gp::Individual SelectBestOfRun(const gp::Evolution& evolution, std::uint64_t seed) {
    (void)seed;
    return evolution.Best();
  }
  /// Lines (without comment markers) every controller file of this experiment carries, naming
  /// what a controller depends on beyond its trees: a hierarchical task's children with their
  /// content hashes (FormatChildRecords). Default: none.
  virtual std::vector<std::string> ControllerRecord() const { return {}; }
  /// Extra files for the run folder about the best individual: (file name, content) pairs,
  /// written by the run session; noisy tasks record trials derived from seed (the held-out seed
  /// Summary gets, so that both agree). Default: none.
  virtual std::vector<std::pair<std::string, std::string>> BestArtifacts(
      const gp::Individual& individual, std::uint64_t seed) {
    (void)individual;
    (void)seed;
    return {};
  }
};

}  // namespace evoball::tasks
