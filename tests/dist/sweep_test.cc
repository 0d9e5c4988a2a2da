#include "dist/sweep.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.h"
#include "support/test_dir.h"

namespace evoball::dist {
namespace {

// The InputError message of reading yaml as a sweep file, or "accepted".
std::string ErrorOf(const io::TestDir& dir, const std::string& yaml) {
  const std::string path = dir / "sweep.yaml";
  std::ofstream(path) << yaml;
  try {
    ReadSweepPlan(path);
  } catch (const InputError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "accepted";
}

TEST(SweepFile, ReadsEveryKeyIntoJobs) {
  io::TestDir dir;
  const std::string path = dir / "sweep.yaml";
  std::ofstream(path) << "out: sweeps/s\nconfigs: [configs/ball_homing.yaml]\nseeds: [3, 5]\n"
                         "backends: [lut, bullet]\nsets: [gp.generations=2]\nthreads: 2\n";
  const SweepPlan plan = ReadSweepPlan(path);
  EXPECT_EQ(plan.out, "sweeps/s");
  EXPECT_EQ(plan.threads, 2);
  ASSERT_EQ(plan.sets.size(), 1u);
  EXPECT_EQ(plan.sets[0], "gp.generations=2");
  ASSERT_EQ(plan.jobs.size(), 4u);
  EXPECT_EQ(plan.jobs[0].folder, "sweeps/s/ball_homing-lut/s3");
  EXPECT_EQ(plan.jobs[3].backend, "bullet");
  EXPECT_EQ(plan.jobs[3].seed, 5u);
}

TEST(SweepFile, BadKeysNameTheirLine) {
  io::TestDir dir;
  EXPECT_EQ(ErrorOf(dir, "configs: [configs/ball_homing.yaml]\nseeds: [1]\n"),
            ":1: key 'out': is required");
  EXPECT_EQ(ErrorOf(dir, "out: s\nconfigs: [configs/ball_homing.yaml]\nseeds: [1]\nthreads: 0\n"),
            ":4: key 'threads': must be between 1 and 256");
  EXPECT_EQ(ErrorOf(dir, "out: s\nconfigs: [configs/ball_homing.yaml]\nseed: [1]\n"),
            ":3: key 'seed': unknown key (expected one of: backends, configs, out, seed_range, "
            "seeds, sets, threads)")
      << "(the known keys are the field list's)";
}

TEST(SweepFile, ASeedRangeIsBoundedAndNeverOverflows) {
  io::TestDir dir;
  const std::string head = "out: s\nconfigs: [configs/ball_homing.yaml]\n";
  EXPECT_EQ(ErrorOf(dir, head + "seed_range: [0, 2147483647]\n"),
            ":3: key 'seed_range': 2147483648 seeds: a sweep has at most 100000 runs");
  // the last int: the loop must stop without overflowing
  const std::string path = dir / "sweep.yaml";
  std::ofstream(path) << head + "seed_range: [2147483646, 2147483647]\n";
  const SweepPlan plan = ReadSweepPlan(path);
  ASSERT_EQ(plan.jobs.size(), 2u);
  EXPECT_EQ(plan.jobs[1].seed, 2147483647u);
  EXPECT_NE(ErrorOf(dir, head + "seed_range: [0, 99999]\nbackends: [lut, bullet]\n")
                .find("1 configs x 2 backends x 100000 seeds = 200000 runs: a sweep has at most "
                      "100000"),
            std::string::npos);
}

}  // namespace
}  // namespace evoball::dist
