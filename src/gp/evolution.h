#pragma once
/// @file The evolutionary loop (thesis sections 3.4 and 7.1.1): generational or steady-state,
/// tournament selection, optional cellular occupancy and islands with migration. Fitness is a
/// callable evaluated over batches on a ThreadPool; every random draw comes from
/// Rng::Derive(seed, {...}) keyed by (generation, island, event, purpose), never from shared
/// state, so a run is bit-identical for any thread count and resumes bit-identically.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/thread_pool.h"
#include "gp/params.h"
#include "gp/primitives.h"
#include "gp/tree.h"

namespace evoball::gp {

/// What a fitness evaluation knows about itself. Derive trial randomness as
/// Rng::Derive(ctx.seed, {ctx.generation, ctx.individual, trial}).
struct EvalContext {
  std::uint64_t seed = 0;  ///< the run seed
  int generation = 0;      ///< generation being produced (0 = initial population)
  int individual = 0;      ///< index of this evaluation within the generation (all islands)
  int worker = 0;          ///< ThreadPool worker running it: index per-worker state by this
};

/// Fitness of an individual, higher is better. Called concurrently from pool workers; must be
/// a pure function of (individual, ctx.seed, ctx.generation, ctx.individual).
using FitnessFn = std::function<double(const Individual&, const EvalContext&)>;

/// Fitness of a whole batch at once (e.g. a vectorised evaluator in another language): fills
/// (*fitness)[i] for individuals[i] evaluated in contexts[i]; called on the caller's thread.
using BatchFitnessFn =
    std::function<void(const std::vector<const Individual*>& individuals,
                       const std::vector<EvalContext>& contexts, std::vector<double>* fitness)>;

/// Statistics of one generation over all islands (fitness is raw, before parsimony).
struct GenerationStats {
  int generation = 0;            ///< 0 = initial population
  double best = 0.0;             ///< best fitness in the population
  double mean = 0.0;             ///< mean fitness
  double median = 0.0;           ///< median fitness
  double worst = 0.0;            ///< worst fitness
  double mean_size = 0.0;        ///< mean nodes per individual
  double mean_depth = 0.0;       ///< mean individual depth, levels
  std::int64_t evaluations = 0;  ///< fitness evaluations made in this generation
  double seconds = 0.0;          ///< wall time of this generation, s (not reproducible)
};

/// A GP run. Typical use: Initialise(); while (!Done()) RunGeneration(); then Best().
///
/// Migration hooks for a distributed (e.g. MPI) island layer: SetInternalMigration(false), then
/// after each RunGeneration() for which MigrationDue() is true call Emigrants(i) for the local
/// islands, exchange them, and Immigrate(i, received). Immigrants replace the worst members.
class Evolution {
 public:
  /// params must be valid (Validate()); primitives finalised; pool may be null (one thread).
  Evolution(GpParams params, std::shared_ptr<const PrimitiveSet> primitives, FitnessFn fitness,
            ThreadPool* pool, std::uint64_t seed);
  ~Evolution();
  Evolution(const Evolution&) = delete;
  Evolution& operator=(const Evolution&) = delete;

  /// Creates and evaluates the initial population (generation 0) and records its stats.
  void Initialise();
  /// Produces and evaluates the next generation (steady state: population-size offspring).
  void RunGeneration();
  /// Index of the last completed generation (0 after Initialise()).
  int generation() const { return generation_; }
  /// True when params.generations generations have run after the initial one, or the best
  /// fitness reached the target fitness.
  bool Done() const;
  /// Evaluates every batch with batch (one call per batch, on the caller's thread) instead of
  /// the per-individual FitnessFn; an empty function restores the FitnessFn.
  void SetBatchFitness(BatchFitnessFn batch) { batch_fitness_ = std::move(batch); }
  /// Stops early once some individual reaches this fitness (default: never).
  void SetTargetFitness(double fitness) { target_fitness_ = fitness; }
  /// Per-generation statistics, generation 0 first.
  const std::vector<GenerationStats>& Stats() const { return stats_; }
  /// Best individual of the run so far (highest fitness; the earliest one on ties).
  const Individual& Best() const { return best_; }
  /// Fitness evaluations so far.
  std::int64_t evaluations() const { return evaluations_; }

  /// Number of islands.
  int num_islands() const { return static_cast<int>(islands_.size()); }
  /// The current members of an island.
  const std::vector<Individual>& Population(int island = 0) const { return islands_[island]; }
  /// The parameters of the run.
  const GpParams& params() const { return params_; }
  /// The primitive set of the run.
  const PrimitiveSet& primitives() const { return *primitives_; }
  /// The run seed.
  std::uint64_t seed() const { return seed_; }

  /// Migration hook: when false, RunGeneration() never migrates (an outer layer does).
  void SetInternalMigration(bool on) { internal_migration_ = on; }
  /// True when the generation just completed is a migration generation.
  bool MigrationDue() const;
  /// Migration hook: copies of the params.islands.migrants best members of an island.
  std::vector<Individual> Emigrants(int island) const;
  /// Migration hook: the immigrants (evaluated) replace the island's worst members.
  void Immigrate(int island, std::vector<Individual> immigrants);

  /// The whole run state as text (format in docs/gp.md): parameters and primitive signature,
  /// seed, generation, statistics, best-of-run and every population with fitness (hex floats).
  std::string SaveState() const;
  /// Restores a SaveState() text. Throws InputError (source_name, line) if it is corrupt or
  /// comes from another configuration (parameters, primitives or seed differ).
  void LoadState(std::string_view text, std::string_view source_name);

 private:
  struct Pending;  // an offspring waiting for evaluation and insertion
  void Evaluate(std::vector<Pending>& batch, int generation);
  void StepGenerational(int generation);
  void StepSteadyState(int generation);
  void Breed(int island, int generation, int event, int home_cell, int budget,
             const std::vector<double>& score, std::vector<Pending>& out) const;
  std::vector<int> MatingArea(int cell) const;
  std::vector<double> Scores(int island) const;
  int CellOf(int member) const;
  int num_cells() const;
  void Migrate();
  void RecordStats(int generation, std::int64_t evaluations, double seconds);
  std::string ParamsSignature() const;

  GpParams params_;
  std::shared_ptr<const PrimitiveSet> primitives_;
  FitnessFn fitness_;
  BatchFitnessFn batch_fitness_;
  ThreadPool* pool_;
  std::uint64_t seed_;
  std::vector<std::vector<Individual>> islands_;
  std::vector<GenerationStats> stats_;
  Individual best_;
  std::int64_t evaluations_ = 0;
  int generation_ = -1;
  double target_fitness_;
  bool internal_migration_ = true;
};

}  // namespace evoball::gp
