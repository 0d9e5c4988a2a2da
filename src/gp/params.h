#pragma once
/// @file GP run parameters: a plain struct whose defaults are the thesis's table 8.1
/// (ball-homing), extended with the options of section 7.1.1 and the cellular/island models of
/// section 3.4. Fitness combination over trials is not here (it belongs to tasks).

#include <string>

namespace evoball::gp {

/// Generational (whole population replaced) or steady-state (offspring replace weaker members).
enum class Loop { kGenerational, kSteadyState };
/// Tree initialisation: grow, full, or ramped half-and-half over depths [min, max].
enum class InitMethod { kGrow, kFull, kRamped };
/// Island migration topology (ring: island i sends to island i+1 mod count).
enum class Topology { kRing };

/// Cellular occupancy (section 3.4, 7.1.1, 8.5): a width x height grid of cells, each holding
/// cell_capacity individuals; parents come from the cells within `neighbourhood` steps.
struct CellularParams {
  bool enabled = false;   ///< off: one panmictic population
  int width = 4;          ///< cells along x (thesis: "4x1 grid")
  int height = 1;         ///< cells along y
  int cell_capacity = 0;  ///< individuals per cell; 0 = population / (width * height)
  int neighbourhood = 1;  ///< Chebyshev radius in cells (toroidal wrap) of the mating area
};

/// Island model (section 3.4): count sub-populations of `population` individuals each.
struct IslandParams {
  int count = 1;                        ///< number of islands
  int migration_interval = 10;          ///< generations between migrations
  int migrants = 1;                     ///< best individuals sent along each link per migration
  Topology topology = Topology::kRing;  ///< who sends to whom
};

/// All parameters of a GP run. Call Validate() after filling it from a config.
struct GpParams {
  int population = 30;             ///< individuals per island (table 8.1)
  int generations = 50;            ///< generations after the initial one (table 8.1)
  Loop loop = Loop::kSteadyState;  ///< table 8.1: steady state ON
  int steady_state_batch = 6;      ///< steady state: offspring bred from one snapshot and evaluated
                                   ///< in parallel before insertion (1 = strictly sequential)
  InitMethod init = InitMethod::kRamped;  ///< initial trees (Koza's ramped half-and-half)
  int min_depth_new = 2;                  ///< smallest ramp depth for new trees, levels
  int max_depth_new = 5;                  ///< max depth for new trees, levels (table 8.1)
  int max_depth_crossover = 8;      ///< max depth after crossover/mutation, levels (table 8.1)
  int max_mutation_depth = 3;       ///< max depth of a subtree grown by mutation (table 8.1)
  int tournament = 2;               ///< tournament size k for selection (table 8.1)
  int replacement_tournament = 2;   ///< steady state: inverse tournament size picking the loser
  double crossover_any = 0.2;       ///< P(crossover, points at any node) (section 7.1.1)
  double crossover_function = 0.2;  ///< P(crossover, points at function nodes) (section 7.1.1)
  double copy = 0.15;               ///< P(copy) (table 8.1)
  double mutation = 0.45;           ///< P(subtree mutation); table 8.1 says 0.55, which sums to 1.1
                                    ///< with its 0.4 + 0.15: the text's "0.4, then 0.6 split" wins
  double parsimony = 0.0;           ///< selection uses fitness - parsimony * size (table 8.1: 0)
  int elitism = 0;                  ///< generational: best individuals copied unchanged
  CellularParams cellular;          ///< cellular occupancy grid
  IslandParams islands;             ///< island model

  /// Total crossover probability.
  double crossover() const { return crossover_any + crossover_function; }
  /// Throws InputError (key = the offending parameter, e.g. "gp.mutation") when inconsistent:
  /// probabilities outside [0,1] or not summing to 1, depth limits that cannot hold, a grid
  /// that does not fit the population, ... file and line come from the caller (see
  /// config::ReadGpParams, which re-throws with the location of the key).
  void Validate() const;
};

/// Name of a loop ("generational", "steady_state").
const char* ToString(Loop loop);
/// Name of an init method ("grow", "full", "ramped").
const char* ToString(InitMethod init);
/// Name of a topology ("ring").
const char* ToString(Topology topology);

}  // namespace evoball::gp
