#include "io/sensor_file.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <filesystem>
#include <string_view>

#include "config/archive.h"
#include "config/config_reader.h"
#include "config/gp_config.h"
#include "config/project_path.h"
#include "config/sensor_file_config.h"
#include "core/error.h"
#include "core/hash.h"
#include "gp/sexpr.h"
#include "io/files.h"

namespace evoball::io {

using config::ConfigReader;
namespace {

constexpr int kSensorFormatVersion = 1;

// Reads a `language:` mapping through its field list (config/sensor_file_config.h).
void ReadLanguage(ConfigReader& l, gp::ClassifierOptions* o) {
  config::SensorLanguage language{o};
  config::ReadSection(l, &language);
}

vision::SensorKind ReadKind(ConfigReader& r, const std::string& key) {
  std::string name;
  r.ReadRequired(key, &name);
  vision::SensorKind kind{};
  r.Require(vision::ParseSensorKind(name, &kind), key,
            fmt::format("'{}' is not ball_detector, goal_detector or ball_position", name));
  return kind;
}

}  // namespace

vision::TrainConfig ReadTrainConfig(ConfigReader& root) {
  vision::TrainConfig c;
  c.kind = ReadKind(root, "sensor");
  c.name = std::string(vision::SensorKindName(c.kind));
  root.Read("name", &c.name);
  root.Require(!c.name.empty() && c.name.find('/') == std::string::npos, "name",
               "must be a non-empty file name");
  root.Read("seed", &c.seed);
  if (c.kind == vision::SensorKind::kGoalDetector) {
    c.train_split = "goal_train";
    c.validation_split = "goal_validation";
  }
  root.Read("train_split", &c.train_split);
  root.Read("validation_split", &c.validation_split);
  root.Read("patience", &c.patience);
  root.Require(c.patience >= 0, "patience", "must not be negative");
  root.Read("anomalous_share", &c.anomalous_share);
  root.Require(c.anomalous_share > 0.0 && c.anomalous_share <= 1.0, "anomalous_share",
               "must be in (0, 1]");
  root.Read("remove_anomalous", &c.remove_anomalous);
  root.Read("baselines", &c.baselines);
  root.Read("report_splits", &c.report_splits);
  root.Read("position_ball_only", &c.position_ball_only);
  root.Read("position_bins", &c.position_bins);
  root.Require(c.position_bins >= 2 && c.position_bins <= 64, "position_bins",
               "must be in [2, 64]");
  root.ReadPositive("intensity_scale", &c.intensity_scale);
  {
    ConfigReader l = root.Child("language");
    ReadLanguage(l, &c.language);
  }
  c.language.intensity_max = 255.0 * c.intensity_scale;
  gp::GpParams defaults;
  defaults.population = 1000;
  defaults.generations = 50;
  defaults.loop = gp::Loop::kSteadyState;
  defaults.tournament = 4;
  defaults.max_depth_new = 6;
  defaults.max_depth_crossover = c.kind == vision::SensorKind::kGoalDetector ? 14 : 8;
  defaults.crossover_any = 0.2;
  defaults.crossover_function = 0.15;
  defaults.copy = 0.15;
  defaults.mutation = 0.5;
  {
    ConfigReader g = root.Child("gp");
    c.gp = ReadGpParams(g, defaults);
  }
  root.Finish();
  return c;
}

vision::TrainConfig LoadTrainConfig(const std::string& path,
                                    const std::vector<std::string>& overrides) {
  ConfigReader root = ConfigReader::FromFile(path);
  for (const auto& o : overrides) root.ApplyOverride(o);
  return ReadTrainConfig(root);
}

std::string FormatSensor(const vision::Sensor& s) {
  std::string t;
  auto out = std::back_inserter(t);
  fmt::format_to(out, "# evoball trained virtual sensor (format: docs/vision.md)\n");
  fmt::format_to(out, "format: evoball-sensor\nversion: {}\nname: {}\nsensor: {}\n",
                 kSensorFormatVersion, s.name, vision::SensorKindName(s.kind));
  fmt::format_to(out, "intensity_scale: {}\n", s.intensity_scale);
  // the sections through their field lists (config/sensor_file_config.h); the header lines and
  // the tree above and below are the file format's own (an unquoted name, the kind's message).
  config::WriteArchive sections;
  gp::ClassifierOptions language = s.language;
  config::SensorLanguage language_fields{&language};
  sections.FlowSection("language", &language_fields);
  std::vector<double> edges = s.position_edges, values = s.position_values;
  config::SensorPosition position{&edges, &values};
  if (!vision::IsDetector(s.kind)) sections.FlowSection("position", &position);
  vision::SensorProvenance provenance = s.provenance;
  sections.Section("provenance", &provenance);
  t += sections.text();
  fmt::format_to(out, "tree: {}\n", config::YamlQuoted(gp::ToSexpr(s.tree, *s.primitives)));
  return t;
}

vision::Sensor ParseSensor(const std::string& text, const std::string& name, int expected_pixels) {
  ConfigReader root = ConfigReader::FromString(text, name);
  std::string format;
  if (!root.Has("format") && root.Has("classes"))
    root.Fail("classes",
              "this is a characterisation table (docs/formats.md), not a trained sensor file: "
              "give the sensor file it was made from (e.g. data/sensors/trained/<sensor>.yaml)");
  root.ReadRequired("format", &format);
  root.Require(format == "evoball-sensor", "format", "not an evoball sensor file");
  int version = 0;
  root.ReadRequired("version", &version);
  root.Require(
      version == kSensorFormatVersion, "version",
      fmt::format("version {} is not supported (expected {})", version, kSensorFormatVersion));
  vision::Sensor s;
  root.ReadRequired("name", &s.name);
  s.kind = ReadKind(root, "sensor");
  root.ReadPositive("intensity_scale", &s.intensity_scale);
  {
    ConfigReader l = root.Child("language", true);
    ReadLanguage(l, &s.language);
  }
  s.language.intensity_max = 255.0 * s.intensity_scale;
  if (expected_pixels > 0 && s.language.pixels != expected_pixels)
    throw InputError(name, 0, "language.pixels",
                     fmt::format("the sensor is for {}-pixel images, but {} pixels are used here",
                                 s.language.pixels, expected_pixels));
  if (!vision::IsDetector(s.kind)) {
    ConfigReader p = root.Child("position", true);
    config::SensorPosition position{&s.position_edges, &s.position_values};
    config::ReadSection(p, &position);
  }
  {
    ConfigReader p = root.Child("provenance");
    config::ReadSection(p, &s.provenance);
  }
  std::string tree;
  root.ReadRequired("tree", &tree);
  root.Finish();
  s.primitives = gp::MakeClassifierLanguage(s.language);
  gp::Individual ind = gp::ParseSexpr("(ROOT " + tree + ")", *s.primitives, name + ": tree");
  s.tree = ind.trees[0];
  return s;
}

void WriteSensor(const std::string& path, const vision::Sensor& sensor) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) EnsureDirectory(p.parent_path().string());
  WriteFileAtomic(path, FormatSensor(sensor));
}

std::string ResolveSensorPath(const std::string& name_or_path) {
  // a path follows the one rule of config paths (config/project_path.h); else it is a name.
  const std::string path = config::ResolveProjectPath(name_or_path);
  if (FileExists(path)) return path;
  const std::string rel =
      config::ResolveProjectPath("data/sensors/trained/" + name_or_path + ".yaml");
  if (FileExists(rel)) return rel;
  throw InputError(name_or_path, 0, "",
                   "no such sensor file, and no trained sensor of that name in " + rel);
}

vision::Sensor LoadSensor(const std::string& name_or_path, int expected_pixels) {
  const std::string path = ResolveSensorPath(name_or_path);
  return ParseSensor(ReadFile(path), path, expected_pixels);
}

std::string DatasetHash(const std::string& dataset_dir) {
  const std::string text = ReadFile(dataset_dir + "/checksums.txt");
  Fnv1a h;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + begin, end - begin);
    const std::size_t space = line.rfind(' ');
    const std::string_view file = space == std::string_view::npos ? line : line.substr(space + 1);
    // dataset.json and card.md name the program that wrote them, not the data.
    if (file != "dataset.json" && file != "card.md") {
      h.Add(line);
      h.Add(std::string_view("\n"));
    }
    begin = end + 1;
  }
  return fmt::format("{:016x}", h.value());
}

}  // namespace evoball::io
