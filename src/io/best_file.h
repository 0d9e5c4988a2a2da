#pragma once
/// @file best.sexpr, the run folder's best individual: comment lines, then the individual as an
/// S-expression (docs/run-folder.md). During a run the comment carries generation and fitness
/// only (nothing is re-simulated); the finished run's file adds the best-of-run's labels and the
/// held-out check. The run session (app/run_session.h) writes it, for plain and MPI evolve alike.

#include <string>
#include <vector>

#include "gp/primitives.h"
#include "gp/tree.h"

namespace evoball::io {

/// "; evoball best individual after generation G: fitness F" (then "; LABEL" when label is not
/// empty), one "; LINE" line per extra line, then best as an S-expression.
std::string BestFileText(const gp::Individual& best, const gp::PrimitiveSet& primitives,
                         int generation, const std::string& label = "",
                         const std::vector<std::string>& extra = {});

}  // namespace evoball::io
