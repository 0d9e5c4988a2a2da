#pragma once
/// @file The study file of `evoball study` (docs/studies.md) as config structs: one field list
/// per struct (config/archive.h), the checks of each struct and between them. Globbing the
/// controllers, checking that the configs exist and expanding the cells is the study plan's
/// (io/study_file.h), after reading.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config/archive.h"
#include "config/config_reader.h"

namespace evoball::config {

/// The most seeds an evolve block's seed_range gives.
inline constexpr std::int64_t kMaxStudySeeds = 100000;
/// The most levels a factor's from/to/steps gives.
inline constexpr int kMaxStudyLevels = 10000;
/// The most cells (controllers x conditions x levels) one study holds.
inline constexpr double kMaxStudyCells = 1000000;

/// Every metric a study can record, in column order: fitness, success (the task's verdict),
/// and the behaviour metrics of tasks/behaviour.h.
const std::vector<std::string>& StudyMetricNames();

/// "" when s can be a CSV field of the study's tables, else what is wrong with it.
std::string StudyCsvProblem(const std::string& s);

/// A condition (`conditions: {NAME: {...}}`): the backend and its config overrides.
struct StudyConditionConfig {
  std::string backend = "lut";  ///< "lut" or "bullet" (required)
  NamedList<std::string> set;   ///< dotted config key -> YAML scalar, in file order
};

/// An `evolve:` block: runs of an experiment config that the study evolves itself.
struct StudyEvolveConfig {
  std::string config;           ///< the experiment config the runs evolve with (required)
  std::string name;             ///< the folder name under runs/ (default: the config's stem)
  std::vector<int> seeds;       ///< run seeds, or
  std::vector<int> seed_range;  ///< [first, last], both included
  NamedList<std::string> set;   ///< dotted config key -> YAML scalar, in file order
  /// The run seeds: seeds, or seed_range expanded (checked when read: at most kMaxStudySeeds).
  std::vector<std::uint64_t> RunSeeds() const;
};

/// A factor: one config key swept over values, a list or from/to/steps.
struct StudyFactorConfig {
  std::string key;                                 ///< the dotted config key (required)
  std::optional<std::vector<std::string>> values;  ///< its levels as YAML scalars, or
  std::optional<double> from;                      ///< the first of evenly spaced levels,
  std::optional<double> to;                        ///< the last,
  std::optional<int> steps;                        ///< and their count (>= 2)
  std::vector<std::string> conditions;             ///< conditions it applies to (empty: all)
  /// The levels: values, or from/to/steps in shortest round-trip text ("0.5", "1", "1e-05").
  std::vector<std::string> Levels() const;
};

/// The `trials:` section of a study.
struct StudyTrialsConfig {
  int repeats = 0;         ///< repeats per start (0: the config's own)
  std::uint64_t seed = 1;  ///< the study seed the trial seeds derive from
};

/// A study file.
struct StudyConfig {
  std::string config;                          ///< experiment config (required)
  std::vector<std::string> controllers;        ///< controller files or globs, in file order
  std::vector<StudyEvolveConfig> evolve;       ///< evolve blocks, in file order
  NamedList<StudyConditionConfig> conditions;  ///< in file order; the first is the reference
  std::vector<StudyFactorConfig> factors;      ///< in file order
  std::string design = "crossed";              ///< "crossed" or "one_at_a_time"
  StudyTrialsConfig trials;                    ///< repeats and seed
  std::vector<std::string> metrics{"fitness", "success"};  ///< metric columns, in file order
  int bootstrap = 2000;                                    ///< bootstrap replicates per interval
};

/// The fields of a condition.
template <class Archive>
void Serialize(Archive* a, StudyConditionConfig* c) {
  a->RequiredField("backend", &c->backend);
  a->Require(c->backend == "lut" || c->backend == "bullet", "backend",
             "must be lut or bullet, got '" + c->backend + "'");
  a->Named("set", &c->set);
}

/// The fields of an evolve block.
template <class Archive>
void Serialize(Archive* a, StudyEvolveConfig* e) {
  a->RequiredField("config", &e->config);
  if constexpr (Archive::kReads) {
    if (e->name.empty()) e->name = std::filesystem::path(e->config).stem().string();
  }
  a->Field("name", &e->name);
  a->Require(!e->name.empty() &&
                 e->name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-") == std::string::npos,
             "name", "'" + e->name + "' must be letters, digits, _ or - (it names a folder)");
  a->Field("seeds", &e->seeds);
  a->Field("seed_range", &e->seed_range);
  a->Named("set", &e->set);
  if constexpr (Archive::kReads) {
    a->Require(e->seeds.empty() != e->seed_range.empty(), "seeds",
               "give either seeds: [...] or seed_range");
    const std::vector<int>& range = e->seed_range;
    if (!range.empty()) {
      a->Require(range.size() == 2 && range[0] <= range[1], "seed_range",
                 "must be [first, last] with first <= last");
      const std::int64_t count = std::int64_t{range[1]} - range[0] + 1;
      a->Require(count <= kMaxStudySeeds, "seed_range",
                 fmt::format("{} seeds: an evolve block has at most {}", count, kMaxStudySeeds));
    }
    std::set<int> distinct;
    for (int s : e->seeds) {
      a->Require(s >= 0, "seeds", fmt::format("run seeds must be non-negative, got {}", s));
      a->Require(distinct.insert(s).second, "seeds", fmt::format("seed {} twice", s));
    }
  }
}

/// The fields of a factor.
template <class Archive>
void Serialize(Archive* a, StudyFactorConfig* f) {
  a->RequiredField("key", &f->key);
  const std::string key_problem = StudyCsvProblem(f->key);
  a->Require(key_problem.empty(), "key", key_problem);
  a->Field("values", &f->values);
  a->Field("from", &f->from);
  a->Field("to", &f->to);
  a->Field("steps", &f->steps, Check::InRange(2, kMaxStudyLevels));
  a->Field("conditions", &f->conditions);
  if constexpr (Archive::kReads) {
    const bool list = f->values.has_value();
    const bool range = f->from || f->to || f->steps;
    a->Require(list != range, "values", "give either values: [...] or from/to/steps");
    if (list) {
      a->Require(!f->values->empty(), "values", "needs at least one value");
      for (const std::string& v : *f->values)
        a->Require(StudyCsvProblem(v).empty(), "values", StudyCsvProblem(v));
    } else {
      a->Require(f->from.has_value(), "from", "is required");
      a->Require(f->to.has_value(), "to", "is required");
      a->Require(f->steps.has_value(), "steps", "is required");
    }
    const std::vector<std::string> levels = f->Levels();
    const std::set<std::string> distinct(levels.begin(), levels.end());
    a->Require(distinct.size() == levels.size(), "values", "values must be distinct");
  }
}

/// The fields of `trials:`.
template <class Archive>
void Serialize(Archive* a, StudyTrialsConfig* t) {
  a->Field("repeats", &t->repeats, Check::NonNegative().With("(0: the config's own)"));
  a->Field("seed", &t->seed);
}

/// The fields of a study file, and the checks between its sections.
template <class Archive>
void Serialize(Archive* a, StudyConfig* s) {
  a->RequiredField("config", &s->config);
  a->Field("controllers", &s->controllers);
  a->SectionList("evolve", &s->evolve);
  a->RequiredNamed("conditions", &s->conditions, StudyCsvProblem);
  a->SectionList("factors", &s->factors);
  a->Field("design", &s->design);
  a->Require(s->design == "crossed" || s->design == "one_at_a_time", "design",
             "must be crossed or one_at_a_time, got '" + s->design + "'");
  a->Section("trials", &s->trials);
  a->Field("metrics", &s->metrics);
  a->Field("bootstrap", &s->bootstrap, Check::AtLeast(100).With("(bootstrap replicates)"));
  if constexpr (Archive::kReads) {
    for (std::size_t i = 0; i < s->evolve.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        a->RequireAt(s->evolve[j].name != s->evolve[i].name, fmt::format("evolve[{}].name", i),
                     "a second evolve block named '" + s->evolve[i].name + "' (give each a name:)");
    a->Require(!s->controllers.empty() || !s->evolve.empty(), "controllers",
               "a study needs controllers: (files or globs) or evolve: blocks");
    a->Require(!s->conditions.empty(), "conditions", "needs at least one condition");
    for (std::size_t i = 0; i < s->factors.size(); ++i) {
      const StudyFactorConfig& f = s->factors[i];
      for (const std::string& c : f.conditions) {
        bool known = false;
        for (const auto& entry : s->conditions) known = known || entry.first == c;
        a->RequireAt(known, fmt::format("factors[{}].conditions", i),
                     "no condition named '" + c + "'");
      }
      for (std::size_t j = 0; j < i; ++j)
        a->RequireAt(s->factors[j].key != f.key, fmt::format("factors[{}].key", i),
                     "a second factor over '" + f.key + "'");
    }
    a->Require(!s->metrics.empty(), "metrics", "needs at least one metric");
    std::set<std::string> seen;
    for (const std::string& m : s->metrics) {
      const std::vector<std::string>& names = StudyMetricNames();
      a->Require(std::find(names.begin(), names.end(), m) != names.end(), "metrics",
                 "unknown metric '" + m + "'");
      a->Require(seen.insert(m).second, "metrics", "metric '" + m + "' twice");
    }
  }
}

/// A study file read into its fields, with the reader of its root mapping, which later checks
/// (configs that do not exist, globs that match nothing) name file, line and key through
/// (FailAtPath(root, "evolve[1].config", ...)).
struct StudyFile {
  StudyConfig study;  ///< the fields
  ConfigReader root;  ///< the file's root mapping
};

/// Reads a study file: unknown or duplicate keys, wrong types and bad values are InputError
/// naming file, line and key.
StudyFile ReadStudyFile(const std::string& path);

/// The study as YAML text that ReadStudyFile reads back to the same fields.
std::string StudyConfigYaml(const StudyConfig& study);

}  // namespace evoball::config
