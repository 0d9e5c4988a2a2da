#pragma once
/// @file best.sexpr, the run folder's best individual: one comment line (generation, fitness,
/// the experiment's summary), then the individual as an S-expression (docs/run-folder.md).
/// Plain evolve and the MPI island runner write it through this one function.

#include <string>

#include "gp/tree.h"
#include "tasks/experiment.h"

namespace evoball::io {

/// The text of best.sexpr for `best` after `generation` of a run of `experiment`.
std::string BestFileText(const gp::Individual& best, tasks::Experiment& experiment, int generation);

}  // namespace evoball::io
