#include "io/image_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/error.h"
#include "io/files.h"

namespace evoball::io {

std::string EncodeStripPng(std::span<const std::uint8_t> pixels, int scale_x, int height) {
  EVOBALL_CHECK(scale_x >= 1 && height >= 1 && !pixels.empty(), "bad strip image size");
  const int width = static_cast<int>(pixels.size()) * scale_x;
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    auto* row = image.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x) row[x] = pixels[x / scale_x];
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError("OpenCV cannot encode a PNG");
  return std::string(bytes.begin(), bytes.end());
}

std::string EncodeGreyPng(std::span<const std::uint8_t> pixels, int width, int height) {
  EVOBALL_CHECK(
      width >= 1 && height >= 1 && pixels.size() == static_cast<std::size_t>(width) * height,
      "bad grey image size");
  const cv::Mat image(height, width, CV_8UC1, const_cast<std::uint8_t*>(pixels.data()));
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError("OpenCV cannot encode a PNG");
  return std::string(bytes.begin(), bytes.end());
}

std::string StripCsv(std::span<const std::uint8_t> pixels) {
  std::string out = "pixel,value\n";
  for (std::size_t i = 0; i < pixels.size(); ++i)
    out += std::to_string(i) + "," + std::to_string(static_cast<int>(pixels[i])) + "\n";
  return out;
}

std::string CsvPathFor(const std::string& png_path) {
  const std::string ext = ".png";
  if (png_path.size() > ext.size() &&
      png_path.compare(png_path.size() - ext.size(), ext.size(), ext) == 0)
    return png_path.substr(0, png_path.size() - ext.size()) + ".csv";
  return png_path + ".csv";
}

void WriteStrip(const std::string& png_path, std::span<const std::uint8_t> pixels, int scale_x,
                int height) {
  const std::string png = EncodeStripPng(pixels, scale_x, height);
  const std::string csv = StripCsv(pixels);
  WriteFileAtomic(png_path, png);
  WriteFileAtomic(CsvPathFor(png_path), csv);
}

}  // namespace evoball::io
