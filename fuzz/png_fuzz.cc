// libFuzzer target: the PNG decoding of `evoball dataset import --labels L --png FILE`
// (io/dataset_import.h ReadImportPng, OpenCV's decoder behind it). Byte 0 is the number of label
// rows the labels CSV holds (so that a PNG with that many strips is accepted); the rest is the
// PNG file. Accepted strips must be whole images of the stated width, and become a dataset.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "io/dataset_import.h"
#include "vision/dataset.h"
#include "vision/dataset_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = evoball::fuzz;
  namespace vision = evoball::vision;
  if (size == 0) return 0;
  static const std::string png_path = fuzz::ScratchPath(".strips.png");
  static const std::string labels_path = fuzz::ScratchPath(".labels.csv");
  std::string labels = "label\n";
  for (int row = 0; row < data[0]; ++row) labels += row % 2 == 0 ? "ball\n" : "background\n";
  fuzz::WriteScratch(labels_path, labels);
  fuzz::WriteScratch(png_path, fuzz::Text(data + 1, size - 1));
  vision::ImportedImages images;
  if (!fuzz::Accepts([&] { images = evoball::io::ReadImportPng(labels_path, {png_path}); }))
    return 0;
  fuzz::Expect(images.pixels == 16 || images.pixels == 32 || images.pixels == 64,
               "accepted strips of a width other than 16, 32 or 64");
  fuzz::Expect(
      images.records.size() == data[0] &&
          images.bytes.size() == images.records.size() * static_cast<std::size_t>(images.pixels),
      "accepted strips that are not one whole image per label row");
  vision::SplitConfig splits;
  splits.train = 1;
  splits.validation = 1;
  fuzz::Accepts([&] { (void)vision::MakeImportedDataset(images, 7, splits); });
  return 0;
}
