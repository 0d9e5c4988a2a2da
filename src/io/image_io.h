#pragma once
/// @file Line-camera strips as files: a scaled-up grey PNG (OpenCV stays in image_io.cc) and the
/// values as CSV. Files are written atomically (io/files.h).

#include <cstdint>
#include <span>
#include <string>

namespace evoball::io {

/// PNG bytes of a grey strip: pixel i becomes a block scale_x wide and height tall (both >= 1).
std::string EncodeStripPng(std::span<const std::uint8_t> pixels, int scale_x, int height);

/// PNG bytes of a grey image: width * height grey levels, row-major, top row first.
std::string EncodeGreyPng(std::span<const std::uint8_t> pixels, int width, int height);

/// CSV text of a strip: a header "pixel,value" then one line per pixel.
std::string StripCsv(std::span<const std::uint8_t> pixels);

/// The CSV path that goes with a PNG path: "strip.png" -> "strip.csv" (".csv" appended when the
/// name has no ".png").
std::string CsvPathFor(const std::string& png_path);

/// Writes the PNG and its CSV (CsvPathFor) atomically; InputError naming the path when either
/// cannot be written (nothing already there is damaged).
void WriteStrip(const std::string& png_path, std::span<const std::uint8_t> pixels, int scale_x,
                int height);

}  // namespace evoball::io
