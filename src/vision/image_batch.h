#pragma once
/// @file Dataset images as one struct-of-arrays batch for the classifier evaluator (how
/// training scores trees; the vision benchmarks time the same batches).

#include <span>

#include "gp/languages.h"
#include "vision/dataset.h"

namespace evoball::vision {

/// The images `indices` of resolution `resolution_index` (pixels dataset.pixels[index]) as a
/// batch, each grey level times intensity_scale.
gp::ImageBatch PackImages(const Dataset& dataset, int resolution_index,
                          std::span<const int> indices, double intensity_scale);

}  // namespace evoball::vision
