#include "tasks/multiplexer.h"

#include <gtest/gtest.h>

#include "core/thread_pool.h"
#include "gp/evolution.h"
#include "gp/languages.h"
#include "gp/sexpr.h"

namespace evoball::tasks {
namespace {

gp::GpParams BenchParams() {
  // configs/bench/multiplexer6.yaml (tests/io/gp_config_test.cc checks the file reads to this).
  gp::GpParams p;
  p.population = 1000;
  p.generations = 100;
  p.steady_state_batch = 6;
  p.max_depth_new = 6;
  p.max_depth_crossover = 12;
  p.max_mutation_depth = 4;
  p.tournament = 7;
  p.crossover_any = 0.3;
  p.crossover_function = 0.5;
  p.copy = 0.05;
  p.mutation = 0.15;
  p.cellular.enabled = true;
  p.cellular.width = 10;
  p.cellular.height = 10;
  p.cellular.neighbourhood = 1;
  return p;
}

TEST(MultiplexerTest, HandWrittenSolutionScores64) {
  MultiplexerExperiment exp(gp::GpParams{});
  // IF(c, x, y) = OR(AND(c, x), AND(NOT c, y)); a bit b is (GE b 0.5).
  const char* text =
      "(ROOT (OR (AND (GE a1 0.5) (OR (AND (GE a0 0.5) (GE d3 0.5))"
      "                              (AND (NOT (GE a0 0.5)) (GE d2 0.5))))"
      "          (AND (NOT (GE a1 0.5)) (OR (AND (GE a0 0.5) (GE d1 0.5))"
      "                                     (AND (NOT (GE a0 0.5)) (GE d0 0.5))))))";
  const gp::Individual ind = gp::ParseSexpr(text, *exp.primitives(), "mux");
  EXPECT_EQ(MultiplexerExperiment::Hits(ind), 64);
  EXPECT_EQ(exp.Summary(ind, 0).substr(0, 11), "64/64 hits,");
  const auto files = exp.BestArtifacts(ind, 1);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].first, "truth_table.txt");
  EXPECT_EQ(files[0].second.find("miss"), std::string::npos);
  // d0 alone is right exactly when the address is 0 or d[address] == d0: 32 + 3 * 8 = 40 cases
  const gp::Individual d0 = gp::ParseSexpr("(ROOT (GE d0 0.5))", *exp.primitives(), "mux");
  EXPECT_EQ(MultiplexerExperiment::Hits(d0), 40);
}

TEST(MultiplexerTest, BenchConfigSolvesSeedsOneAndTwo) {
  MultiplexerExperiment exp(BenchParams());
  ThreadPool pool(2);
  for (std::uint64_t seed : {1u, 2u}) {
    gp::Evolution evo(exp.gp_params(), exp.primitives(), exp.MakeFitness(pool.size()), &pool, seed);
    evo.SetTargetFitness(exp.MaxFitness());
    evo.Initialise();
    while (!evo.Done()) evo.RunGeneration();
    EXPECT_EQ(evo.Best().fitness, 64.0) << "seed " << seed;
    EXPECT_EQ(MultiplexerExperiment::Hits(evo.Best()), 64);
    EXPECT_LT(evo.generation(), 100);
  }
}

}  // namespace
}  // namespace evoball::tasks
