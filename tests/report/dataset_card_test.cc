#include "report/dataset_card.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/rng.h"
#include "io/files.h"
#include "support/small_dataset.h"
#include "support/test_dir.h"

namespace evoball::report {
namespace {

using test::SmallDataset;

// Width and height of a PNG (its IHDR chunk).
std::pair<int, int> PngSize(const std::string& png) {
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto be = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(png[at + i]);
    return v;
  };
  return {be(16), be(20)};
}

TEST(DatasetCardTest, CardCountsTheDataset) {
  const vision::Dataset d = SmallDataset();
  const std::string card = DatasetCardMarkdown(d, "evoball test");
  EXPECT_EQ(card.rfind("# Dataset card\n", 0), 0u);
  EXPECT_NE(card.find("`evoball test`"), std::string::npos);
  EXPECT_NE(card.find("(seed 5)"), std::string::npos);
  EXPECT_NE(card.find("- images: 200 at 16, 32, 64 pixels\n"), std::string::npos) << card;
  EXPECT_NE(card.find("| ball | 60 |\n"), std::string::npos);
  EXPECT_NE(card.find("| background | 40 |\n"), std::string::npos);
}

TEST(DatasetCardTest, ContactSheetsAreEvenSpreadsOfTheCategory) {
  const vision::Dataset d = SmallDataset();
  EXPECT_EQ(PngSize(ContactSheetPng(d, vision::Category::kBall, 48)), std::make_pair(512, 48 * 12));
  EXPECT_EQ(PngSize(ContactSheetPng(d, vision::Category::kBall, 10)), std::make_pair(512, 10 * 12));
  EXPECT_NE(ContactSheetPng(d, vision::Category::kBall, 10),
            ContactSheetPng(d, vision::Category::kGoal, 10));
}

TEST(DatasetCardTest, WrittenAndChecksummedWithTheFolder) {
  io::TestDir dir;
  const vision::Dataset d = SmallDataset();
  const std::vector<io::NamedFile> files = DatasetPresentationFiles(d, "evoball test");
  ASSERT_EQ(files.size(), 1u + vision::kNumCategories);
  io::WriteDataset(d, dir / "ds", "evoball test", false, files);
  const std::string sums = io::ReadFile(dir / "ds/checksums.txt");
  for (const io::NamedFile& f : files) {
    EXPECT_EQ(io::ReadFile(dir / ("ds/" + f.name)), f.bytes) << f.name;
    EXPECT_NE(sums.find("  " + f.name + "\n"), std::string::npos) << f.name;
  }
  EXPECT_TRUE(io::FileExists(dir / "ds/contact_ball_goal.png"));
  EXPECT_EQ(io::ReadDataset(dir / "ds").size(), d.size());
  // Without presentation files the folder holds the formats only and still reads back.
  io::WriteDataset(d, dir / "bare", "evoball test", false);
  EXPECT_FALSE(io::FileExists(dir / "bare/card.md"));
  EXPECT_EQ(io::ReadDataset(dir / "bare").size(), d.size());
}

}  // namespace
}  // namespace evoball::report
