#pragma once
/// @file A small rendered dataset for tests of dataset formats and presentation: a deterministic
/// stand-in for the camera (noise whose level follows the scene's light) over the real sampling
/// plan.

#include <cstdint>
#include <memory>
#include <span>

#include "core/rng.h"
#include "vision/dataset.h"
#include "world/params.h"

namespace evoball::test {

/// Deterministic stand-in for the camera: grey levels 80 * light + U{0..59}.
class NoiseRenderer : public vision::FrameRenderer {
 public:
  void Render(const vision::Scene& scene, std::uint64_t seed,
              std::span<const vision::FrameOut> outs) override {
    for (const vision::FrameOut& o : outs) {
      Rng rng(seed + static_cast<std::uint64_t>(o.pixels));
      for (auto& b : o.bytes)
        b = static_cast<std::uint8_t>(scene.light_level * 80 + rng.UniformInt(std::uint64_t{60}));
    }
  }
};

/// The config of SmallDataset: seed 5, 60/60/40/40 images, 20 train and 20 validation a class.
inline vision::DatasetConfig SmallDatasetConfig() {
  vision::DatasetConfig c;
  c.seed = 5;
  c.counts.per_category = {60, 60, 40, 40};
  c.splits.train = 20;
  c.splits.validation = 20;
  return c;
}

/// SmallDatasetConfig rendered with NoiseRenderer on two threads.
inline vision::Dataset SmallDataset() {
  const vision::DatasetConfig c = SmallDatasetConfig();
  return vision::RenderDataset(
      c, vision::MakePlan(c, world::WorldParams()),
      [] { return std::make_unique<NoiseRenderer>(); }, 2);
}

}  // namespace evoball::test
