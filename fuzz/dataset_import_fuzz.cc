// libFuzzer target: the line-image import of `evoball dataset import` (io/dataset_import.h).
// Byte 0 even: the rest is an import CSV (ReadImportCsv); odd: it is the labels CSV beside a
// fixed PNG of two 16-pixel strips (ReadImportPng). Imported images must make a dataset (or an
// InputError about its splits) whose CSV export reads back to the same grey levels.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/dataset_import.h"
#include "vision/dataset.h"
#include "vision/dataset_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = evoball::fuzz;
  namespace io = evoball::io;
  namespace vision = evoball::vision;
  if (size == 0) return 0;
  static const std::string csv_path = fuzz::ScratchPath(".import.csv");
  static const std::string png_path = [] {
    std::vector<std::uint8_t> strips(32);
    for (std::size_t p = 0; p < strips.size(); ++p) strips[p] = static_cast<std::uint8_t>(p * 7);
    const std::string path = fuzz::ScratchPath(".two.png");
    fuzz::WriteScratch(path, io::StripsPng(strips, 16));
    return path;
  }();
  fuzz::WriteScratch(csv_path, fuzz::Text(data + 1, size - 1));
  const bool png = data[0] % 2 == 1;
  vision::ImportedImages images;
  if (!fuzz::Accepts([&] {
        images = png ? io::ReadImportPng(csv_path, {png_path}) : io::ReadImportCsv(csv_path);
      }))
    return 0;
  fuzz::Expect(
      !images.records.empty() &&
          images.bytes.size() == images.records.size() * static_cast<std::size_t>(images.pixels),
      "accepted images that are not one whole strip per row");
  const std::vector<std::uint8_t> bytes = images.bytes;
  const int pixels = images.pixels;
  vision::SplitConfig splits;
  splits.train = 1;
  splits.validation = 1;
  vision::Dataset dataset;
  if (!fuzz::Accepts([&] { dataset = vision::MakeImportedDataset(images, 7, splits); })) return 0;
  const std::string exported = io::ExportDatasetCsv(dataset, pixels);
  vision::ImportedImages again;
  fuzz::Expect(
      fuzz::Accepts([&] { again = io::ReadImportCsv(fuzz::WriteScratch(csv_path, exported)); }),
      "the CSV export of an imported dataset does not import:\n" + exported);
  fuzz::Expect(again.bytes == bytes, "the CSV export does not read back to the same grey levels");
  return 0;
}
