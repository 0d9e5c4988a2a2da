// Inputs the libFuzzer targets found (docs/fuzzing.md), fed to the readers of io/.

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "io/sensor_file.h"
#include "io/trajectory_reader.h"

namespace evoball::io {
namespace {

// fuzz_sensor_file: the shipped ball-position sensor with its `edges` key tagged (`!edges:`, an
// empty key) threw yaml-cpp's TypedBadConversion out of the reader (exit 1) instead of an
// InputError at the line.
TEST(SensorFileFuzzFindings, TaggedEmptyKeyIsAnInputErrorAtItsLine) {
  const std::string text =
      "format: evoball-sensor\nversion: 1\nname: ball_position\nsensor: ball_position\n"
      "intensity_scale: 0.12156862745098039\n"
      "language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, "
      "minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}\n"
      "position: {!edges: [0.3731114864349365, 1.0434319972991943, 192, 0.30886036072886064]}\n"
      "tree: \"(* (% (PIXEL 23.848689041835442) MAX) MIN)\"\n";
  try {
    (void)ParseSensor(text, "fuzz-finding.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "fuzz-finding.yaml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "position");
  }
}

// fuzz_trajectory: a JSON trajectory holding a number too large for a double threw
// nlohmann::json's out_of_range (406, "number overflow") out of the reader, which caught only
// its parse errors, instead of an InputError naming the file.
TEST(TrajectoryFuzzFindings, NumberTooLargeForADoubleIsAnInputError) {
  const std::string text =
      "{\n \n \"cer\": 33333333333333000000000000E0000000000000053491973699054250e3_dis0,";
  try {
    (void)ParseTrajectory(text, "fuzz-finding.json");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "fuzz-finding.json");
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evoball::io
