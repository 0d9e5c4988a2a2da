#pragma once
/// @file Datasets from line images made elsewhere (real K213 strips, or strips exported from a
/// rendered dataset): the images and whatever labels came with them become a normal Dataset,
/// with 64-pixel strips sub-sampled to 32 and 16 as the camera does and the splits drawn by
/// seed as for a rendered one. Reading the files is io's business (io/dataset_import.h).

#include <cstdint>
#include <string>
#include <vector>

#include "vision/dataset.h"

namespace evoball::vision {

/// Labelled strips as read from the input files.
struct ImportedImages {
  int pixels = 0;                          ///< strip width: 16, 32 or 64
  std::vector<std::uint8_t> bytes;         ///< records.size() * pixels grey levels, row-major
  std::vector<ImageRecord> records;        ///< labels, index == row
  std::vector<std::string> label_columns;  ///< the labels.csv columns given (in input order)
  std::string source;                      ///< the input files, for the card
};

/// The resolutions an imported dataset holds: {16, 32, 64} for 64-pixel input, else the input's.
std::vector<int> ImportedResolutions(int pixels);

/// Builds the dataset: counts per category, config (seed, pixels, counts, splits) validated as
/// a rendered dataset's, splits by MakeSplits, strips sub-sampled. Throws InputError (key
/// "splits..." or "counts...") when the images cannot fill the splits.
Dataset MakeImportedDataset(ImportedImages images, std::uint64_t seed, const SplitConfig& splits);

}  // namespace evoball::vision
