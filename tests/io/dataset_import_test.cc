#include "io/dataset_import.h"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/rng.h"
#include "io/dataset_io.h"
#include "io/files.h"
#include "io/sensor_file.h"
#include "support/test_dir.h"
#include "vision/characterise.h"
#include "vision/train.h"

namespace evoball::io {
namespace {

// Strips with a signal: ball images carry a bright bump, goal images a dark band.
class SignalRenderer : public vision::FrameRenderer {
 public:
  void Render(const vision::Scene& scene, std::uint64_t seed,
              std::span<const vision::FrameOut> outs) override {
    for (const vision::FrameOut& o : outs) {
      Rng rng(seed + static_cast<std::uint64_t>(o.pixels));
      for (std::size_t i = 0; i < o.bytes.size(); ++i) {
        int v = static_cast<int>(scene.light_level * 70) + static_cast<int>(rng.UniformInt(40));
        if (scene.has_ball && i % 7 == 3) v += 90;
        o.bytes[i] = static_cast<std::uint8_t>(std::min(v, 255));
      }
    }
  }
};

vision::Dataset RenderedDataset() {
  vision::DatasetConfig c;
  c.seed = 7;
  c.counts.per_category = {80, 80, 50, 50};
  c.splits.train = 40;
  c.splits.validation = 40;
  return vision::RenderDataset(
      c, vision::MakePlan(c, world::WorldParams()),
      [] { return std::make_unique<SignalRenderer>(); }, 2);
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A label-only CSV of n images per category, 32 pixels.
std::string LabelOnlyCsv(int n) {
  std::string s = "label";
  for (int k = 0; k < 32; ++k) s += fmt::format(",p{}", k);
  s += "\n";
  for (const char* label : {"ball", "goal", "ball_goal", "background"})
    for (int i = 0; i < n; ++i) {
      s += label;
      for (int k = 0; k < 32; ++k) s += fmt::format(",{}", (i * 7 + k * 3) % 256);
      s += "\n";
    }
  return s;
}

// The InputError of importing a CSV, or a failure.
InputError CsvError(const std::string& path, const std::string& text) {
  Write(path, text);
  try {
    ReadImportCsv(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text.substr(0, 200);
  return InputError("");
}

TEST(DatasetImport, ExportedAndReimportedDatasetIsIdenticalAndTrainsTheSameSensor) {
  TestDir dir;
  const vision::Dataset d = RenderedDataset();
  Write(dir / "all.csv", ExportDatasetCsv(d, 32));
  const vision::Dataset r =
      vision::MakeImportedDataset(ReadImportCsv(dir / "all.csv"), d.config.seed, d.config.splits);
  EXPECT_TRUE(r.HasGeometry());
  ASSERT_EQ(r.pixels, std::vector<int>{32});
  EXPECT_EQ(r.images[0], d.images[static_cast<std::size_t>(d.ResolutionIndex(32))]);
  EXPECT_EQ(LabelsCsv(r.records), LabelsCsv(d.records));
  ASSERT_EQ(r.splits.size(), d.splits.size());
  for (std::size_t k = 0; k < r.splits.size(); ++k)
    EXPECT_EQ(r.splits[k].indices, d.splits[k].indices);
  // Through the folder and back, then trained: the same sensor bytes.
  WriteDataset(r, dir / "imported", "test", false);
  const vision::Dataset back = ReadDataset(dir / "imported");
  EXPECT_EQ(back.label_columns, r.label_columns);
  vision::TrainConfig c;
  c.gp.population = 60;
  c.gp.generations = 3;
  c.patience = 0;
  c.baselines = false;
  const vision::Sensor a = vision::TrainSensor(c, d, nullptr).sensor;
  const vision::Sensor b = vision::TrainSensor(c, back, nullptr).sensor;
  EXPECT_EQ(FormatSensor(a), FormatSensor(b));
  // A label-only export (the PNG route) gives the same images and categories.
  Write(dir / "labels.csv", "label\n");
  {
    std::string labels = "label\n";
    for (const auto& rec : d.records)
      labels += std::string(vision::CategoryName(rec.category)) + "\n";
    Write(dir / "labels.csv", labels);
  }
  const auto& px = d.images[static_cast<std::size_t>(d.ResolutionIndex(64))];
  const std::size_t half = (static_cast<std::size_t>(d.size()) / 2) * 64;
  Write(dir / "a.png", StripsPng({px.begin(), px.begin() + static_cast<long>(half)}, 64));
  Write(dir / "b.png", StripsPng({px.begin() + static_cast<long>(half), px.end()}, 64));
  const vision::Dataset p =
      vision::MakeImportedDataset(ReadImportPng(dir / "labels.csv", {dir / "a.png", dir / "b.png"}),
                                  d.config.seed, d.config.splits);
  EXPECT_FALSE(p.HasGeometry());
  EXPECT_FALSE(p.HasImageClasses());
  EXPECT_EQ(p.pixels, (std::vector<int>{16, 32, 64}));
  // Sub-sampled as the camera does: the rendered 16 and 32 came from the same 64-pixel frame
  // only for a real camera; here the renderer draws each resolution separately, so check the
  // sub-sampling rule directly.
  EXPECT_EQ(p.images[2], px);
  EXPECT_EQ(p.images[1][0], px[1]);  // pixel 0 of 32 reads the centre-most of pixels 0..1
  for (std::size_t k = 0; k < p.splits.size(); ++k)
    EXPECT_EQ(p.splits[k].indices, d.splits[k].indices);
}

TEST(DatasetImport, CharacterisationWithoutPosesSaysWhatItCannotBuild) {
  TestDir dir;
  Write(dir / "l.csv", LabelOnlyCsv(60));
  vision::SplitConfig splits;
  splits.train = 40;
  splits.validation = 40;
  const vision::Dataset d = vision::MakeImportedDataset(ReadImportCsv(dir / "l.csv"), 3, splits);
  vision::Sensor s;
  s.kind = vision::SensorKind::kBallDetector;
  vision::TrainConfig c;
  c.gp.population = 30;
  c.gp.generations = 1;
  c.patience = 0;
  c.baselines = false;
  s = vision::TrainSensor(c, d, nullptr).sensor;
  const vision::Characterisation ch = vision::Characterise(s, d, {});
  EXPECT_NE(ch.limits.find("one table per category"), std::string::npos) << ch.limits;
  EXPECT_NE(ch.limits.find("ball_width_deg"), std::string::npos);
  for (const auto& cl : ch.classes) EXPECT_TRUE(cl.factors.empty());
  EXPECT_GT(ch.images, 0);
}

TEST(DatasetImport, BadInputNamesFileLineAndColumn) {
  TestDir dir;
  const std::string f = dir / "bad.csv";
  std::string good = LabelOnlyCsv(2);
  {
    // Ragged row: line 3 loses a field.
    std::string t = good;
    const auto line3 = t.find('\n', t.find('\n') + 1) + 1;
    t.erase(t.find(',', line3), 2);
    const InputError e = CsvError(f, t);
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("ragged"), std::string::npos) << e.what();
  }
  {
    std::string t = good;
    t.replace(t.find("ball,0"), 6, "ball,256");
    const InputError e = CsvError(f, t);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "p0");
  }
  {
    std::string t = good;
    t.replace(t.find("\nball_goal"), 10, "\nball_gaol");
    const InputError e = CsvError(f, t);
    EXPECT_EQ(e.key(), "category");
    EXPECT_NE(e.message().find("ball_gaol"), std::string::npos);
  }
  {
    const InputError e = CsvError(f, "label,p0,p1,p3\nball,1,2,3\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.key(), "p3");
  }
  {
    const InputError e = CsvError(f, "label,colour,p0\nball,red,1\n");
    EXPECT_EQ(e.key(), "colour");
  }
  {
    std::string t = "label";
    for (int k = 0; k < 31; ++k) t += fmt::format(",p{}", k);
    const InputError e = CsvError(f, t + "\n");
    EXPECT_NE(e.message().find("31 pixel columns"), std::string::npos);
  }
  {
    std::string t = "ball_present,goal_present,category";
    for (int k = 0; k < 16; ++k) t += fmt::format(",p{}", k);
    t += "\n1,0,goal";
    for (int k = 0; k < 16; ++k) t += ",5";
    const InputError e = CsvError(f, t + "\n");
    EXPECT_EQ(e.key(), "category");
    EXPECT_NE(e.message().find("contradicts"), std::string::npos);
  }
  // PNG strips of different widths, and a label count that does not match.
  Write(dir / "l.csv", "label\nball\nball\n");
  Write(dir / "w32.png", StripsPng(std::vector<std::uint8_t>(32, 9), 32));
  Write(dir / "w64.png", StripsPng(std::vector<std::uint8_t>(64, 9), 64));
  try {
    ReadImportPng(dir / "l.csv", {dir / "w32.png", dir / "w64.png"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir / "w64.png");
    EXPECT_NE(e.message().find("does not match"), std::string::npos);
  }
  try {
    ReadImportPng(dir / "l.csv", {dir / "w32.png"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("2 label rows but 1 strips"), std::string::npos) << e.what();
  }
  // Too few images for the splits: the category is named; nothing is written by the caller.
  Write(f, LabelOnlyCsv(5));
  EXPECT_THROW(vision::MakeImportedDataset(ReadImportCsv(f), 1, vision::SplitConfig{}), InputError);
}

}  // namespace
}  // namespace evoball::io
