// Load-time validation of config files: duplicate keys, non-finite numbers, size bounds, the
// place named for an override, and files that must not be read whole.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "config/config_reader.h"
#include "config/gp_config.h"
#include "config/task_config.h"
#include "config/world_config.h"
#include "core/error.h"
#include "support/error_text.h"
#include "support/test_dir.h"

namespace evoball::config {
namespace {

TEST(ConfigValidationTest, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(InputErrorText([] { ConfigReader::FromString("seed: 1\nseed: 2\n", "t.yaml"); }),
            "t.yaml:2: key 'seed': duplicate key (first given at line 1)");
  EXPECT_EQ(InputErrorText([] {
              ConfigReader::FromString("gp:\n  population: 30\n  elitism: 1\n  population: 40\n",
                                       "t.yaml");
            }),
            "t.yaml:4: key 'gp.population': duplicate key (first given at line 2)");
  EXPECT_EQ(InputErrorText([] {
              ConfigReader::FromString("trials:\n  starts:\n    - {x_m: 1, x_m: 2}\n", "t.yaml");
            }),
            "t.yaml:3: key 'trials.starts[0].x_m': duplicate key (first given at line 3)");
  auto r = ConfigReader::FromString("gp: {}\n", "t.yaml");
  EXPECT_EQ(InputErrorText([&] { r.ApplyOverride("gp={a: 1, a: 2}"); }),
            "--set gp={a: 1, a: 2}: key 'gp.a': duplicate key");
}

TEST(ConfigValidationTest, NumbersMustBeFinite) {
  for (const std::string v : {".nan", ".inf", "-.inf", ".NaN"}) {
    auto r = ConfigReader::FromString("x: 1\nd: " + v + "\nl: [0, " + v + "]\n", "t.yaml");
    double d = 0;
    std::vector<double> l;
    EXPECT_EQ(InputErrorText([&] { r.Read("d", &d); }),
              "t.yaml:2: key 'd': expected a finite number, got '" + v + "'");
    EXPECT_NE(InputErrorText([&] { r.Read("l", &l); })
                  .find("t.yaml:3: key 'l': item 1: expected a "
                        "finite number"),
              std::string::npos);
  }
}

TEST(ConfigValidationTest, NanStartHeadingIsRejectedWithItsKey) {
  auto root = ConfigReader::FromString(
      "trials:\n  starts:\n    - {x_m: 0.12, y_m: 0.12, heading_deg: .nan}\n", "h.yaml");
  auto trials = root.Child("trials");
  int steps = 200;
  EXPECT_EQ(InputErrorText([&] { ReadTrialSpec(trials, world::WorldParams{}, &steps); }),
            "h.yaml:3: key 'trials.starts[0].heading_deg': expected a finite number, got '.nan'");
}

std::string GpError(const std::string& yaml) {
  auto root = ConfigReader::FromString(yaml, "t.yaml");
  auto gp = root.Child("gp");
  return InputErrorText([&] { ReadGpParams(gp); });
}

TEST(ConfigValidationTest, SizesAreBoundedAndTheBoundIsNamed) {
  EXPECT_EQ(GpError("gp:\n  population: 2147483647\n"),
            "t.yaml:2: key 'gp.population': must be <= 1000000, got 2147483647 (individuals per "
            "island)");
  EXPECT_EQ(GpError("gp:\n  islands:\n    count: 2147483647\n"),
            "t.yaml:3: key 'gp.islands.count': must be <= 4096, got 2147483647");
  EXPECT_EQ(GpError("gp:\n  population: 1000\n  islands:\n    count: 1001\n"),
            "t.yaml:4: key 'gp.islands.count': count * population must be <= 1000000 "
            "individuals in all, got 1001 * 1000");
  EXPECT_EQ(GpError("gp:\n  generations: 2000000000\n"),
            "t.yaml:2: key 'gp.generations': must be <= 10000000, got 2000000000");
  EXPECT_EQ(GpError("gp:\n  population: 30\n  cellular:\n    enabled: true\n    width: 100000\n"
                    "    height: 100000\n"),
            "t.yaml:5: key 'gp.cellular.width': width * height must be <= population 30, got "
            "100000 * 100000");
  EXPECT_EQ(GpError("gp:\n  population: 1000000\n"), "no error");
}

TEST(ConfigValidationTest, SetValueErrorNamesTheFlag) {
  auto root = ConfigReader::FromString("gp:\n  population: 30\n", "c.yaml");
  root.ApplyOverride("gp.population=many");
  auto gp = root.Child("gp");
  EXPECT_EQ(InputErrorText([&] { ReadGpParams(gp); }),
            "--set gp.population=many: key 'gp.population': expected an integer, got 'many'");
  auto wide = ConfigReader::FromString("gp:\n  population: 30\n", "c.yaml");
  wide.ApplyOverride("gp.population=2147483648");
  auto gp_wide = wide.Child("gp");
  EXPECT_EQ(InputErrorText([&] { ReadGpParams(gp_wide); }),
            "--set gp.population=2147483648: key 'gp.population': expected an integer, got "
            "'2147483648' (outside [-2147483648, 2147483647])");
  auto range = ConfigReader::FromString("gp:\n  population: 30\n", "c.yaml");
  range.ApplyOverride("gp={population: 1}");
  auto gp2 = range.Child("gp");
  EXPECT_EQ(InputErrorText([&] { ReadGpParams(gp2); }),
            "--set gp={population: 1}: key 'gp.population': must be at least 2");
  auto typo = ConfigReader::FromString("gp:\n  population: 30\n", "c.yaml");
  typo.ApplyOverride("gp.populaton=3");
  auto gp3 = typo.Child("gp");
  EXPECT_EQ(InputErrorText([&] { ReadGpParams(gp3); })
                .rfind("--set gp.populaton=3: key "
                       "'gp.populaton': unknown key",
                       0),
            0u);
  // a key the flag did not touch still names the file's line
  auto other = ConfigReader::FromString("gp:\n  population: 1\n", "c.yaml");
  other.ApplyOverride("gp.generations=3");
  auto gp4 = other.Child("gp");
  EXPECT_EQ(InputErrorText([&] { ReadGpParams(gp4); }),
            "c.yaml:2: key 'gp.population': must be at least 2");
}

TEST(ConfigValidationTest, FileThatIsNotRegularOrTooLargeIsRefusedUnread) {
  EXPECT_EQ(InputErrorText([] { ConfigReader::FromFile("/dev/zero"); }),
            "/dev/zero: not a regular file");
  io::TestDir dir;
  EXPECT_EQ(InputErrorText([&] { ConfigReader::FromFile(dir.path()); }),
            dir.path() + ": not a regular file");
  const std::string big = dir / "big.yaml";
  {
    std::ofstream out(big);
    out << "a: 1\n";
  }
  std::filesystem::resize_file(big, kMaxConfigBytes + 1);
  EXPECT_EQ(InputErrorText([&] { ConfigReader::FromFile(big); }),
            big + ": file is 16777217 bytes, larger than the 16 MiB limit for a config");
  std::filesystem::resize_file(big, 5);
  EXPECT_EQ(InputErrorText([&] { ConfigReader::FromFile(big); }), "no error");
}

}  // namespace
}  // namespace evoball::config
