#include "config/run_config.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/files.h"
#include "support/test_dir.h"

namespace evoball::config {
namespace {

TEST(RunConfigTest, DefaultsAndValues) {
  auto empty = ConfigReader::FromString("", "t.yaml");
  const RunConfig d = ReadRunConfig(empty);
  EXPECT_EQ(d.seed, 1u);
  EXPECT_EQ(d.checkpoint_every, 1);
  EXPECT_TRUE(d.stop_at_max_fitness);
  EXPECT_EQ(d.stop_at_fitness, 0.0);
  auto r = ConfigReader::FromString(
      "seed: 42\ncheckpoint_every: 5\nstop_at_max_fitness: false\nstop_at_fitness: 100\n",
      "t.yaml");
  const RunConfig c = ReadRunConfig(r);
  r.Finish();
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.checkpoint_every, 5);
  EXPECT_FALSE(c.stop_at_max_fitness);
  EXPECT_EQ(c.stop_at_fitness, 100.0);
}

TEST(RunConfigTest, BadValuesNameFileLineAndKey) {
  auto zero = ConfigReader::FromString("task: x\ncheckpoint_every: 0\n", "t.yaml");
  try {
    ReadRunConfig(zero);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "checkpoint_every");
  }
  auto negative = ConfigReader::FromString("seed: -3\n", "t.yaml");
  EXPECT_THROW(ReadRunConfig(negative), InputError);
  auto text = ConfigReader::FromString("stop_at_max_fitness: maybe\n", "t.yaml");
  EXPECT_THROW(ReadRunConfig(text), InputError);
  auto below = ConfigReader::FromString("stop_at_fitness: -1\n", "t.yaml");
  EXPECT_THROW(ReadRunConfig(below), InputError);
}

TEST(RunConfigTest, ResolutionAppliesSetsThenSeedAndAlwaysRecordsASeed) {
  io::TestDir dir;
  io::WriteFileAtomic(dir / "c.yaml", "task: demo\ngp:\n  population: 30\n");
  auto plain = LoadResolvedConfig(dir / "c.yaml", {}, std::nullopt);
  EXPECT_TRUE(plain.Has("seed"));
  EXPECT_EQ(ReadRunConfig(plain).seed, 1u);
  auto flagged =
      LoadResolvedConfig(dir / "c.yaml", {"seed=5", "gp.population=8"}, std::uint64_t{9});
  EXPECT_EQ(ReadRunConfig(flagged).seed, 9u) << "--seed wins over --set seed=";
  int population = 0;
  flagged.Child("gp").Read("population", &population);
  EXPECT_EQ(population, 8);
  // the resolved text re-resolves to itself: a resume with no flags changes nothing.
  const std::string saved = flagged.Dump();
  EXPECT_EQ(ResolveOver(saved, "run/config.yaml", {}, std::nullopt),
            ConfigReader::FromString(saved, "x").Dump());
  EXPECT_NO_THROW(RequireSameConfig(
      saved, "run/config.yaml",
      ResolveOver(saved, "run/config.yaml", {"gp.population=8"}, std::uint64_t{9}), "flags"));
}

TEST(RunConfigTest, AnotherConfigNamesTheFirstDifferentKey) {
  const std::string saved =
      ConfigReader::FromString("task: demo\ngp:\n  population: 30\n  generations: 5\nseed: 1\n",
                               "x")
          .Dump();
  try {
    RequireSameConfig(saved, "run/config.yaml",
                      ResolveOver(saved, "run/config.yaml", {"gp.generations=6"}, std::nullopt),
                      "the --set/--seed flags");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run/config.yaml");
    EXPECT_EQ(e.key(), "gp.generations");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("another config"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RequireSameConfig(saved, "run/config.yaml", "task: other\n", "other.yaml"),
               InputError);
}

}  // namespace
}  // namespace evoball::config
