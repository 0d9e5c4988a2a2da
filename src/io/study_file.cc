#include "io/study_file.h"

#include <fmt/core.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "config/config_reader.h"
#include "core/error.h"

namespace evoball::io {
namespace {

using config::ConfigReader;

// yaml-cpp keeps both entries of a repeated key: a mapping's keys must be distinct.
void RejectDuplicates(const ConfigReader& r) {
  std::set<std::string> seen;
  for (const std::string& k : r.Keys())
    if (!seen.insert(k).second) r.Fail(k, "duplicate key");
}

std::vector<std::string> Glob(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  return out;
}

// a number's level text: shortest round-trip form ("0.5", "1", "1e-05").
std::string Level(double v) { return fmt::format("{}", v); }

std::string Num(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

// splits a CSV line (no quoting: study fields never contain commas, checked on reading).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    f.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

void RequireCsvSafe(const ConfigReader& r, std::string_view key, const std::string& s) {
  r.Require(s.find_first_of(",\n\"") == std::string::npos, key,
            "'" + s + "' must not contain commas, quotes or newlines (it becomes a CSV field)");
}

}  // namespace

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

std::string StudyEvolve::Folder(const std::string& dir, int i) const {
  return fmt::format("{}/runs/{}/s{}", dir, name, seeds[static_cast<std::size_t>(i)]);
}

std::string StudyPlan::ControllerPath(int k, const std::string& dir) const {
  const std::string& c = controllers[static_cast<std::size_t>(k)];
  return k < evolved_begin ? c : dir + "/" + c;
}

bool StudyPlan::Applies(int f, int c) const {
  const auto& cs = factors[static_cast<std::size_t>(f)].conditions;
  return cs.empty() ||
         std::find(cs.begin(), cs.end(), conditions[static_cast<std::size_t>(c)].name) != cs.end();
}

std::vector<std::string> StudyPlan::CellSets(const StudyCell& cell) const {
  const StudyCondition& c = conditions[static_cast<std::size_t>(cell.condition)];
  std::vector<std::string> sets = c.sets;
  const StudyLevel& level =
      levels[static_cast<std::size_t>(cell.condition)][static_cast<std::size_t>(cell.level)];
  for (std::size_t f = 0; f < factors.size(); ++f)
    if (!level.values[f].empty()) sets.push_back(factors[f].key + "=" + level.values[f]);
  if (repeats > 0) sets.push_back(fmt::format("trials.repeats={}", repeats));
  return sets;
}

StudyPlan ReadStudyPlan(const std::string& path) {
  StudyPlan plan;
  plan.file = path;
  ConfigReader root = ConfigReader::FromFile(path);
  RejectDuplicates(root);
  root.ReadRequired("config", &plan.config);
  if (!std::filesystem::exists(plan.config))
    root.Fail("config", "'" + plan.config + "' does not exist");

  std::vector<std::string> patterns;
  root.Read("controllers", &patterns);
  for (const std::string& p : patterns) {
    std::vector<std::string> files = Glob(p);
    if (files.empty()) root.Fail("controllers", "'" + p + "' matches no file");
    for (auto& f : files) {
      RequireCsvSafe(root, "controllers", f);
      if (std::find(plan.controllers.begin(), plan.controllers.end(), f) == plan.controllers.end())
        plan.controllers.push_back(f);
    }
  }
  plan.evolved_begin = static_cast<int>(plan.controllers.size());
  for (ConfigReader e : root.ChildList("evolve")) {
    RejectDuplicates(e);
    StudyEvolve block;
    e.ReadRequired("config", &block.config);
    if (!std::filesystem::exists(block.config))
      e.Fail("config", "'" + block.config + "' does not exist");
    block.name = std::filesystem::path(block.config).stem().string();
    e.Read("name", &block.name);
    e.Require(!block.name.empty() && block.name.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-") == std::string::npos,
              "name", "'" + block.name + "' must be letters, digits, _ or - (it names a folder)");
    for (const auto& other : plan.evolve)
      e.Require(other.name != block.name, "name",
                "a second evolve block named '" + block.name + "' (give each a name:)");
    std::vector<int> seeds, range;
    e.Read("seeds", &seeds);
    e.Read("seed_range", &range);
    e.Require(seeds.empty() != range.empty(), "seeds", "give either seeds: [...] or seed_range");
    if (!range.empty()) {
      e.Require(range.size() == 2 && range[0] <= range[1], "seed_range",
                "must be [first, last] with first <= last");
      const std::int64_t count = std::int64_t{range[1]} - range[0] + 1;
      e.Require(count <= kMaxStudySeeds, "seed_range",
                fmt::format("{} seeds: an evolve block has at most {}", count, kMaxStudySeeds));
      for (std::int64_t s = range[0]; s <= range[1]; ++s) seeds.push_back(static_cast<int>(s));
    }
    std::set<int> distinct;
    for (int s : seeds) {
      e.Require(s >= 0, "seeds", fmt::format("run seeds must be non-negative, got {}", s));
      e.Require(distinct.insert(s).second, "seeds", fmt::format("seed {} twice", s));
      block.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    if (e.Has("set")) {
      ConfigReader set = e.Child("set");
      RejectDuplicates(set);
      for (const std::string& key : set.Keys()) {
        std::string value;
        set.Read(key, &value);
        block.sets.push_back(key + "=" + value);
      }
      set.Finish();
    }
    e.Finish();
    for (std::size_t i = 0; i < block.seeds.size(); ++i)
      plan.controllers.push_back(fmt::format("runs/{}/s{}/best.sexpr", block.name, block.seeds[i]));
    plan.evolve.push_back(std::move(block));
  }
  root.Require(!plan.controllers.empty(), "controllers",
               "a study needs controllers: (files or globs) or evolve: blocks");

  root.Require(root.Has("conditions"), "conditions", "is required");
  ConfigReader conditions = root.Child("conditions");
  RejectDuplicates(conditions);
  for (const std::string& name : conditions.Keys()) {
    RequireCsvSafe(conditions, name, name);
    ConfigReader c = conditions.Child(name);
    RejectDuplicates(c);
    StudyCondition condition;
    condition.name = name;
    c.ReadRequired("backend", &condition.backend);
    c.Require(condition.backend == "lut" || condition.backend == "bullet", "backend",
              "must be lut or bullet, got '" + condition.backend + "'");
    if (c.Has("set")) {
      ConfigReader set = c.Child("set");
      RejectDuplicates(set);
      for (const std::string& key : set.Keys()) {
        std::string value;
        set.Read(key, &value);
        condition.sets.push_back(key + "=" + value);
      }
      set.Finish();
    }
    c.Finish();
    plan.conditions.push_back(std::move(condition));
  }
  conditions.Require(!plan.conditions.empty(), "", "needs at least one condition");

  for (ConfigReader f : root.ChildList("factors")) {
    RejectDuplicates(f);
    StudyFactor factor;
    f.ReadRequired("key", &factor.key);
    RequireCsvSafe(f, "key", factor.key);
    const bool list = f.Has("values");
    const bool range = f.Has("from") || f.Has("to") || f.Has("steps");
    f.Require(list != range, "values", "give either values: [...] or from/to/steps");
    if (list) {
      f.Read("values", &factor.values);
      f.Require(!factor.values.empty(), "values", "needs at least one value");
    } else {
      double from = 0, to = 0;
      int steps = 0;
      f.ReadRequired("from", &from);
      f.ReadRequired("to", &to);
      f.ReadRequired("steps", &steps);
      f.Require(steps >= 2 && steps <= kMaxStudyLevels, "steps",
                fmt::format("must be in [2, {}], got {}", kMaxStudyLevels, steps));
      for (int i = 0; i < steps; ++i)
        factor.values.push_back(Level(from + (to - from) * i / (steps - 1)));
    }
    for (const auto& v : factor.values) RequireCsvSafe(f, "values", v);
    std::set<std::string> distinct(factor.values.begin(), factor.values.end());
    f.Require(distinct.size() == factor.values.size(), "values", "values must be distinct");
    f.Read("conditions", &factor.conditions);
    for (const auto& c : factor.conditions) {
      const bool known = std::any_of(plan.conditions.begin(), plan.conditions.end(),
                                     [&](const StudyCondition& x) { return x.name == c; });
      f.Require(known, "conditions", "no condition named '" + c + "'");
    }
    for (const auto& other : plan.factors)
      f.Require(other.key != factor.key, "key", "a second factor over '" + factor.key + "'");
    f.Finish();
    plan.factors.push_back(std::move(factor));
  }
  root.Read("design", &plan.design);
  root.Require(plan.design == "crossed" || plan.design == "one_at_a_time", "design",
               "must be crossed or one_at_a_time, got '" + plan.design + "'");

  {
    ConfigReader t = root.Child("trials");
    RejectDuplicates(t);
    t.Read("repeats", &plan.repeats);
    t.Require(plan.repeats >= 0, "repeats", "must be >= 0 (0: the config's own)");
    t.Read("seed", &plan.seed);
    t.Finish();
  }
  plan.metrics = {"fitness", "success"};
  root.Read("metrics", &plan.metrics);
  root.Require(!plan.metrics.empty(), "metrics", "needs at least one metric");
  std::set<std::string> seen_metrics;
  for (const auto& m : plan.metrics) {
    const auto& names = StudyMetricNames();
    root.Require(std::find(names.begin(), names.end(), m) != names.end(), "metrics",
                 "unknown metric '" + m + "'");
    root.Require(seen_metrics.insert(m).second, "metrics", "metric '" + m + "' twice");
  }
  root.Read("bootstrap", &plan.bootstrap);
  root.Require(plan.bootstrap >= 100, "bootstrap", "needs at least 100 replicates");
  root.Finish();

  // levels of each condition: the factors that apply to it, crossed or one at a time; the cells
  // (controllers x conditions x levels) are counted before any is made.
  const std::size_t nf = plan.factors.size();
  double cells = 0.0;
  for (int c = 0; c < static_cast<int>(plan.conditions.size()); ++c) {
    double levels = plan.design == "crossed" ? 1.0 : 0.0;
    for (std::size_t f = 0; f < nf; ++f) {
      if (!plan.Applies(static_cast<int>(f), c)) continue;
      const double n = static_cast<double>(plan.factors[f].values.size());
      levels = plan.design == "crossed" ? levels * n : levels + n;
    }
    cells += static_cast<double>(plan.controllers.size()) * std::max(levels, 1.0);
  }
  root.Require(
      cells <= kMaxStudyCells, "factors",
      fmt::format("{:.0f} cells (controllers x conditions x levels): a study has at most {}", cells,
                  kMaxStudyCells));
  for (int c = 0; c < static_cast<int>(plan.conditions.size()); ++c) {
    std::vector<StudyLevel> levels{StudyLevel{std::vector<std::string>(nf)}};
    if (plan.design == "crossed") {
      for (std::size_t f = 0; f < nf; ++f) {
        if (!plan.Applies(static_cast<int>(f), c)) continue;
        std::vector<StudyLevel> next;
        for (const StudyLevel& l : levels)
          for (const std::string& v : plan.factors[f].values) {
            StudyLevel x = l;
            x.values[f] = v;
            next.push_back(x);
          }
        levels = std::move(next);
      }
    } else {
      bool any = false;
      std::vector<StudyLevel> all;
      for (std::size_t f = 0; f < nf; ++f) {
        if (!plan.Applies(static_cast<int>(f), c)) continue;
        any = true;
        for (const std::string& v : plan.factors[f].values) {
          StudyLevel x{std::vector<std::string>(nf)};
          x.values[f] = v;
          all.push_back(x);
        }
      }
      if (any) levels = std::move(all);
    }
    plan.levels.push_back(std::move(levels));
  }
  for (int k = 0; k < static_cast<int>(plan.controllers.size()); ++k)
    for (int c = 0; c < static_cast<int>(plan.conditions.size()); ++c)
      for (int l = 0; l < static_cast<int>(plan.levels[static_cast<std::size_t>(c)].size()); ++l)
        plan.cells.push_back({k, c, l});
  return plan;
}

std::string StudyFingerprint(const StudyPlan& plan) {
  std::string s = fmt::format("config={}\nseed={}\nrepeats={}\nbootstrap={}\ndesign={}\n",
                              plan.config, plan.seed, plan.repeats, plan.bootstrap, plan.design);
  for (const auto& c : plan.controllers) s += "controller=" + c + "\n";
  for (const auto& e : plan.evolve) {
    s += "evolve=" + e.name + " config=" + e.config + " seeds=";
    for (auto seed : e.seeds) s += std::to_string(seed) + ";";
    s += "\n";
    for (const auto& x : e.sets) s += "  set " + x + "\n";
  }
  for (const auto& c : plan.conditions) {
    s += "condition=" + c.name + " backend=" + c.backend + "\n";
    for (const auto& x : c.sets) s += "  set " + x + "\n";
  }
  for (const auto& f : plan.factors) {
    s += "factor=" + f.key + " values=";
    for (const auto& v : f.values) s += v + ";";
    s += " conditions=";
    for (const auto& c : f.conditions) s += c + ";";
    s += "\n";
  }
  for (const auto& m : plan.metrics) s += "metric=" + m + "\n";
  return s;
}

std::string StudyTrialsHeader(const StudyPlan& plan) {
  std::string h = "cell,controller,condition,backend";
  for (const auto& f : plan.factors) h += "," + f.key;
  h += ",trial,start,repeat,seed";
  for (const auto& m : plan.metrics) h += "," + m;
  return h + "\n";
}

std::string FormatStudyTrialRows(const StudyPlan& plan, int cell,
                                 const std::vector<StudyTrial>& trials) {
  const StudyCell& c = plan.cells[static_cast<std::size_t>(cell)];
  const StudyCondition& condition = plan.conditions[static_cast<std::size_t>(c.condition)];
  std::string prefix =
      fmt::format("{},{},{},{}", cell, plan.controllers[static_cast<std::size_t>(c.controller)],
                  condition.name, condition.backend);
  for (const std::string& v :
       plan.levels[static_cast<std::size_t>(c.condition)][static_cast<std::size_t>(c.level)].values)
    prefix += "," + v;
  std::string out;
  for (const StudyTrial& t : trials) {
    out += fmt::format("{},{},{},{},{}", prefix, t.trial, t.start, t.repeat, t.seed);
    for (double v : t.values) out += "," + Num(v);
    out += "\n";
  }
  return out;
}

std::vector<StudyTrial> ParseStudyCellFile(const StudyPlan& plan, int cell, const std::string& text,
                                           const std::string& path) {
  const std::string header = StudyTrialsHeader(plan);
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(path, 1, "", "not a cell file of this study (header differs)");
  std::vector<StudyTrial> trials;
  std::size_t pos = header.size();
  int line_no = 1;
  const std::size_t fixed = 4 + plan.factors.size();
  while (pos < text.size()) {
    ++line_no;
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) throw InputError(path, line_no, "", "truncated line");
    const std::vector<std::string> f = Fields(text.substr(pos, end - pos));
    pos = end + 1;
    if (f.size() != fixed + 4 + plan.metrics.size() || f[0] != std::to_string(cell))
      throw InputError(path, line_no, "", "row does not belong to this cell");
    StudyTrial t;
    t.trial = std::atoi(f[fixed].c_str());
    t.start = std::atoi(f[fixed + 1].c_str());
    t.repeat = std::atoi(f[fixed + 2].c_str());
    t.seed = std::strtoull(f[fixed + 3].c_str(), nullptr, 10);
    for (std::size_t m = 0; m < plan.metrics.size(); ++m)
      t.values.push_back(std::strtod(f[fixed + 4 + m].c_str(), nullptr));
    trials.push_back(std::move(t));
  }
  if (trials.empty()) throw InputError(path, 0, "", "a cell file without trials");
  return trials;
}

std::string StudyCellPath(const std::string& dir, int cell) {
  return fmt::format("{}/cells/{:05d}.csv", dir, cell);
}

}  // namespace evoball::io
