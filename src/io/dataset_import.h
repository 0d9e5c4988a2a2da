#pragma once
/// @file Input and output of labelled line images outside a dataset folder (docs/vision.md,
/// "Importing line images"): a CSV of label columns and pixel columns p0..pN-1, or PNG strips
/// (one image per row) with a labels CSV; and the CSV export of a dataset at one resolution.
/// Every input is checked whole before anything is returned.

#include <string>
#include <vector>

#include "vision/dataset.h"
#include "vision/dataset_import.h"

namespace evoball::io {

/// Reads a CSV of labelled strips: a header naming label columns (those of labels.csv, or
/// `label` for `category`) and pixel columns p0..pN-1 (N = 16, 32 or 64), then one row per
/// image. Throws InputError naming file, line and column on a ragged row, a grey level outside
/// 0-255, an unknown label or column, or a missing category.
vision::ImportedImages ReadImportCsv(const std::string& path);

/// Reads PNG strips (8-bit grey, one image per pixel row, all of one width 16, 32 or 64; files
/// in the order given) with a labels CSV of one row per strip (label columns only). Throws
/// InputError as ReadImportCsv, and on mismatched widths or a row count that differs from the
/// strips'.
vision::ImportedImages ReadImportPng(const std::string& labels_path,
                                     const std::vector<std::string>& png_paths);

/// The dataset's images at one stored resolution as an import CSV: every labels.csv column,
/// then p0..pN-1. Throws InputError (key "pixels") for a resolution the dataset lacks.
/// with_pixels false: the label columns only (the labels CSV of PNG strips).
std::string ExportDatasetCsv(const vision::Dataset& dataset, int pixels, bool with_pixels = true);

/// An 8-bit grey PNG (bytes) of strips: one image of `pixels` grey levels per row.
std::string StripsPng(const std::vector<std::uint8_t>& bytes, int pixels);

}  // namespace evoball::io
