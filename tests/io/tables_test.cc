// Tests of the table file formats, their errors, and the Nolfi sample importer.

#include "io/tables.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "io/files.h"

namespace evoball::io {
namespace {

world::IrObjectTable Small() {
  world::IrObjectTable t;
  t.first_distance_m = 0.002;
  t.distance_step_m = 0.002;
  t.num_distances = 2;
  t.num_angles = 4;
  for (int i = 0; i < 2 * 4 * world::kNumIr; ++i) t.readings.push_back(0.01f * (i % 97));
  return t;
}

/// Expects fn to throw InputError at line `line` naming `key`.
template <class F>
void ExpectError(F fn, int line, const std::string& key) {
  try {
    fn();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.file(), "t.txt") << e.what();
  }
}

TEST(IrObjectTableFile, RoundTrips) {
  const world::IrObjectTable t = Small();
  const std::string text = FormatIrObjectTable(t, "wall", "test");
  const world::IrObjectTable u = ParseIrObjectTable(text, "t.txt");
  EXPECT_EQ(u.num_distances, 2);
  EXPECT_EQ(u.num_angles, 4);
  EXPECT_DOUBLE_EQ(u.first_distance_m, 0.002);
  EXPECT_DOUBLE_EQ(u.distance_step_m, 0.002);
  ASSERT_EQ(u.readings.size(), t.readings.size());
  for (std::size_t i = 0; i < t.readings.size(); ++i)
    EXPECT_NEAR(u.readings[i], t.readings[i], 1e-6);
  EXPECT_EQ(FormatIrObjectTable(u, "wall", "test"), text);  // byte-stable
}

TEST(IrObjectTableFile, ErrorsNameLineAndKey) {
  const std::string text = FormatIrObjectTable(Small(), "wall", "test");
  // Header lines: 1 magic, 2 comment, 3 object, 4 source, 5 first, 6 step, 7 num_distances,
  // 8 num_angles, 9 num_sensors, 10 comment, 11 data, rows from line 12.
  auto replace_line = [&](int line, const std::string& with) {
    std::string s = text;
    std::size_t p = 0;
    for (int i = 1; i < line; ++i) p = s.find('\n', p) + 1;
    const std::size_t e = s.find('\n', p);
    return s.replace(p, e - p, with);
  };
  ExpectError([&] { ParseIrObjectTable(replace_line(7, "num_distances 3"), "t.txt"); }, 19, "data");
  ExpectError([&] { ParseIrObjectTable(replace_line(13, "2 90 0.1 0.2 x 0 0 0 0 0"), "t.txt"); },
              13, "s2");
  ExpectError([&] { ParseIrObjectTable(replace_line(13, "2 90 0.1 0.2 0 0 0 0 0"), "t.txt"); }, 13,
              "data");
  ExpectError([&] { ParseIrObjectTable(replace_line(13, "2 91 0 0 0 0 0 0 0 0"), "t.txt"); }, 13,
              "angle_deg");
  ExpectError([&] { ParseIrObjectTable(replace_line(14, "2 180 0 0 0 0 0 0 0 1.5"), "t.txt"); }, 14,
              "s7");
  ExpectError([&] { ParseIrObjectTable(replace_line(9, "num_sensors 6"), "t.txt"); }, 9,
              "num_sensors");
  ExpectError([&] { ParseIrObjectTable(replace_line(5, "first_distanse_mm 2"), "t.txt"); }, 5,
              "first_distanse_mm");
  ExpectError([&] { ParseIrObjectTable(replace_line(13, "2 90 nan 0 0 0 0 0 0 0"), "t.txt"); }, 13,
              "s0");
  EXPECT_THROW(ParseIrObjectTable("evoball_odometry 1\n", "t.txt"), InputError);
}

TEST(IrTablesFiles, AMissingTableNamesItsConfigKey) {
  config::TablePaths paths;
  paths.ir_ball = "data/no_such_ir_ball.txt";
  try {
    ReadIrTables(paths);
    ADD_FAILURE() << "read a missing table";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "data/no_such_ir_ball.txt");
    EXPECT_EQ(e.key(), "tables.ir_ball");  // was empty: the error named only the file
    EXPECT_NE(e.message().find("cannot read file"), std::string::npos) << e.what();
  }
}

TEST(IrNoiseTableFile, RoundTripsAndRejectsNegativeSd) {
  world::IrNoiseTable n;
  n.sd_by_bucket = {0.002f, 0.02f, 0.03f, 0.004f};
  const std::string text = FormatIrNoiseTable(n, "test");
  const world::IrNoiseTable m = ParseIrNoiseTable(text, "t.txt");
  ASSERT_EQ(m.sd_by_bucket.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(m.sd_by_bucket[i], n.sd_by_bucket[i], 1e-6);
  std::string bad = text;
  bad.replace(bad.find("0.020000"), 8, "-0.02000");
  ExpectError([&] { ParseIrNoiseTable(bad, "t.txt"); }, 8, "sd");
}

TEST(OdometryTableFile, RoundTripsAndChecksOrder) {
  world::OdometryTable t;
  for (int l = 0; l < 8; ++l)
    for (int r = 0; r < 8; ++r) t.entries[l][r] = {l * 1e-3, 1e-4, -r * 1e-3, 2e-4};
  const std::string text = FormatOdometryTable(t, "test");
  const world::OdometryTable u = ParseOdometryTable(text, "t.txt");
  EXPECT_DOUBLE_EQ(u.step_s, 0.2);
  EXPECT_NEAR(u.entries[5][2].left_mean_m, 5e-3, 1e-12);
  EXPECT_NEAR(u.entries[5][2].right_mean_m, -2e-3, 1e-12);
  EXPECT_NEAR(u.entries[5][2].right_sd_m, 2e-4, 1e-12);
  std::string swapped = text;
  swapped.replace(swapped.find("\n0 1 "), 5, "\n1 1 ");  // row 1 claims left level 1
  ExpectError([&] { ParseOdometryTable(swapped, "t.txt"); }, 8, "left");
  std::string neg = text;
  neg.replace(neg.find(" 0.10000 "), 9, " -0.1000 ");
  ExpectError([&] { ParseOdometryTable(neg, "t.txt"); }, 7, "left_sd_mm");
}

// text with its 1-based line `line` replaced.
std::string WithLine(const std::string& text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + replacement + text.substr(end);
}

// Values a table reader once took and the model then crashed on or silently used.
TEST(OdometryTableFile, RefusesPhysicallyImpossibleValues) {
  world::OdometryTable t;
  for (int l = 0; l < 8; ++l)
    for (int r = 0; r < 8; ++r) t.entries[l][r] = {l * 1e-3, 1e-4, -r * 1e-3, 2e-4};
  const std::string text = FormatOdometryTable(t, "test");
  ASSERT_NO_THROW(ParseOdometryTable(WithLine(text, 7, "0 0 200 0.1 -200 0.2"), "t.txt"));
  ExpectError([&] { ParseOdometryTable(WithLine(text, 7, "0 0 1e20 0.1 0 0.2"), "t.txt"); }, 7,
              "left_mean_mm");
  // 201 mm in a 0.2 s step: faster than 1 m/s
  ExpectError([&] { ParseOdometryTable(WithLine(text, 8, "0 1 0 0.1 -201 0.2"), "t.txt"); }, 8,
              "right_mean_mm");
  ExpectError([&] { ParseOdometryTable(WithLine(text, 8, "0 1 0 250 0 0.2"), "t.txt"); }, 8,
              "left_sd_mm");
  for (const char* step : {"0", "-0.2", "11", "nan", "1e300"}) {
    SCOPED_TRACE(step);
    ExpectError(
        [&] { ParseOdometryTable(WithLine(text, 4, std::string("step_s ") + step), "t.txt"); }, 4,
        "step_s");
  }
}

TEST(OdometryTableFile, StepMustBeTheConfigsControlStep) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/odometry_step.txt";
  world::OdometryTable t;
  t.step_s = 0.1;
  WriteFileAtomic(path, FormatOdometryTable(t, "test"));
  EXPECT_DOUBLE_EQ(ReadOdometryTable(path, 0.1).step_s, 0.1);
  try {
    ReadOdometryTable(path, 0.2);
    FAIL() << "a 0.1 s table was accepted for 0.2 s steps";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "step_s");
    EXPECT_NE(e.message().find("0.2 s"), std::string::npos) << e.message();
  }
}

TEST(IrTableFiles, RefusePhysicallyImpossibleHeaders) {
  const std::string text = FormatIrObjectTable(Small(), "wall", "test");
  ExpectError([&] { ParseIrObjectTable(WithLine(text, 5, "first_distance_mm 1e300"), "t.txt"); }, 5,
              "first_distance_mm");
  ExpectError([&] { ParseIrObjectTable(WithLine(text, 6, "distance_step_mm 1e300"), "t.txt"); }, 6,
              "distance_step_mm");
  world::IrNoiseTable n;
  n.sd_by_bucket = {0.002f, 0.02f};
  const std::string noise = FormatIrNoiseTable(n, "test");
  ExpectError([&] { ParseIrNoiseTable(WithLine(noise, 7, "0.0000 0.5000 3.5"), "t.txt"); }, 7,
              "sd");
}

std::string SharedDir() { return std::string(EVOBALL_SOURCE_DIR) + "/../shared/data/khepera-ir"; }

TEST(NolfiImport, AllThreeSharedSamplesImport) {
  if (!std::filesystem::exists(SharedDir()))
    GTEST_SKIP() << "../shared/data/khepera-ir is absent; cannot test the import";
  for (const char* f :
       {"khepera-wall.sample", "khepera-cylinder.sample", "khepera-scylinder.sample"}) {
    const std::string path = SharedDir() + "/" + f;
    const world::IrObjectTable t = ParseNolfiSample(ReadFile(path), path);
    EXPECT_EQ(t.num_distances, 20) << f;
    EXPECT_EQ(t.num_angles, 180) << f;
    EXPECT_DOUBLE_EQ(t.first_distance_m, 0.005) << f;
    EXPECT_DOUBLE_EQ(t.distance_step_m, 0.002) << f;
    // The imported table is a valid project table: format and re-parse.
    const world::IrObjectTable u = ParseIrObjectTable(FormatIrObjectTable(t, "x", f), "x");
    EXPECT_EQ(u.readings.size(), t.readings.size());
  }
  // Orientation convention: at 25 mm from the wall the right sensor (5) reads most with the wall
  // to the right (bearing about -70 degrees), the left sensor (0) with it to the left.
  const std::string wall = SharedDir() + "/khepera-wall.sample";
  const world::IrObjectTable t = ParseNolfiSample(ReadFile(wall), wall);
  const auto right = t.Lookup(0.025, DegToRad(-70.0));
  const auto left = t.Lookup(0.025, DegToRad(70.0));
  EXPECT_GT(right[5], 0.5);
  EXPECT_LT(right[0], 0.05);
  EXPECT_GT(left[0], 0.3);
  EXPECT_LT(left[5], 0.05);
}

TEST(NolfiImport, MalformedFileNamesLine) {
  std::string s = "8 4 2 5 2\nTURN 0\n";
  for (int k = 0; k < 4; ++k) s += "0 0 0 0 0 0 0 0\n";
  s += "TURN 1\n0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 zero\n";
  try {
    ParseNolfiSample(s, "bad.sample");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.sample");
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(std::string(e.what()).find("bad.sample:9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseNolfiSample("8 4 2 5\n", "h"), InputError);
  EXPECT_THROW(ParseNolfiSample("8 4 1 5 2\nTURN 0\n0 0 0 0 0 0 0 0\n", "short"), InputError);
  EXPECT_THROW(ParseNolfiSample("8 1 1 5 2\nTURN 3\n0 0 0 0 0 0 0 0\n", "turn"), InputError);
}

}  // namespace
}  // namespace evoball::io
