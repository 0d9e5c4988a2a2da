#pragma once
/// @file How a dataset folder (docs/vision.md) is presented: its card (card.md: how it was made,
/// counts per category, procedure, split and image class) and one PNG contact sheet per
/// category. io/dataset_io.h writes them into the folder, with the formats, and checksums them.

#include <string>
#include <vector>

#include "io/dataset_io.h"
#include "vision/dataset.h"

namespace evoball::report {

/// The dataset card as Markdown; generator names the program (version, commit).
std::string DatasetCardMarkdown(const vision::Dataset& dataset, const std::string& generator);

/// A PNG contact sheet (bytes) of up to max_images images of one category at the highest
/// stored resolution, spread evenly over the category: each strip scaled up to 512 pixels wide
/// and 10 tall, one under another with 2-pixel grey gaps.
std::string ContactSheetPng(const vision::Dataset& dataset, vision::Category category,
                            int max_images);

/// The presentation files of a dataset folder: card.md and contact_<category>.png (48 images
/// each), for io::WriteDataset.
std::vector<io::NamedFile> DatasetPresentationFiles(const vision::Dataset& dataset,
                                                    const std::string& generator);

}  // namespace evoball::report
