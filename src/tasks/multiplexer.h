#pragma once
/// @file Koza's 6-multiplexer in Lee's controller language: a benchmark problem of the GP engine.
/// Six sensor terminals a0 a1 d0 d1 d2 d3 carry the address and data bits as 0/1 values and
/// are compared (GE) with each other or with constants in [0,1]; one tree gives the output bit,
/// which must equal d[a0 + 2 a1]. Fitness = hits over the 64 cases.

#include <array>
#include <memory>
#include <string>

#include "tasks/experiment.h"

namespace evoball::tasks {

/// The 6-multiplexer experiment (config `task: multiplexer6`).
class MultiplexerExperiment : public Experiment {
 public:
  /// params are validated here (InputError naming the key).
  explicit MultiplexerExperiment(const gp::GpParams& params);

  std::string name() const override { return "multiplexer6"; }  ///< "multiplexer6"
  /// Controller language, 6 sensors, 1 tree.
  std::shared_ptr<const gp::PrimitiveSet> primitives() const override { return primitives_; }
  /// The GP parameters.
  const gp::GpParams& gp_params() const override { return params_; }
  /// Hits over the 64 cases (stateless: any number of workers).
  gp::FitnessFn MakeFitness(int num_workers) override;
  /// 64.
  double MaxFitness() const override { return 64.0; }
  /// "H/64 hits, N nodes, depth D".
  std::string Summary(const gp::Individual& individual, std::uint64_t trial_seed) override;
  /// truth_table.txt: the 64 cases with the individual's output.
  std::vector<std::pair<std::string, std::string>> BestArtifacts(const gp::Individual& individual,
                                                                 std::uint64_t seed) override;

  /// Number of cases the individual gets right (0..64).
  static int Hits(const gp::Individual& individual) noexcept;

 private:
  gp::GpParams params_;
  std::shared_ptr<const gp::PrimitiveSet> primitives_;
};

}  // namespace evoball::tasks
