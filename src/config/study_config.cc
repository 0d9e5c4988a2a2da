#include "config/study_config.h"

#include <fmt/format.h>

namespace evoball::config {

const std::vector<std::string>& StudyMetricNames() {
  static const std::vector<std::string> names{"fitness",
                                              "success",
                                              "steps",
                                              "steps_to_ball",
                                              "ball_revolutions",
                                              "spins",
                                              "spins_per_revolution",
                                              "steps_per_revolution",
                                              "ball_path_m",
                                              "straightness",
                                              "ball_speed_mps",
                                              "scored",
                                              "steps_to_score",
                                              "turn_rate_dps",
                                              "goal_miss_turning"};
  return names;
}

std::string StudyCsvProblem(const std::string& s) {
  if (s.find_first_of(",\n\"") == std::string::npos) return "";
  return "'" + s + "' must not contain commas, quotes or newlines (it becomes a CSV field)";
}

std::vector<std::uint64_t> StudyEvolveConfig::RunSeeds() const {
  std::vector<std::uint64_t> out;
  for (int s : seeds) out.push_back(static_cast<std::uint64_t>(s));
  if (seed_range.size() == 2)
    for (std::int64_t s = seed_range[0]; s <= seed_range[1]; ++s)
      out.push_back(static_cast<std::uint64_t>(s));
  return out;
}

std::vector<std::string> StudyFactorConfig::Levels() const {
  if (values) return *values;
  std::vector<std::string> out;
  const double a = from.value_or(0.0), b = to.value_or(0.0);
  const int n = steps.value_or(0);
  for (int i = 0; i < n; ++i) out.push_back(fmt::format("{}", a + (b - a) * i / (n - 1)));
  return out;
}

StudyFile ReadStudyFile(const std::string& path) {
  StudyFile file{StudyConfig{}, ConfigReader::FromFile(path)};
  ReadSection(file.root, &file.study);
  return file;
}

std::string StudyConfigYaml(const StudyConfig& study) {
  StudyConfig copy = study;
  WriteArchive a;
  Serialize(&a, &copy);
  return a.text();
}

}  // namespace evoball::config
