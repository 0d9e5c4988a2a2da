#include "vision/image_batch.h"

#include <cstddef>
#include <vector>

namespace evoball::vision {

gp::ImageBatch PackImages(const Dataset& dataset, int resolution_index,
                          std::span<const int> indices, double intensity_scale) {
  const int pixels = dataset.pixels[static_cast<std::size_t>(resolution_index)];
  gp::ImageBatch batch;
  batch.Resize(pixels, static_cast<int>(indices.size()));
  std::vector<float> values(static_cast<std::size_t>(pixels));
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const auto img = dataset.Image(resolution_index, indices[i]);
    for (std::size_t p = 0; p < values.size(); ++p)
      values[p] = static_cast<float>(img[p] * intensity_scale);
    batch.Set(static_cast<int>(i), values.data());
  }
  return batch;
}

}  // namespace evoball::vision
