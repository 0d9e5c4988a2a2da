#pragma once
/// @file Fixed, seeded workloads of the GP engine benchmarks (bench/gp and `evoball bench gp`):
/// a typical 6-tree controller of about 90 nodes with its sensor vector, and classifier trees
/// over a batch of random 32-pixel images.

#include <cstdint>
#include <memory>
#include <vector>

#include "gp/languages.h"
#include "gp/primitives.h"
#include "gp/tree.h"

namespace evoball::bench {

/// The first random individual (ramped, depth <= max_depth) whose size is within tolerance nodes
/// of target_size; deterministic in seed.
gp::Individual IndividualOfSize(const gp::PrimitiveSet& primitives, int target_size, int max_depth,
                                std::uint64_t seed, int tolerance = 0);

/// Controller workload: 9 sensors (8 IR + ball detector), 6 trees, ~90 nodes.
struct ControllerWorkload {
  std::shared_ptr<const gp::PrimitiveSet> language;  ///< controller language, 9 sensors, 6 trees
  gp::Individual controller;                         ///< exactly 90 nodes
  std::vector<double> sensors;                       ///< one sensor vector in [0, 1]
};
/// Builds the controller workload.
ControllerWorkload MakeControllerWorkload(std::uint64_t seed = 1);

/// Classifier workload: `trees` random trees of 40-120 nodes (depth <= 8) and a batch of
/// `images` random 32-pixel images.
struct ClassifierWorkload {
  std::shared_ptr<const gp::PrimitiveSet> language;  ///< PIXEL + EDGE1 + MAX/MIN language
  std::vector<gp::Tree> trees;                       ///< the trees to evaluate
  gp::ImageBatch batch;                              ///< the images
  std::int64_t nodes = 0;                            ///< total nodes over the trees
};
/// Builds the classifier workload.
ClassifierWorkload MakeClassifierWorkload(int trees = 20, int images = 1000,
                                          std::uint64_t seed = 1);

}  // namespace evoball::bench
