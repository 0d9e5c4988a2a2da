#include "io/study_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

constexpr const char* kHead =
    "config: configs/ball_homing.yaml\n"
    "controllers: [docs/results/transfer-homing-live/controllers/homing-s*.sexpr]\n"
    "conditions:\n  sim: {backend: lut}\n  real: {backend: bullet, set: {lut.ir_noise: false}}\n";

class StudyFileTest : public ::testing::Test {
 protected:
  StudyPlan Read(const std::string& tail) {
    const std::string path = dir_ / "study.yaml";
    std::ofstream(path) << kHead << tail;
    return ReadStudyPlan(path);
  }
  TestDir dir_;
};

TEST_F(StudyFileTest, GlobsAndConditionsExpand) {
  const StudyPlan p = Read("");
  EXPECT_EQ(p.controllers.size(), 8u);
  EXPECT_EQ(p.controllers[0], "docs/results/transfer-homing-live/controllers/homing-s1.sexpr");
  ASSERT_EQ(p.conditions.size(), 2u);
  EXPECT_EQ(p.conditions[1].name, "real");
  EXPECT_EQ(p.conditions[1].sets, std::vector<std::string>{"lut.ir_noise=false"});
  EXPECT_EQ(p.cells.size(), 16u);
  EXPECT_EQ(p.metrics, (std::vector<std::string>{"fitness", "success"}));
}

TEST_F(StudyFileTest, CrossedFactorsMultiplyLevelsOfTheConditionsTheyApplyTo) {
  const StudyPlan p = Read(
      "factors:\n  - {key: a.x, from: 0, to: 1, steps: 3}\n"
      "  - {key: a.y, values: [p, q], conditions: [real]}\n");
  ASSERT_EQ(p.factors[0].values, (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_EQ(p.levels[0].size(), 3u);
  EXPECT_EQ(p.levels[1].size(), 6u);
  EXPECT_EQ(p.levels[0][1].values, (std::vector<std::string>{"0.5", ""}));
  EXPECT_EQ(p.levels[1][5].values, (std::vector<std::string>{"1", "q"}));
  EXPECT_EQ(p.cells.size(), 8u * 9u);
  const std::vector<std::string> sets = p.CellSets({0, 1, 5});
  EXPECT_EQ(sets, (std::vector<std::string>{"lut.ir_noise=false", "a.x=1", "a.y=q"}));
}

TEST_F(StudyFileTest, OneAtATimeVariesOneFactorPerLevel) {
  const StudyPlan p = Read(
      "design: one_at_a_time\nfactors:\n  - {key: a.x, values: [1, 2]}\n"
      "  - {key: a.y, values: [p, q, r]}\n");
  ASSERT_EQ(p.levels[0].size(), 5u);
  EXPECT_EQ(p.levels[0][1].values, (std::vector<std::string>{"2", ""}));
  EXPECT_EQ(p.levels[0][2].values, (std::vector<std::string>{"", "p"}));
}

TEST_F(StudyFileTest, CellFilesRoundTripExactly) {
  const StudyPlan p = Read("metrics: [fitness, steps_to_ball]\n");
  std::vector<StudyTrial> trials{{0, 0, 0, 123456789012345ull, {171.25, 0.1 + 0.2}},
                                 {1, 0, 1, 42, {0, std::nan("")}}};
  const std::string text = StudyTrialsHeader(p) + FormatStudyTrialRows(p, 3, trials);
  const std::vector<StudyTrial> back = ParseStudyCellFile(p, 3, text, "x.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].seed, 123456789012345ull);
  EXPECT_EQ(back[0].values[1], 0.1 + 0.2) << "shortest round-trip text";
  EXPECT_TRUE(std::isnan(back[1].values[1]));
  EXPECT_EQ(StudyTrialsHeader(p) + FormatStudyTrialRows(p, 3, back), text);
  EXPECT_THROW(ParseStudyCellFile(p, 4, text, "x.csv"), InputError) << "another cell's rows";
  EXPECT_THROW(ParseStudyCellFile(p, 3, text.substr(0, text.size() - 3), "x.csv"), InputError)
      << "a truncated file";
}

TEST_F(StudyFileTest, BadFilesNameFileLineAndKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"design: zigzag\n", ":6: key 'design'"},
      {"factors:\n  - {key: a.x, values: [1], from: 0}\n", "factors"},
      {"factors:\n  - {key: a.x, values: [1, 1]}\n", "values"},
      {"factors:\n  - {key: a.x, from: 0, to: 1, steps: 1}\n", "steps"},
      {"trials: {repeats: 2, repeats: 3}\n", "trials.repeats"},
      {"bootstrap: 10\n", "bootstrap"},
  };
  for (const auto& [tail, expect] : cases) {
    try {
      Read(tail);
      ADD_FAILURE() << tail << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << tail << e.what();
    }
  }
}

TEST_F(StudyFileTest, SizesAreBoundedBeforeAnythingIsExpanded) {
  // each of these ran for minutes and into gigabytes (seed_range and steps were expanded one by
  // one, and the last int overflowed the loop) before the bounds
  const std::pair<const char*, const char*> cases[] = {
      {"evolve:\n  - {config: configs/ball_homing.yaml, seed_range: [0, 2147483647]}\n",
       ":7: key 'evolve[0].seed_range': 2147483648 seeds: an evolve block has at most 100000"},
      {"factors:\n  - {key: lut.wheel_left_gain, from: 0.5, to: 1.5, steps: 2147483647}\n",
       ":7: key 'factors[0].steps': must be in [2, 10000], got 2147483647"},
      {"factors:\n  - {key: lut.wheel_left_gain, from: 0.5, to: 1.5, steps: 10000}\n"
       "  - {key: lut.wheel_right_gain, from: 0.5, to: 1.5, steps: 10000}\n",
       "key 'factors': 1600000000 cells (controllers x conditions x levels): a study has at most "
       "1000000"},
  };
  for (const auto& [tail, expect] : cases) {
    try {
      Read(tail);
      ADD_FAILURE() << tail << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << tail << e.what();
    }
  }
  const StudyPlan last = Read(
      "evolve:\n  - {config: configs/ball_homing.yaml, seed_range: [2147483646, 2147483647]}\n");
  EXPECT_EQ(last.evolve[0].seeds, (std::vector<std::uint64_t>{2147483646u, 2147483647u}));
}

TEST(StudyFileExpandTest, EveryShippedStudyExpandsTheSameFromItsWrittenFields) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator("configs/studies"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 10u);
  for (const std::string& file : files) {
    const StudyPlan plan = ReadStudyPlan(file);
    config::StudyFile read = config::ReadStudyFile(file);
    config::StudyFile again{
        {}, config::ConfigReader::FromString(config::StudyConfigYaml(read.study), file)};
    config::ReadSection(again.root, &again.study);
    const StudyPlan back = ExpandStudyPlan(again);
    EXPECT_EQ(StudyFingerprint(back), StudyFingerprint(plan)) << file;
    EXPECT_EQ(back.file, file);
    EXPECT_EQ(back.evolved_begin, plan.evolved_begin) << file;
    ASSERT_EQ(back.cells.size(), plan.cells.size()) << file;
    EXPECT_FALSE(plan.cells.empty()) << file;
    for (std::size_t c = 0; c < plan.cells.size(); ++c)
      ASSERT_EQ(back.CellSets(back.cells[c]), plan.CellSets(plan.cells[c]))
          << file << " cell " << c;
    EXPECT_EQ(StudyTrialsHeader(back), StudyTrialsHeader(plan)) << file;
  }
}

TEST_F(StudyFileTest, MissingFilesAndGlobsNameTheirKeyAfterReading) {
  const auto error = [](const std::string& path) {
    try {
      ReadStudyPlan(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string evolve = dir_ / "evolve.yaml";
  std::ofstream(evolve) << kHead
                        << "evolve:\n  - {config: configs/ball_homing.yaml, seeds: [1]}\n"
                           "  - {name: b, config: configs/nope.yaml, seeds: [1]}\n";
  EXPECT_NE(error(evolve).find(":8: key 'evolve[1].config': 'configs/nope.yaml' does not exist"),
            std::string::npos)
      << error(evolve);
  const std::string glob = dir_ / "glob.yaml";
  std::ofstream(glob) << "config: configs/ball_homing.yaml\ncontrollers: [docs/nothing*.sexpr]\n"
                         "conditions:\n  sim: {backend: lut}\n";
  EXPECT_NE(error(glob).find(":2: key 'controllers': 'docs/nothing*.sexpr' matches no file"),
            std::string::npos)
      << error(glob);
}

}  // namespace
}  // namespace evoball::io
