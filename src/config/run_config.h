#pragma once
/// @file The run-level part of an `evoball evolve` config (keys outside the task and `gp:`
/// sections) and how a config is resolved from a file, --set overrides and --seed, and compared
/// with a run folder's saved config on --resume.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/archive.h"
#include "config/config_reader.h"

namespace evoball::config {

/// Run-level config keys; the defaults apply when a key is absent.
struct RunConfig {
  std::uint64_t seed = 1;           ///< `seed`: the run seed (--seed overrides it)
  int checkpoint_every = 1;         ///< `checkpoint_every`: generations between checkpoints, >= 1
  bool stop_at_max_fitness = true;  ///< `stop_at_max_fitness`: stop once the best fitness is
                                    ///< the experiment's maximum (e.g. 64/64 hits)
  double stop_at_fitness = 0.0;     ///< `stop_at_fitness`: stop once the best fitness reaches
                                    ///< this value (0: off), in the task's fitness units
};

/// The run-level fields of the root mapping (config/archive.h).
template <class Archive>
void Serialize(Archive* a, RunConfig* c) {
  a->Field("seed", &c->seed);
  a->Field("checkpoint_every", &c->checkpoint_every, Check::AtLeast(1).With("(generations)"));
  a->Field("stop_at_max_fitness", &c->stop_at_max_fitness);
  a->Field("stop_at_fitness", &c->stop_at_fitness, Check::NonNegative().With("(0: off)"));
}

/// Reads the run-level keys from the root mapping (marks them read; validates ranges with
/// InputError naming file, line and key). The caller calls root.Finish() afterwards.
RunConfig ReadRunConfig(ConfigReader& root);

/// Loads a config file and applies, in order, every "key=value" of sets, then "seed=<seed>"
/// when given, then "seed=1" when the config has no seed at all, so the resolved config always
/// records its seed.
ConfigReader LoadResolvedConfig(const std::string& path, const std::vector<std::string>& sets,
                                std::optional<std::uint64_t> seed);

/// Applies sets and seed to a copy of saved_text (a run folder's config.yaml named saved_name)
/// and returns the result's Dump().
std::string ResolveOver(const std::string& saved_text, const std::string& saved_name,
                        const std::vector<std::string>& sets, std::optional<std::uint64_t> seed);

/// Throws InputError(saved_name, line, key, ...) naming the first difference when the two
/// configs (YAML texts) differ once normalised; `what` says where `other` came from (e.g.
/// "configs/bench/multiplexer6.yaml with --set/--seed").
void RequireSameConfig(const std::string& saved_text, const std::string& saved_name,
                       const std::string& other_text, const std::string& what);

}  // namespace evoball::config
