#include "io/trajectory_reader.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/files.h"

namespace evoball::io {
namespace {

constexpr std::string_view kCsvFormat = "evoball_trajectory_csv";
constexpr std::string_view kJsonFormat = "evoball_trajectory_json";

// The columns of format version 1, in the order they are written.
const std::vector<std::string>& Columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"trial",     "start",     "repeat",          "step",
                                  "robot_x_m", "robot_y_m", "robot_theta_rad", "ball_x_m",
                                  "ball_y_m"};
    for (int i = 0; i < world::kNumIr; ++i) c.push_back(fmt::format("ir{}", i));
    for (const char* n :
         {"ball_detector", "goal_detector", "ball_position", "left_level", "right_level",
          "robot_wall", "robot_ball", "ball_wall", "ball_in_goal", "primitive", "fitness"})
      c.push_back(n);
    return c;
  }();
  return columns;
}

std::vector<std::string_view> Split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = line.find(sep, start);
    out.push_back(line.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

double Number(std::string_view field, const std::string& name, int line, const std::string& key) {
  const std::string s(field);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError(name, line, key, fmt::format("expected a finite number, got '{}'", s));
  return v;
}

int Integer(std::string_view field, const std::string& name, int line, const std::string& key) {
  const double v = Number(field, name, line, key);
  if (v != std::floor(v) || std::fabs(v) > 1e9)
    throw InputError(name, line, key, fmt::format("expected an integer, got '{}'", field));
  return static_cast<int>(v);
}

int Level(double v, const std::string& name, int line, const std::string& key) {
  if (v != std::floor(v) || v < 0 || v >= world::kNumSpeedLevels)
    throw InputError(
        name, line, key,
        fmt::format("expected a speed level 0..{}, got {}", world::kNumSpeedLevels - 1, v));
  return static_cast<int>(v);
}

// "# task T backend B controller C seed S steps N fitness F" (the controller may hold spaces).
TrajectoryMeta ParseMeta(std::string_view line, const std::string& name) {
  const auto fail = [&](const std::string& what) -> TrajectoryMeta {
    throw InputError(name, 2, "", fmt::format("bad meta line ({}): '{}'", what, line));
  };
  if (line.rfind("# task ", 0) != 0) return fail("expected '# task ...'");
  const std::size_t backend = line.find(" backend ");
  const std::size_t controller = line.find(" controller ");
  const std::size_t seed = line.rfind(" seed ");
  const std::size_t steps = line.rfind(" steps ");
  const std::size_t fitness = line.rfind(" fitness ");
  if (backend == std::string_view::npos || controller == std::string_view::npos ||
      seed == std::string_view::npos || steps == std::string_view::npos ||
      fitness == std::string_view::npos ||
      !(backend < controller && controller < seed && seed < steps && steps < fitness))
    return fail("fields missing or out of order");
  TrajectoryMeta m;
  m.task = std::string(line.substr(7, backend - 7));
  m.backend = std::string(line.substr(backend + 9, controller - backend - 9));
  m.controller = std::string(line.substr(controller + 12, seed - controller - 12));
  const std::string seed_s(line.substr(seed + 6, steps - seed - 6));
  char* end = nullptr;
  m.seed = std::strtoull(seed_s.c_str(), &end, 10);
  if (seed_s.empty() || *end != '\0') return fail("seed");
  m.steps = Integer(line.substr(steps + 7, fitness - steps - 7), name, 2, "steps");
  m.fitness = Number(line.substr(fitness + 9), name, 2, "fitness");
  return m;
}

void AddPoint(TrajectoryFile* file, int trial, int start, int repeat, tasks::TrajectoryPoint p,
              int line) {
  if (file->trials.empty() || file->trials.back().trial != trial) {
    for (const tasks::TrialRecord& r : file->trials)
      if (r.trial == trial)
        throw InputError(file->name, line, "trial",
                         fmt::format("rows of trial {} are not contiguous", trial));
    if (p.step != 0)
      throw InputError(file->name, line, "step",
                       fmt::format("trial {} starts at step {}, not 0", trial, p.step));
    tasks::TrialRecord r;
    r.trial = trial;
    r.start = start;
    r.repeat = repeat;
    file->trials.push_back(std::move(r));
  } else {
    const int previous = file->trials.back().points.back().step;
    if (p.step != previous + 1)
      throw InputError(file->name, line, "step",
                       fmt::format("step {} follows step {} in trial {}", p.step, previous, trial));
  }
  file->trials.back().points.push_back(p);
}

TrajectoryFile ParseCsv(std::string_view text, const std::string& name) {
  CheckTrajectoryHeader(text, kCsvFormat, name);
  TrajectoryFile file;
  file.name = name;
  std::vector<std::string_view> lines = Split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  for (auto& l : lines)
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  if (lines.size() < 3)
    throw InputError(name, static_cast<int>(lines.size()) + 1, "", "truncated: no header");
  file.meta = ParseMeta(lines[1], name);
  const std::vector<std::string_view> header = Split(lines[2], ',');
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index[std::string(header[i])] = i;
  std::vector<std::size_t> col;
  for (const std::string& c : Columns()) {
    const auto it = index.find(c);
    if (it == index.end()) throw InputError(name, 3, c, "column is missing from the header");
    col.push_back(it->second);
  }
  for (std::size_t li = 3; li < lines.size(); ++li) {
    const int line = static_cast<int>(li) + 1;
    const std::vector<std::string_view> f = Split(lines[li], ',');
    if (f.size() != header.size())
      throw InputError(name, line, "",
                       fmt::format("{} fields, the header has {}", f.size(), header.size()));
    std::vector<double> v(col.size());
    for (std::size_t k = 0; k < col.size(); ++k) v[k] = Number(f[col[k]], name, line, Columns()[k]);
    tasks::TrajectoryPoint p;
    const int trial = Integer(f[col[0]], name, line, "trial");
    const int start = Integer(f[col[1]], name, line, "start");
    const int repeat = Integer(f[col[2]], name, line, "repeat");
    p.step = Integer(f[col[3]], name, line, "step");
    p.robot = {v[4], v[5], v[6]};
    p.ball = {v[7], v[8]};
    for (int i = 0; i < world::kNumIr; ++i) p.ir[i] = v[9 + i];
    std::size_t k = 9 + world::kNumIr;
    p.sensors.ball_detector = v[k++];
    p.sensors.goal_detector = v[k++];
    p.sensors.ball_position = v[k++];
    p.command.left = Level(v[k], name, line, Columns()[k]);
    ++k;
    p.command.right = Level(v[k], name, line, Columns()[k]);
    ++k;
    p.contacts.robot_wall = v[k++] != 0.0;
    p.contacts.robot_ball = v[k++] != 0.0;
    p.contacts.ball_wall = v[k++] != 0.0;
    p.contacts.ball_in_goal = v[k++] != 0.0;
    p.primitive = Integer(f[col[k]], name, line, "primitive");
    ++k;
    p.fitness = v[k];
    AddPoint(&file, trial, start, repeat, p, line);
  }
  if (file.trials.empty()) throw InputError(name, static_cast<int>(lines.size()), "", "no steps");
  return file;
}

// 1-based line of the first occurrence of needle (1 when absent).
int LineOf(std::string_view text, std::string_view needle) {
  const std::size_t pos = text.find(needle);
  if (pos == std::string_view::npos) return 1;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

TrajectoryFile ParseJson(std::string_view text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    int line = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) line += text[i] == '\n';
    throw InputError(name, line, "", fmt::format("not valid JSON: {}", e.what()));
  } catch (const nlohmann::json::exception& e) {
    // a number too large for a double (out_of_range 406), of which the parser gives no position
    throw InputError(name, 0, "", fmt::format("not valid JSON: {}", e.what()));
  }
  const auto fail = [&](std::string_view key, const std::string& what) -> TrajectoryFile {
    throw InputError(name, LineOf(text, fmt::format("\"{}\"", key)), std::string(key), what);
  };
  if (!j.is_object() || !j.contains("format") || j["format"] != kJsonFormat)
    return fail("format", fmt::format("not a {} file", kJsonFormat));
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kTrajectoryFormatVersion)
    return fail("version", fmt::format("format version {} is not supported (this build reads {})",
                                       j.contains("version") ? j["version"].dump() : "(none)",
                                       kTrajectoryFormatVersion));
  TrajectoryFile file;
  file.name = name;
  try {
    file.meta.task = j.at("task").get<std::string>();
    file.meta.backend = j.at("backend").get<std::string>();
    file.meta.controller = j.at("controller").get<std::string>();
    file.meta.seed = j.at("seed").get<std::uint64_t>();
    file.meta.steps = j.at("steps").get<int>();
    file.meta.fitness = j.at("fitness").get<double>();
  } catch (const nlohmann::json::exception& e) {
    return fail("task", fmt::format("bad meta fields: {}", e.what()));
  }
  if (!j.contains("trials") || !j["trials"].is_array() || j["trials"].empty())
    return fail("trials", "no trials");
  for (const nlohmann::json& t : j["trials"]) {
    if (!t.contains("points"))
      return fail("points",
                  "the trials carry no points (a trials summary such as trials.json; replay "
                  "needs trajectory.json or trajectory.csv)");
    const nlohmann::json& c = t["points"];
    try {
      const auto column = [&](const std::string& key) -> const nlohmann::json& {
        const nlohmann::json& a = c.at(key);
        if (!a.is_array())
          throw InputError(name, LineOf(text, "\"" + key + "\""), key, "not an array");
        return a;
      };
      const std::size_t n = column("step").size();
      for (const std::string& key : Columns()) {
        if (key == "trial" || key == "start" || key == "repeat") continue;
        if (column(key).size() != n)
          throw InputError(name, LineOf(text, "\"" + key + "\""), key,
                           fmt::format("{} values, 'step' has {}", column(key).size(), n));
      }
      const int trial = t.at("trial").get<int>();
      for (std::size_t i = 0; i < n; ++i) {
        tasks::TrajectoryPoint p;
        p.step = column("step")[i].get<int>();
        p.robot = {column("robot_x_m")[i].get<double>(), column("robot_y_m")[i].get<double>(),
                   column("robot_theta_rad")[i].get<double>()};
        p.ball = {column("ball_x_m")[i].get<double>(), column("ball_y_m")[i].get<double>()};
        for (int k = 0; k < world::kNumIr; ++k)
          p.ir[k] = column(fmt::format("ir{}", k))[i].get<double>();
        p.sensors.ball_detector = column("ball_detector")[i].get<double>();
        p.sensors.goal_detector = column("goal_detector")[i].get<double>();
        p.sensors.ball_position = column("ball_position")[i].get<double>();
        p.command.left = Level(column("left_level")[i].get<double>(), name,
                               LineOf(text, "\"left_level\""), "left_level");
        p.command.right = Level(column("right_level")[i].get<double>(), name,
                                LineOf(text, "\"right_level\""), "right_level");
        p.contacts.robot_wall = column("robot_wall")[i].get<int>() != 0;
        p.contacts.robot_ball = column("robot_ball")[i].get<int>() != 0;
        p.contacts.ball_wall = column("ball_wall")[i].get<int>() != 0;
        p.contacts.ball_in_goal = column("ball_in_goal")[i].get<int>() != 0;
        p.primitive = column("primitive")[i].get<int>();
        p.fitness = column("fitness")[i].get<double>();
        if (!std::isfinite(p.robot.x) || !std::isfinite(p.robot.y) ||
            !std::isfinite(p.robot.theta) || !std::isfinite(p.ball.x()) ||
            !std::isfinite(p.ball.y()))
          return fail("points", fmt::format("non-finite pose in trial {} step {}", trial, p.step));
        AddPoint(&file, trial, t.at("start").get<int>(), t.at("repeat").get<int>(), p,
                 LineOf(text, "\"points\""));
      }
      if (n == 0) return fail("points", fmt::format("trial {} has no points", trial));
    } catch (const nlohmann::json::exception& e) {
      return fail("points", fmt::format("bad points: {}", e.what()));
    }
  }
  return file;
}

}  // namespace

TrajectoryFile ParseTrajectory(std::string_view text, const std::string& name) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return ParseJson(text, name);
  return ParseCsv(text, name);
}

TrajectoryFile LoadTrajectory(const std::string& path) {
  return ParseTrajectory(ReadFile(path), path);
}

}  // namespace evoball::io
