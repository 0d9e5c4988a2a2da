#include "config/toy_image_config.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace evoball::config {
namespace {

tasks::ToyImageParams Parse(const std::string& yaml) {
  ConfigReader root = ConfigReader::FromString(yaml, "t.yaml");
  ConfigReader section = root.Child("toy_image");
  return ReadToyImageParams(section);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ToyImageConfig, ReadsEveryKey) {
  const tasks::ToyImageParams t = Parse(
      "toy_image:\n  images: 40\n  validation_images: 7\n  data_seed: 9\n  noise_sd: 0.05\n"
      "  pixels: 16\n  with_minmax: false\n  with_edge1: false\n  with_edge2: true\n"
      "  minmax_index: true\n  pixel_terminals: true\n  constant_range: [-1, 2]\n");
  EXPECT_EQ(t.images, 40);
  EXPECT_EQ(t.validation_images, 7);
  EXPECT_EQ(t.data_seed, 9u);
  EXPECT_EQ(t.noise_sd, 0.05);
  EXPECT_EQ(t.language.pixels, 16);
  EXPECT_FALSE(t.language.with_minmax);
  EXPECT_FALSE(t.language.with_edge1);
  EXPECT_TRUE(t.language.with_edge2);
  EXPECT_TRUE(t.language.minmax_index);
  EXPECT_TRUE(t.language.pixel_terminals);
  EXPECT_EQ(t.language.constant_lo, -1.0);
  EXPECT_EQ(t.language.constant_hi, 2.0);
  const tasks::ToyImageParams defaults = Parse("toy_image: {}\n");
  EXPECT_EQ(defaults.images, tasks::ToyImageParams{}.images);
  EXPECT_EQ(defaults.language.constant_hi, tasks::ToyImageParams{}.language.constant_hi);
}

TEST(ToyImageConfig, WritesWhatItReads) {
  const tasks::ToyImageParams t =
      Parse("toy_image:\n  images: 40\n  pixels: 16\n  constant_range: [-1, 2]\n");
  tasks::ToyImageParams copy = t;
  WriteArchive w(2);
  Serialize(&w, &copy);
  const std::string yaml = "toy_image:\n" + w.text();
  EXPECT_NE(yaml.find("  constant_range: [-1, 2]\n"), std::string::npos) << yaml;
  const tasks::ToyImageParams again = Parse(yaml);
  EXPECT_EQ(again.images, 40);
  EXPECT_EQ(again.language.pixels, 16);
  EXPECT_EQ(again.language.constant_lo, -1.0);
  EXPECT_EQ(again.language.constant_hi, 2.0);
}

TEST(ToyImageConfig, BadValuesNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("toy_image:\n  images: 4\n  constant_range: [2, 1]\n"),
            "t.yaml:3: key 'toy_image.constant_range': expected [lo, hi] with lo < hi");
  EXPECT_EQ(ErrorOf("toy_image:\n  constant_range: [1]\n"),
            "t.yaml:2: key 'toy_image.constant_range': expected [lo, hi] with lo < hi");
  EXPECT_NE(ErrorOf("toy_image:\n  pixel: 16\n").find("t.yaml:2: key 'toy_image.pixel'"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("toy_image:\n  with_edge2: maybe\n").find("t.yaml:2: key 'toy_image.with_edge2'"),
      std::string::npos);
}

}  // namespace
}  // namespace evoball::config
