#include "io/best_file.h"

#include <fmt/format.h>

#include "gp/sexpr.h"

namespace evoball::io {

std::string BestFileText(const gp::Individual& best, const gp::PrimitiveSet& primitives,
                         int generation, const std::string& label,
                         const std::vector<std::string>& extra) {
  std::string text = fmt::format("; evoball best individual after generation {}: fitness {}",
                                 generation, best.fitness);
  if (!label.empty()) text += "; " + label;
  text += "\n";
  for (const std::string& line : extra) text += "; " + line + "\n";
  return text + gp::ToSexpr(best, primitives) + "\n";
}

}  // namespace evoball::io
