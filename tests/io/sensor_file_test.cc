#include "io/sensor_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "gp/sexpr.h"
#include "io/files.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

vision::Sensor PositionSensor() {
  vision::Sensor s;
  s.name = "ball_position";
  s.kind = vision::SensorKind::kBallPosition;
  s.language.pixels = 32;
  s.language.with_edge2 = true;
  s.intensity_scale = 31.0 / 255.0;
  s.language.intensity_max = 31.0;
  s.primitives = gp::MakeClassifierLanguage(s.language);
  s.tree = gp::ParseTreeSexpr("(IFLTE (PIXEL 3.25) MAX (EDGE1 (- MIN 0.1)) (% 7 MIN))",
                              *s.primitives, 0, "t");
  s.position_edges = {-1.5, 0.25, 9};
  s.position_values = {0.1, 0.3, 0.6, 0.9};
  s.provenance.dataset = "/tmp/ds";
  s.provenance.dataset_hash = "0123456789abcdef";
  s.provenance.seed = 7;
  s.provenance.validation_fitness = 0.8125;
  s.provenance.config = "configs/sensors/ball_position.yaml";
  return s;
}

TEST(SensorFile, RoundTripsExactly) {
  const vision::Sensor s = PositionSensor();
  const std::string text = FormatSensor(s);
  const vision::Sensor r = ParseSensor(text, "s.yaml");
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.kind, s.kind);
  EXPECT_EQ(r.tree, s.tree);
  EXPECT_EQ(r.intensity_scale, s.intensity_scale);
  EXPECT_EQ(r.language.with_edge2, true);
  EXPECT_EQ(r.language.intensity_max, 31.0);
  EXPECT_EQ(r.position_edges, s.position_edges);
  EXPECT_EQ(r.position_values, s.position_values);
  EXPECT_EQ(r.provenance.dataset_hash, s.provenance.dataset_hash);
  EXPECT_EQ(r.provenance.validation_fitness, 0.8125);
  EXPECT_EQ(FormatSensor(r), text);
  // Same readings on an image.
  std::vector<std::uint8_t> img(32);
  for (int i = 0; i < 32; ++i) img[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i * 7);
  EXPECT_EQ(r.Read(img), s.Read(img));
}

TEST(SensorFile, TheShippedSensorsFormatBackToTheirBytes) {
  // the shipped files were written by FormatSensor: reading and writing them through the
  // sections' field lists (config/sensor_file_config.h) gives the same bytes.
  for (const char* name : {"ball_detector", "goal_detector", "ball_position"}) {
    const std::string path =
        std::string(EVOBALL_SOURCE_DIR) + "/data/sensors/trained/" + name + ".yaml";
    const std::string text = ReadFile(path);
    EXPECT_EQ(FormatSensor(ParseSensor(text, path)), text) << path;
  }
}

TEST(SensorFile, SectionErrorsNameTheirLineAndKey) {
  const std::string text = FormatSensor(PositionSensor());
  auto error_of = [](const std::string& t) {
    try {
      ParseSensor(t, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string t = text;
  t.replace(t.find("pixels: 32"), 10, "pixels: 30");
  EXPECT_EQ(error_of(t), "s.yaml:7: key 'language.pixels': must be 16, 32 or 64, got 30");
  t = text;
  t.replace(t.find("edges: "), 7, "edgez: ");
  EXPECT_EQ(error_of(t), "s.yaml:8: key 'position.edges': is required");
  t = text;
  t.replace(t.find("  seed: 7"), 9, "  seed: x");
  EXPECT_NE(error_of(t).find("s.yaml:14: key 'provenance.seed'"), std::string::npos) << error_of(t);
  t = text;
  t.replace(t.find("  seed: 7"), 9, "  sead: 7");
  EXPECT_NE(error_of(t).find("s.yaml:14: key 'provenance.sead'"), std::string::npos) << error_of(t);
}

TEST(SensorFile, WrongPixelCountAndBadTreesAreInputErrors) {
  const std::string text = FormatSensor(PositionSensor());
  try {
    ParseSensor(text, "s.yaml", 64);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "language.pixels");
  }
  std::string bad = text;
  bad.replace(bad.find("(IFLTE"), 6, "(NOPE");
  EXPECT_THROW(ParseSensor(bad, "s.yaml"), InputError);
  std::string typo = text;
  typo.replace(typo.find("intensity_scale"), 15, "intensity_scael");
  try {
    ParseSensor(typo, "s.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "intensity_scael");
  }
  EXPECT_THROW(LoadSensor("no_such_sensor_anywhere"), InputError);
}

// a characterisation table where a trained sensor file is expected: named for what it is
TEST(SensorFile, ATableGivenAsASensorFileSaysSo) {
  try {
    LoadSensor(std::string(EVOBALL_SOURCE_DIR) + "/data/sensors/trained/goal_detector_table.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "classes");
    EXPECT_NE(e.message().find("characterisation table"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("not a trained sensor file"), std::string::npos) << e.message();
  }
}

TEST(SensorFile, WritesAtomicallyAndLoadsByPath) {
  TestDir dir;
  WriteSensor(dir / "sub/p.yaml", PositionSensor());
  const vision::Sensor r = LoadSensor(dir / "sub/p.yaml", 32);
  EXPECT_EQ(r.name, "ball_position");
}

TEST(TrainConfigIo, ShippedConfigsCarryTheThesisParameters) {
  const vision::TrainConfig b = LoadTrainConfig("configs/sensors/ball_detector.yaml");
  EXPECT_EQ(b.kind, vision::SensorKind::kBallDetector);
  EXPECT_EQ(b.gp.population, 1000);
  EXPECT_EQ(b.gp.loop, gp::Loop::kSteadyState);
  EXPECT_EQ(b.gp.max_depth_crossover, 8);
  EXPECT_EQ(b.gp.crossover_any, 0.2);
  EXPECT_EQ(b.gp.crossover_function, 0.15);
  EXPECT_EQ(b.gp.copy, 0.15);
  EXPECT_EQ(b.gp.mutation, 0.5);
  EXPECT_EQ(b.language.pixels, 32);
  EXPECT_FALSE(b.language.with_edge1);
  EXPECT_TRUE(b.language.with_minmax);
  const vision::TrainConfig g = LoadTrainConfig("configs/sensors/goal_detector.yaml");
  EXPECT_EQ(g.gp.max_depth_crossover, 14);
  EXPECT_EQ(g.train_split, "goal_train");
  // The goal detector is scored on the mixed validation set too.
  EXPECT_EQ(g.report_splits, std::vector<std::string>{"validation"});
  EXPECT_TRUE(b.report_splits.empty());
  const vision::TrainConfig p = LoadTrainConfig("configs/sensors/ball_position.yaml");
  EXPECT_EQ(p.kind, vision::SensorKind::kBallPosition);
  const vision::TrainConfig m =
      LoadTrainConfig("configs/sensors/ablation/ball_detector_no_minmax.yaml");
  EXPECT_FALSE(m.language.with_minmax);
  const vision::TrainConfig o =
      LoadTrainConfig("configs/sensors/ball_detector.yaml", {"language.pixels=16", "seed=3"});
  EXPECT_EQ(o.language.pixels, 16);
  EXPECT_EQ(o.seed, 3u);
}

TEST(TrainConfigIo, BadValuesNameTheirKey) {
  auto fails_on = [](const std::string& yaml, const std::string& key) {
    config::ConfigReader r = config::ConfigReader::FromString(yaml, "c.yaml");
    try {
      ReadTrainConfig(r);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << yaml;
    }
  };
  fails_on("sensor: ball_detectr\n", "sensor");
  fails_on("sensor: ball_detector\nlanguage: {pixels: 24}\n", "language.pixels");
  fails_on("sensor: ball_detector\npatience: -1\n", "patience");
  fails_on("sensor: ball_detector\npopulation: 5\n", "population");
}

}  // namespace
}  // namespace evoball::io

#include "io/sensor_tables.h"

namespace evoball::io {
namespace {

TEST(ShippedSensors, LoadByNameAndTheirTablesLoadIntoTheLutFormat) {
  for (const char* name : {"ball_detector", "goal_detector", "ball_position"}) {
    const vision::Sensor s = LoadSensor(name, 32);
    EXPECT_EQ(s.name, name);
    EXPECT_GT(s.provenance.validation_fitness, 0.8) << name;
    EXPECT_THROW(LoadSensor(name, 64), InputError) << name;
  }
  SensorTablePaths paths;
  paths.ball_detector = "data/sensors/trained/ball_detector_table.yaml";
  paths.goal_detector = "data/sensors/trained/goal_detector_table.yaml";
  paths.ball_position = "data/sensors/trained/ball_position_table.yaml";
  const auto tables = LoadSensorCharacterisation(paths);
  ASSERT_NE(tables, nullptr);
  EXPECT_EQ(world::CheckDetector(tables->ball_detector, "ball_detector"), "");
  EXPECT_EQ(world::CheckDetector(tables->goal_detector, "goal_detector"), "");
  EXPECT_EQ(world::CheckPosition(tables->ball_position), "");
}

}  // namespace
}  // namespace evoball::io

namespace evoball::io {
namespace {

TEST(ShippedSensors, TheTrainedSensorsHomingConfigUsesTheirTables) {
  config::ConfigReader root =
      config::ConfigReader::FromFile("configs/ball_homing_trained_sensors.yaml");
  config::ConfigReader section = root.Child("sensor_tables");
  const SensorTablePaths paths = ReadSensorTablePaths(section);
  EXPECT_EQ(paths.ball_detector, "data/sensors/trained/ball_detector_table.yaml");
  EXPECT_EQ(paths.goal_detector, "data/sensors/trained/goal_detector_table.yaml");
  EXPECT_EQ(paths.ball_position, "data/sensors/trained/ball_position_table.yaml");
  const auto tables = LoadSensorCharacterisation(paths);
  ASSERT_NE(tables, nullptr);
  EXPECT_NE(tables->ball_detector.provenance.find("evoball sensor characterise"),
            std::string::npos);
}

}  // namespace
}  // namespace evoball::io

namespace evoball::io {
namespace {

TEST(DatasetHash, NamesTheDataNotTheProgramThatWroteIt) {
  TestDir a, b, c;
  const std::string data = "0123456789abcdef  images_32.u8\nfedcba9876543210  labels.csv\n";
  WriteFileAtomic(a / "checksums.txt",
                  data + "1111111111111111  dataset.json\n2222222222222222  card.md\n");
  WriteFileAtomic(b / "checksums.txt",
                  data + "3333333333333333  dataset.json\n4444444444444444  card.md\n");
  WriteFileAtomic(c / "checksums.txt",
                  "0123456789abcdef  images_32.u8\nfedcba9876543211  labels.csv\n"
                  "1111111111111111  dataset.json\n2222222222222222  card.md\n");
  EXPECT_EQ(DatasetHash(a.path()), DatasetHash(b.path()));
  EXPECT_NE(DatasetHash(a.path()), DatasetHash(c.path()));
  EXPECT_EQ(DatasetHash(a.path()).size(), 16u);
  EXPECT_THROW(DatasetHash(a / "missing"), InputError);
}

}  // namespace
}  // namespace evoball::io
