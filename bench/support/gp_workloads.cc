#include "bench/support/gp_workloads.h"

#include <cstdlib>

#include "core/rng.h"
#include "gp/operators.h"

namespace evoball::bench {

using gp::ClassifierOptions;
using gp::Individual;
using gp::PrimitiveSet;
using gp::Tree;

Individual IndividualOfSize(const PrimitiveSet& primitives, int target_size, int max_depth,
                            std::uint64_t seed, int tolerance) {
  for (std::uint64_t k = 0;; ++k) {
    Rng rng = Rng::Derive(seed, {k});
    const int depth = 2 + static_cast<int>(k % static_cast<std::uint64_t>(max_depth - 1));
    Individual ind = gp::GenerateIndividual(primitives, depth, k % 2 == 1, rng);
    if (std::abs(ind.Size() - target_size) <= tolerance) return ind;
  }
}

ControllerWorkload MakeControllerWorkload(std::uint64_t seed) {
  ControllerWorkload w;
  w.language = gp::MakeControllerLanguage(
      {"ir0", "ir1", "ir2", "ir3", "ir4", "ir5", "ir6", "ir7", "ball"}, 6);
  w.controller = IndividualOfSize(*w.language, 90, 5, seed);
  Rng rng = Rng::Derive(seed, {0xb0b});
  for (int i = 0; i < 9; ++i) w.sensors.push_back(rng.Uniform());
  return w;
}

ClassifierWorkload MakeClassifierWorkload(int trees, int images, std::uint64_t seed) {
  ClassifierWorkload w;
  ClassifierOptions o;
  o.pixels = 32;
  w.language = gp::MakeClassifierLanguage(o);
  Rng rng = Rng::Derive(seed, {0xc1a5});
  while (static_cast<int>(w.trees.size()) < trees) {
    Tree t = gp::GenerateTree(*w.language, gp::kClassifierReal,
                              3 + static_cast<int>(rng.UniformInt(6)), rng.Bernoulli(0.5), rng);
    if (t.Size() < 40 || t.Size() > 120) continue;
    w.nodes += t.Size();
    w.trees.push_back(std::move(t));
  }
  w.batch.Resize(32, images);
  std::vector<float> img(32);
  for (int i = 0; i < images; ++i) {
    for (float& v : img) v = static_cast<float>(rng.Uniform());
    w.batch.Set(i, img.data());
  }
  return w;
}

}  // namespace evoball::bench
