#include "io/best_file.h"

#include <fmt/format.h>

#include "gp/sexpr.h"

namespace evoball::io {

std::string BestFileText(const gp::Individual& best, tasks::Experiment& experiment,
                         int generation) {
  return fmt::format("; evoball best individual after generation {}: fitness {}; {}\n{}\n",
                     generation, best.fitness, experiment.Summary(best),
                     gp::ToSexpr(best, *experiment.primitives()));
}

}  // namespace evoball::io
