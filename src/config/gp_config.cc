#include "config/gp_config.h"

#include <string>

#include "core/error.h"

namespace evoball::config {
namespace {

template <class E>
E ReadEnum(ConfigReader& r, std::string_view key, E value,
           std::initializer_list<std::pair<const char*, E>> names) {
  std::string text;
  for (const auto& [name, e] : names)
    if (e == value) text = name;
  r.Read(key, &text);
  std::string known;
  for (const auto& [name, e] : names) {
    if (text == name) return e;
    known += known.empty() ? "" : ", ";
    known += name;
  }
  r.Fail(key, "unknown value '" + text + "' (expected one of: " + known + ")");
}

}  // namespace

gp::GpParams ReadGpParams(ConfigReader& section, const gp::GpParams& defaults) {
  gp::GpParams p = defaults;
  section.Read("population", &p.population);
  section.Read("generations", &p.generations);
  p.loop = ReadEnum(
      section, "loop", p.loop,
      {{"generational", gp::Loop::kGenerational}, {"steady_state", gp::Loop::kSteadyState}});
  section.Read("steady_state_batch", &p.steady_state_batch);
  p.init = ReadEnum(section, "init", p.init,
                    {{"grow", gp::InitMethod::kGrow},
                     {"full", gp::InitMethod::kFull},
                     {"ramped", gp::InitMethod::kRamped}});
  section.Read("min_depth_new", &p.min_depth_new);
  section.Read("max_depth_new", &p.max_depth_new);
  section.Read("max_depth_crossover", &p.max_depth_crossover);
  section.Read("max_mutation_depth", &p.max_mutation_depth);
  section.Read("tournament", &p.tournament);
  section.Read("replacement_tournament", &p.replacement_tournament);
  section.Read("crossover_any", &p.crossover_any);
  section.Read("crossover_function", &p.crossover_function);
  section.Read("copy", &p.copy);
  section.Read("mutation", &p.mutation);
  section.Read("parsimony", &p.parsimony);
  section.Read("elitism", &p.elitism);
  ConfigReader cellular = section.Child("cellular");
  cellular.Read("enabled", &p.cellular.enabled);
  cellular.Read("width", &p.cellular.width);
  cellular.Read("height", &p.cellular.height);
  cellular.Read("cell_capacity", &p.cellular.cell_capacity);
  cellular.Read("neighbourhood", &p.cellular.neighbourhood);
  ConfigReader islands = section.Child("islands");
  islands.Read("count", &p.islands.count);
  islands.Read("migration_interval", &p.islands.migration_interval);
  islands.Read("migrants", &p.islands.migrants);
  p.islands.topology =
      ReadEnum(islands, "topology", p.islands.topology, {{"ring", gp::Topology::kRing}});
  cellular.Finish();
  islands.Finish();
  section.Finish();
  try {
    p.Validate();
  } catch (const InputError& e) {
    // Re-throw at the offending key's line in the config.
    const std::string& key = e.key();
    if (key.rfind("cellular.", 0) == 0) cellular.Fail(key.substr(9), e.message());
    if (key.rfind("islands.", 0) == 0) islands.Fail(key.substr(8), e.message());
    section.Fail(key, e.message());
  }
  return p;
}

}  // namespace evoball::config
