#include "io/study_file.h"

#include <fmt/core.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "config/config_reader.h"
#include "core/error.h"

namespace evoball::io {
namespace {

using config::ConfigReader;

std::vector<std::string> Glob(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  return out;
}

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

// "key=value" overrides, in file order.
std::vector<std::string> Sets(const config::NamedList<std::string>& set) {
  std::vector<std::string> out;
  for (const auto& [key, value] : set) out.push_back(key + "=" + value);
  return out;
}

}  // namespace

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
  config::StudyFile file = config::ReadStudyFile(path);
  return ExpandStudyPlan(file);
}

StudyPlan ExpandStudyPlan(config::StudyFile& file) {
  const config::StudyConfig& study = file.study;
  ConfigReader& root = file.root;
  StudyPlan plan;
  plan.file = root.file();
  plan.config = study.config;
  if (!std::filesystem::exists(plan.config))
    root.Fail("config", "'" + plan.config + "' does not exist");
  for (const std::string& p : study.controllers) {
    std::vector<std::string> files = Glob(p);
    if (files.empty()) root.Fail("controllers", "'" + p + "' matches no file");
    for (auto& f : files) {
      const std::string problem = config::StudyCsvProblem(f);
      if (!problem.empty()) root.Fail("controllers", problem);
      if (std::find(plan.controllers.begin(), plan.controllers.end(), f) == plan.controllers.end())
        plan.controllers.push_back(f);
    }
  }
  plan.evolved_begin = static_cast<int>(plan.controllers.size());
  for (std::size_t i = 0; i < study.evolve.size(); ++i) {
    const config::StudyEvolveConfig& e = study.evolve[i];
    if (!std::filesystem::exists(e.config))
      config::FailAtPath(root, fmt::format("evolve[{}].config", i),
                         "'" + e.config + "' does not exist");
    StudyEvolve block{e.name, e.config, e.RunSeeds(), Sets(e.set)};
    for (std::uint64_t seed : block.seeds)
      plan.controllers.push_back(fmt::format("runs/{}/s{}/best.sexpr", block.name, seed));
    plan.evolve.push_back(std::move(block));
  }
  for (const auto& [name, c] : study.conditions)
    plan.conditions.push_back({name, c.backend, Sets(c.set)});
  for (const config::StudyFactorConfig& f : study.factors)
    plan.factors.push_back({f.key, f.Levels(), f.conditions});
  plan.design = study.design;
  plan.repeats = study.trials.repeats;
  plan.seed = study.trials.seed;
  plan.metrics = study.metrics;
  plan.bootstrap = study.bootstrap;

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
      cells <= config::kMaxStudyCells, "factors",
      fmt::format("{:.0f} cells (controllers x conditions x levels): a study has at most {}", cells,
                  config::kMaxStudyCells));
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
