// The study file's field lists (config/study_config.h): every shipped study file reads, writes
// back and reads again to the same fields; the checks of one struct and between structs name the
// key and its line.

#include "config/study_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "config/config_reader.h"
#include "core/error.h"
#include "support/error_text.h"

namespace evoball::config {
namespace {

std::vector<std::string> ShippedStudies() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator("configs/studies"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

StudyConfig FromText(const std::string& text) {
  ConfigReader r = ConfigReader::FromString(text, "study.yaml");
  StudyConfig s;
  ReadSection(r, &s);
  return s;
}

std::string ErrorText(const std::string& text) {
  return InputErrorText([&] { FromText(text); });
}

constexpr const char* kHead =
    "config: configs/ball_homing.yaml\ncontrollers: [a.sexpr]\nconditions:\n  sim: {backend: "
    "lut}\n";

TEST(StudyConfigTest, EveryShippedStudyWritesBackToTheSameFields) {
  const std::vector<std::string> files = ShippedStudies();
  ASSERT_GE(files.size(), 10u);
  for (const std::string& file : files) {
    const StudyFile read = ReadStudyFile(file);
    const std::string text = StudyConfigYaml(read.study);
    const StudyConfig back = FromText(text);
    EXPECT_EQ(StudyConfigYaml(back), text) << file;
    EXPECT_EQ(back.conditions.size(), read.study.conditions.size()) << file;
    for (std::size_t c = 0; c < back.conditions.size(); ++c) {
      EXPECT_EQ(back.conditions[c].first, read.study.conditions[c].first) << file;
      EXPECT_EQ(back.conditions[c].second.set, read.study.conditions[c].second.set) << file;
    }
    ASSERT_EQ(back.factors.size(), read.study.factors.size()) << file;
    for (std::size_t f = 0; f < back.factors.size(); ++f)
      EXPECT_EQ(back.factors[f].Levels(), read.study.factors[f].Levels()) << file;
    ASSERT_EQ(back.evolve.size(), read.study.evolve.size()) << file;
    for (std::size_t e = 0; e < back.evolve.size(); ++e) {
      EXPECT_EQ(back.evolve[e].RunSeeds(), read.study.evolve[e].RunSeeds()) << file;
      EXPECT_EQ(back.evolve[e].set, read.study.evolve[e].set) << file;
    }
  }
}

TEST(StudyConfigTest, FieldsDefaultsAndExpansions) {
  const StudyConfig s = FromText(
      std::string(kHead) +
      "  real: {backend: bullet, set: {lut.ir_noise: false, bullet.x: 0.002}}\n"
      "evolve:\n  - {config: configs/ball_homing.yaml, seed_range: [3, 5]}\n"
      "  - {name: b, config: x.yaml, seeds: [9, 2], set: {gp.generations: 20}}\n"
      "factors:\n  - {key: a.x, from: 0, to: 1, steps: 3}\n  - {key: a.y, values: [p, q]}\n"
      "trials: {repeats: 2}\n");
  ASSERT_EQ(s.conditions.size(), 2u);
  EXPECT_EQ(s.conditions[1].first, "real");
  EXPECT_EQ(s.conditions[1].second.backend, "bullet");
  EXPECT_EQ(s.conditions[1].second.set,
            (NamedList<std::string>{{"lut.ir_noise", "false"}, {"bullet.x", "0.002"}}));
  ASSERT_EQ(s.evolve.size(), 2u);
  EXPECT_EQ(s.evolve[0].name, "ball_homing") << "the config's stem";
  EXPECT_EQ(s.evolve[0].RunSeeds(), (std::vector<std::uint64_t>{3, 4, 5}));
  EXPECT_EQ(s.evolve[1].RunSeeds(), (std::vector<std::uint64_t>{9, 2})) << "file order";
  EXPECT_EQ(s.factors[0].Levels(), (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_EQ(s.factors[1].Levels(), (std::vector<std::string>{"p", "q"}));
  EXPECT_EQ(s.trials.repeats, 2);
  EXPECT_EQ(s.trials.seed, 1u);
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"fitness", "success"}));
  EXPECT_EQ(s.bootstrap, 2000);
}

TEST(StudyConfigTest, BadFieldsAndCrossChecksNameTheKeyAndLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"bootstrap: 10\n",
       "study.yaml:5: key 'bootstrap': must be >= 100, got 10 (bootstrap replicates)"},
      {"trials: {repeats: -1}\n",
       "study.yaml:5: key 'trials.repeats': must be >= 0, got -1 (0: the config's own)"},
      {"design: zigzag\n", "study.yaml:5: key 'design': must be crossed or one_at_a_time"},
      {"evolve:\n  - {config: a/x.yaml, seeds: [1]}\n  - {config: b/x.yaml, seeds: [2]}\n",
       "study.yaml:7: key 'evolve[1].name': a second evolve block named 'x'"},
      {"factors:\n  - {key: a.x, values: [1]}\n  - {key: a.x, values: [2]}\n",
       "study.yaml:7: key 'factors[1].key': a second factor over 'a.x'"},
      {"factors:\n  - {key: a.x, values: [1], conditions: [real]}\n",
       "study.yaml:6: key 'factors[0].conditions': no condition named 'real'"},
      {"factors:\n  - {key: a.x, from: 0, to: 0, steps: 2}\n",
       "study.yaml:6: key 'factors[0].values': values must be distinct"},
      {"factors:\n  - {key: a.x, from: 0, steps: 2}\n", "key 'factors[0].to': is required"},
      {"  'a,b': {backend: lut}\n",
       "study.yaml:5: key 'conditions.a,b': 'a,b' must not contain commas"},
  };
  for (const auto& [tail, expect] : cases)
    EXPECT_NE(ErrorText(kHead + tail).find(expect), std::string::npos)
        << tail << ErrorText(kHead + tail);
  EXPECT_NE(ErrorText("config: c.yaml\nconditions:\n  sim: {backend: lut}\n")
                .find("study.yaml:1: key 'controllers': a study needs controllers:"),
            std::string::npos);
  EXPECT_NE(ErrorText("config: c.yaml\ncontrollers: [a]\nconditions: {}\n")
                .find("study.yaml:3: key 'conditions': needs at least one condition"),
            std::string::npos);
  EXPECT_NE(ErrorText("config: c.yaml\ncontrollers: [a]\n").find("key 'conditions': is required"),
            std::string::npos);
}

}  // namespace
}  // namespace evoball::config
