#include "app/run_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/thread_pool.h"
#include "gp/evolution.h"
#include "gp/sexpr.h"
#include "io/files.h"
#include "io/run_folder.h"
#include "support/test_dir.h"

namespace evoball::app {
namespace {

const std::string kMultiplexer =
    std::string(EVOBALL_SOURCE_DIR) + "/configs/bench/multiplexer6.yaml";
const std::string kHoming = std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml";

RunOptions NewRun(const std::string& config, const std::string& out,
                  std::vector<std::string> sets = {}) {
  RunOptions o;
  o.config = config;
  o.out = out;
  o.sets = std::move(sets);
  o.seed = 3;
  o.command_line = {"evoball", "evolve", config};
  return o;
}

// a small session run to the end: evolution, per-generation records, finish.
std::string RunToEnd(RunSession& session, gp::Evolution* evolution) {
  evolution->Initialise();
  session.RecordGeneration(evolution->Stats(), evolution->Best(), evolution->generation());
  while (!evolution->Done()) {
    evolution->RunGeneration();
    session.RecordGeneration(evolution->Stats(), evolution->Best(), evolution->generation());
  }
  return session.Finish(evolution->Stats(),
                        session.experiment().SelectBestOfRun(*evolution, session.run().seed),
                        evolution->generation());
}

TEST(HeldOutSeedTest, DerivedFromTheRunSeedAndDistinctFromIt) {
  EXPECT_EQ(HeldOutSeed(7), HeldOutSeed(7));
  EXPECT_NE(HeldOutSeed(7), HeldOutSeed(8));
  EXPECT_NE(HeldOutSeed(7), 7u);
  EXPECT_NE(HeldOutSeed(0), 0u);
}

TEST(RunSessionTest, BadInputFailsBeforeAnythingIsWritten) {
  io::TestDir dir;
  const std::string out = dir / "run";
  EXPECT_THROW(RunSession(NewRun(kMultiplexer, out, {"gp.population=-4"}), true), InputError);
  EXPECT_THROW(RunSession(NewRun(kMultiplexer, out, {"no_such_key=1"}), true), InputError);
  EXPECT_EQ(io::InspectPath(out), io::PathState::kAbsent);
  RunOptions none;
  EXPECT_THROW(RunSession(none, true), InputError);
}

TEST(RunSessionTest, PerGenerationBestCarriesGenerationAndFitnessOnly) {
  io::TestDir dir;
  RunSession session(NewRun(kMultiplexer, dir / "run", {"gp.population=100"}), true);
  session.Begin(1);
  gp::Individual best =
      gp::ParseSexpr("(ROOT (GE d0 0.5))", *session.experiment().primitives(), "test");
  best.fitness = 40.0;
  gp::GenerationStats row;
  row.best = 40.0;
  session.RecordGeneration({row}, best, 0);
  const std::string text = io::ReadFile(dir / "run/best.sexpr");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "; evoball best individual after generation 0: fitness 40");
  EXPECT_EQ(text.find("hits"), std::string::npos) << text;  // no summary: nothing re-evaluated
  EXPECT_NE(io::ReadFile(dir / "run/provenance.json").find("\"running\""), std::string::npos);
}

TEST(RunSessionTest, FinishedRunWritesLabelledFigures) {
  io::TestDir dir;
  RunSession session(NewRun(kMultiplexer, dir / "run", {"gp.population=100", "gp.generations=2"}),
                     true);
  ThreadPool pool(1);
  gp::Evolution evolution(session.experiment().gp_params(), session.experiment().primitives(),
                          session.experiment().MakeFitness(1), &pool, session.run().seed);
  session.Begin(1);
  const std::string lines = RunToEnd(session, &evolution);
  EXPECT_EQ(lines.rfind("run folder: " + (dir / "run") + "\nevolution best: ", 0), 0u) << lines;
  EXPECT_NE(lines.find("\nbest fitness: "), std::string::npos) << lines;
  EXPECT_NE(lines.find("best of run, the evolution's best, not re-evaluated"), std::string::npos);
  EXPECT_NE(lines.find("\nheld out: "), std::string::npos) << lines;
  EXPECT_NE(lines.find("/64 hits"), std::string::npos) << lines;
  const std::string best = io::ReadFile(dir / "run/best.sexpr");
  EXPECT_NE(best.find("\n; evolution best: "), std::string::npos) << best;
  EXPECT_NE(best.find("\n; held out: "), std::string::npos) << best;
  EXPECT_NE(io::ReadFile(dir / "run/provenance.json").find("\"finished\""), std::string::npos);
  EXPECT_NE(io::ReadFile(dir / "run/log.txt").find("best fitness: "), std::string::npos);
}

// RunLocalEvolution: one reporter call per generation (0 included), the lines logged as shown,
// stop() honoured after a generation with a resumable checkpoint.
TEST(RunSessionTest, LocalEvolutionReportsEveryGenerationAndStopsWhenAsked) {
  io::TestDir dir;
  RunSession session(NewRun(kMultiplexer, dir / "run",
                            {"gp.population=100", "gp.generations=3", "stop_at_max_fitness=false"}),
                     true);
  std::vector<GenerationProgress> seen;
  std::vector<std::string> messages;
  session.SetReporter({[&](const GenerationProgress& p) { seen.push_back(p); },
                       [&](const std::string& m) { messages.push_back(m); }});
  const LocalRun run = RunLocalEvolution(session, 1, [&] { return seen.size() == 2; });
  EXPECT_TRUE(run.interrupted);
  EXPECT_EQ(run.generation, 1);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].generation, 0);
  EXPECT_EQ(seen[1].generation, 1);
  EXPECT_EQ(seen[1].total, 3);
  EXPECT_EQ(seen[1].evaluations, static_cast<long long>(run.stats[1].evaluations));
  EXPECT_GE(seen[1].best, run.stats[1].best);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0], "evolving multiplexer6 (seed 3, 1 thread) into " + (dir / "run"));
  EXPECT_NE(messages[1].find("continue with: evoball evolve --resume"), std::string::npos);
  const std::string log = io::ReadFile(dir / "run/log.txt");
  EXPECT_NE(log.find("Z " + FormatProgress(seen[1]) + "\n"), std::string::npos) << log;
  EXPECT_NE(log.find("Z " + messages[0] + "\n"), std::string::npos) << log;
  EXPECT_NE(io::ReadFile(dir / "run/provenance.json").find("\"interrupted\""), std::string::npos);
  EXPECT_NE(io::ReadFile(dir / "run/checkpoint.state").find("generation=1 "), std::string::npos);
}

// the held-out check and best_trials.csv are over the same trials, neither the run seed's.
TEST(RunSessionTest, HeldOutCheckAgreesWithBestTrials) {
  io::TestDir dir;
  RunSession session(NewRun(kHoming, dir / "run",
                            {"gp.population=10", "gp.generations=1", "trials.repeats=1",
                             "trials.select_candidates=2", "trials.select_repeats=1",
                             "stop_at_max_fitness=false"}),
                     true);
  ThreadPool pool(1);
  gp::Evolution evolution(session.experiment().gp_params(), session.experiment().primitives(),
                          session.experiment().MakeFitness(1), &pool, session.run().seed);
  session.Begin(1);
  const std::string lines = RunToEnd(session, &evolution);
  const std::string trials = io::ReadFile(dir / "run/best_trials.csv");
  EXPECT_NE(trials.find(std::to_string(HeldOutSeed(3))), std::string::npos) << trials;
  EXPECT_NE(lines.find("(trials seed " + std::to_string(HeldOutSeed(3))), std::string::npos)
      << lines;
  EXPECT_NE(lines.find("re-evaluated: best of up to 2 candidates"), std::string::npos) << lines;
  // the verdict counts what best_trials.csv lists: its rows with reached_ball = 1
  const std::size_t at = lines.find("homing: ");
  ASSERT_NE(at, std::string::npos) << lines;
  const int reached = std::stoi(lines.substr(at + 8));
  const int trials_judged = std::stoi(lines.substr(lines.find('/', at) + 1));
  std::vector<std::vector<std::string>> table;
  std::size_t pos = 0;
  while (pos < trials.size()) {
    const std::size_t eol = trials.find('\n', pos);
    const std::string line = trials.substr(pos, eol - pos);
    pos = eol == std::string::npos ? trials.size() : eol + 1;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::size_t c = 0;
    for (;;) {
      const std::size_t comma = line.find(',', c);
      cells.push_back(line.substr(c, comma == std::string::npos ? comma : comma - c));
      if (comma == std::string::npos) break;
      c = comma + 1;
    }
    table.push_back(cells);
  }
  ASSERT_GE(table.size(), 2u) << trials;
  std::size_t column = 0;
  while (column < table[0].size() && table[0][column] != "reached_ball") ++column;
  ASSERT_LT(column, table[0].size()) << trials;
  int listed = 0;
  for (std::size_t r = 1; r < table.size(); ++r) listed += table[r].at(column) == "1";
  EXPECT_EQ(reached, listed) << lines << trials;
  EXPECT_EQ(trials_judged, static_cast<int>(table.size()) - 1) << lines << trials;
}

TEST(RunSessionTest, SecondWriterIsRefusedAndTouchesNothing) {
  io::TestDir dir;
  RunSession first(NewRun(kMultiplexer, dir / "run"), true);
  first.Begin(1);
  const std::string config = io::ReadFile(dir / "run/config.yaml");
  RunOptions again = NewRun(kMultiplexer, dir / "run", {"seed=9"});
  again.seed = 9;
  again.force = true;
  RunSession second(again, true);  // validation alone does not touch the folder
  try {
    second.Begin(1);
    FAIL() << "a second writer got the folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(dir / "run"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::ReadFile(dir / "run/config.yaml"), config);
  EXPECT_TRUE(io::FileExists(dir / "run/provenance.json"));
}

TEST(RunSessionTest, UnboundedMaximumNeverBecomesATarget) {
  io::TestDir dir;
  RunSession bounded(NewRun(kMultiplexer, dir / "a"), true);
  ASSERT_TRUE(bounded.TargetFitness().has_value());
  EXPECT_EQ(*bounded.TargetFitness(), 64.0);
  RunSession off(NewRun(kMultiplexer, dir / "b", {"stop_at_max_fitness=false"}), true);
  EXPECT_FALSE(off.TargetFitness().has_value());
}

TEST(RunSessionTest, StopAtFitnessIsTheLowerTarget) {
  io::TestDir dir;
  RunSession lower(NewRun(kMultiplexer, dir / "a", {"stop_at_fitness=40"}), true);
  ASSERT_TRUE(lower.TargetFitness().has_value());
  EXPECT_EQ(*lower.TargetFitness(), 40.0);
  RunSession above(NewRun(kMultiplexer, dir / "b", {"stop_at_fitness=100"}), true);
  EXPECT_EQ(above.TargetFitness().value_or(0.0), 64.0) << "the maximum is lower";
  RunSession alone(
      NewRun(kMultiplexer, dir / "c", {"stop_at_max_fitness=false", "stop_at_fitness=40"}), true);
  EXPECT_EQ(alone.TargetFitness().value_or(0.0), 40.0);
}

// a run with stop_at_fitness ends (finished, not interrupted) at the first generation whose best
// reaches it.
TEST(RunSessionTest, LocalEvolutionStopsAtTheFitnessTarget) {
  io::TestDir dir;
  RunSession session(NewRun(kMultiplexer, dir / "run",
                            {"gp.population=100", "gp.generations=30", "stop_at_max_fitness=false",
                             "stop_at_fitness=40"}),
                     true);
  const LocalRun run = RunLocalEvolution(session, 1, {});
  EXPECT_FALSE(run.interrupted);
  ASSERT_FALSE(run.stats.empty());
  EXPECT_LT(run.generation, 30);
  EXPECT_GE(run.stats.back().best, 40.0);
  for (std::size_t g = 0; g + 1 < run.stats.size(); ++g) EXPECT_LT(run.stats[g].best, 40.0) << g;
  EXPECT_NE(io::ReadFile(dir / "run/provenance.json").find("\"finished\""), std::string::npos);
}

}  // namespace
}  // namespace evoball::app
