#include "tasks/multiplexer.h"

#include <string>

#include "gp/languages.h"

namespace evoball::tasks {
namespace {

// Case c: a0 = bit 0, a1 = bit 1, d0..d3 = bits 2..5; the answer is d[a0 + 2 a1].
struct Cases {
  std::array<std::array<double, 6>, 64> sensors;
  std::array<bool, 64> answer;
  Cases() {
    for (int c = 0; c < 64; ++c) {
      for (int b = 0; b < 6; ++b) sensors[c][b] = (c >> b) & 1;
      answer[c] = (c >> (2 + (c & 3))) & 1;
    }
  }
};

const Cases& AllCases() {
  static const Cases cases;
  return cases;
}

}  // namespace

MultiplexerExperiment::MultiplexerExperiment(const gp::GpParams& params)
    : params_(params),
      primitives_(gp::MakeControllerLanguage({"a0", "a1", "d0", "d1", "d2", "d3"}, 1)) {
  params_.Validate();
}

int MultiplexerExperiment::Hits(const gp::Individual& individual) noexcept {
  const Cases& cases = AllCases();
  int hits = 0;
  for (int c = 0; c < 64; ++c)
    hits += (gp::EvaluateControllerBits(individual, cases.sensors[c].data()) & 1u) ==
            static_cast<std::uint32_t>(cases.answer[c]);
  return hits;
}

gp::FitnessFn MultiplexerExperiment::MakeFitness(int) {
  return [](const gp::Individual& ind, const gp::EvalContext&) {
    return static_cast<double>(Hits(ind));
  };
}

std::string MultiplexerExperiment::Summary(const gp::Individual& individual, std::uint64_t) {
  return std::to_string(Hits(individual)) + "/64 hits, " + std::to_string(individual.Size()) +
         " nodes, depth " + std::to_string(individual.Depth());
}

std::vector<std::pair<std::string, std::string>> MultiplexerExperiment::BestArtifacts(
    const gp::Individual& individual, std::uint64_t) {
  const Cases& cases = AllCases();
  std::string table = "# a0 a1 d0 d1 d2 d3 want got\n";
  for (int c = 0; c < 64; ++c) {
    for (int b = 0; b < 6; ++b) table += cases.sensors[c][b] != 0.0 ? "1  " : "0  ";
    const bool got = gp::EvaluateControllerBits(individual, cases.sensors[c].data()) & 1u;
    table += cases.answer[c] ? "1    " : "0    ";
    table += got ? "1" : "0";
    table += got == cases.answer[c] ? "\n" : "  miss\n";
  }
  return {{"truth_table.txt", table}};
}

}  // namespace evoball::tasks
