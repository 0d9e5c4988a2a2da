#include "gp/evolution.h"

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <set>
#include <utility>

#include "core/error.h"
#include "core/hash.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "gp/languages.h"
#include "gp/sexpr.h"

namespace evoball::gp {
namespace {

std::shared_ptr<const PrimitiveSet> Language() {
  return MakeControllerLanguage({"s0", "s1", "s2", "s3"}, 2);
}

// Learn bit0 = s0 >= s1 and bit1 = s2 >= 0.5 on 32 fixed vectors, plus a little noise drawn from
// the context (so the test also pins that contexts are the same whatever the thread count).
double Fitness(const Individual& ind, const EvalContext& ctx) {
  Rng cases(1234);
  double hits = 0;
  for (int c = 0; c < 32; ++c) {
    double s[4];
    for (double& v : s) v = cases.Uniform();
    const std::uint32_t want = (s[0] >= s[1] ? 1u : 0u) | (s[2] >= 0.5 ? 2u : 0u);
    const std::uint32_t got = EvaluateControllerBits(ind, s);
    hits += ((got & 1u) == (want & 1u)) + ((got & 2u) == (want & 2u));
  }
  Rng noise = Rng::Derive(ctx.seed, {static_cast<std::uint64_t>(ctx.generation),
                                     static_cast<std::uint64_t>(ctx.individual)});
  return hits + 0.01 * noise.Uniform();
}

std::string Trace(const Evolution& evo) {
  std::string out = ToSexpr(evo.Best(), evo.primitives());
  for (const GenerationStats& s : evo.Stats()) {
    char line[256];
    std::snprintf(line, sizeof line, "%d %a %a %a %a %a %a %lld\n", s.generation, s.best, s.mean,
                  s.median, s.worst, s.mean_size, s.mean_depth,
                  static_cast<long long>(s.evaluations));
    out += line;
  }
  for (int i = 0; i < evo.num_islands(); ++i)
    for (const Individual& ind : evo.Population(i)) out += ToSexpr(ind, evo.primitives());
  return out;
}

std::string RunToEnd(const GpParams& params, int threads, std::uint64_t seed) {
  ThreadPool pool(threads);
  Evolution evo(params, Language(), Fitness, &pool, seed);
  evo.Initialise();
  while (!evo.Done()) evo.RunGeneration();
  return Trace(evo);
}

GpParams Small() {
  GpParams p;
  p.population = 24;
  p.generations = 6;
  return p;
}

struct Variant {
  const char* name;
  GpParams params;
};

std::vector<Variant> Variants() {
  std::vector<Variant> v;
  v.push_back({"steady_state", Small()});
  GpParams g = Small();
  g.loop = Loop::kGenerational;
  g.elitism = 1;
  v.push_back({"generational", g});
  GpParams c = Small();
  c.cellular.enabled = true;
  c.cellular.width = 4;
  c.cellular.height = 1;
  v.push_back({"cellular_steady", c});
  GpParams cg = c;
  cg.loop = Loop::kGenerational;
  cg.cellular.width = 3;
  cg.cellular.height = 2;
  v.push_back({"cellular_generational", cg});
  GpParams isl = Small();
  isl.population = 12;
  isl.islands.count = 3;
  isl.islands.migration_interval = 2;
  isl.islands.migrants = 2;
  v.push_back({"islands", isl});
  return v;
}

TEST(EvolutionTest, BitIdenticalForAnyThreadCount) {
  for (const Variant& v : Variants()) {
    const std::string one = RunToEnd(v.params, 1, 77);
    EXPECT_EQ(one, RunToEnd(v.params, 2, 77)) << v.name;
    EXPECT_EQ(one, RunToEnd(v.params, 3, 77)) << v.name;
    EXPECT_NE(one, RunToEnd(v.params, 1, 78)) << v.name << ": the seed must matter";
  }
}

TEST(EvolutionTest, BatchFitnessGivesTheSameRunAsThePerIndividualFitness) {
  for (const Variant& v : Variants()) {
    const FitnessFn unused = [](const Individual&, const EvalContext&) {
      ADD_FAILURE() << "the per-individual fitness must not be called";
      return 0.0;
    };
    Evolution evo(v.params, Language(), unused, nullptr, 77);
    int calls = 0;
    evo.SetBatchFitness([&calls](const std::vector<const Individual*>& individuals,
                                 const std::vector<EvalContext>& contexts,
                                 std::vector<double>* fitness) {
      ++calls;
      ASSERT_EQ(individuals.size(), contexts.size());
      for (std::size_t i = 0; i < individuals.size(); ++i)
        (*fitness)[i] = Fitness(*individuals[i], contexts[i]);
    });
    evo.Initialise();
    while (!evo.Done()) evo.RunGeneration();
    EXPECT_EQ(Trace(evo), RunToEnd(v.params, 1, 77)) << v.name;
    EXPECT_GE(calls, v.params.generations + 1) << v.name;
  }
}

TEST(EvolutionTest, ResumeIsBitIdentical) {
  for (const Variant& v : Variants()) {
    GpParams params = v.params;
    params.generations = 8;
    const std::string straight = RunToEnd(params, 2, 5);
    std::string state;
    {
      ThreadPool pool(2);
      Evolution evo(params, Language(), Fitness, &pool, 5);
      evo.Initialise();
      for (int g = 0; g < 3; ++g) evo.RunGeneration();
      state = evo.SaveState();
    }
    ThreadPool pool(1);
    Evolution resumed(params, Language(), Fitness, &pool, 5);
    resumed.LoadState(state, "checkpoint");
    EXPECT_EQ(resumed.generation(), 3);
    EXPECT_EQ(resumed.SaveState(), state) << v.name << ": save(load(x)) == x";
    while (!resumed.Done()) resumed.RunGeneration();
    EXPECT_EQ(Trace(resumed), straight) << v.name;
  }
}

TEST(EvolutionTest, LoadStateRejectsOtherConfigsAndCorruption) {
  const GpParams params = Small();
  Evolution evo(params, Language(), Fitness, nullptr, 9);
  evo.Initialise();
  evo.RunGeneration();
  const std::string state = evo.SaveState();
  auto expect_error = [&](const GpParams& p, std::uint64_t seed,
                          std::shared_ptr<const PrimitiveSet> ps, const std::string& text,
                          const char* fragment) {
    Evolution other(p, ps, Fitness, nullptr, seed);
    try {
      other.LoadState(text, "run/checkpoint.txt");
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "run/checkpoint.txt");
      EXPECT_GT(e.line(), 0);
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  GpParams p2 = params;
  p2.tournament = 3;
  expect_error(p2, 9, Language(), state, "other GP parameters");
  expect_error(params, 10, Language(), state, "another seed");
  expect_error(params, 9, MakeControllerLanguage({"s0", "s1", "s2", "x"}, 2), state,
               "another GP language");
  expect_error(params, 9, Language(), state.substr(0, state.size() / 2), "");
  expect_error(params, 9, Language(), "hello\n", "not an evoball GP state");
  std::string broken = state;
  broken.replace(broken.find("(GE"), 3, "(GX");
  expect_error(params, 9, Language(), broken, "unknown function 'GX'");
  // a longer run may resume from a shorter one's state
  GpParams longer = params;
  longer.generations = 20;
  Evolution ok(longer, Language(), Fitness, nullptr, 9);
  EXPECT_NO_THROW(ok.LoadState(state, "x"));
}

TEST(EvolutionTest, SteadyStateCountsAndImproves) {
  GpParams p = Small();
  p.generations = 15;
  Evolution evo(p, Language(), Fitness, nullptr, 3);
  evo.Initialise();
  EXPECT_EQ(evo.Stats()[0].evaluations, 24);
  while (!evo.Done()) evo.RunGeneration();
  ASSERT_EQ(evo.Stats().size(), 16u);
  for (std::size_t g = 1; g < evo.Stats().size(); ++g) {
    const GenerationStats& s = evo.Stats()[g];
    EXPECT_EQ(s.generation, static_cast<int>(g));
    EXPECT_LE(s.evaluations, 24);  // copies are not re-evaluated
    EXPECT_GT(s.evaluations, 10);
    EXPECT_LE(s.worst, s.median);
    EXPECT_LE(s.median, s.best);
  }
  EXPECT_GT(evo.Best().fitness, evo.Stats()[0].mean);
  EXPECT_GE(evo.Best().fitness, evo.Stats().back().best);
  // The best of run is reproduced by re-evaluating it.
  EXPECT_TRUE(evo.Best().evaluated);
  EXPECT_GE(evo.evaluations(), 24 + 15 * 10);
}

TEST(EvolutionTest, ContextsAreUniqueAndWorkersInRange) {
  for (const Variant& v : Variants()) {
    std::mutex mutex;
    std::set<std::pair<int, int>> seen;
    bool ok = true;
    ThreadPool pool(3);
    const int per_generation = v.params.population * v.params.islands.count;
    Evolution evo(
        v.params, Language(),
        [&](const Individual& ind, const EvalContext& ctx) {
          std::lock_guard<std::mutex> lock(mutex);
          ok = ok && ctx.seed == 42 && ctx.worker >= 0 && ctx.worker < 3 && ctx.individual >= 0 &&
               ctx.individual < per_generation;
          ok = ok && seen.insert({ctx.generation, ctx.individual}).second;
          return Fitness(ind, ctx);
        },
        &pool, 42);
    evo.Initialise();
    while (!evo.Done()) evo.RunGeneration();
    EXPECT_TRUE(ok) << v.name;
    EXPECT_EQ(static_cast<std::int64_t>(seen.size()), evo.evaluations()) << v.name;
  }
}

TEST(EvolutionTest, TargetFitnessStopsEarly) {
  GpParams p = Small();
  p.generations = 1000;
  Evolution evo(p, Language(), Fitness, nullptr, 3);
  evo.SetTargetFitness(0.0);
  evo.Initialise();
  EXPECT_TRUE(evo.Done());
}

TEST(EvolutionTest, GenerationalElitismKeepsTheBest) {
  GpParams p = Small();
  p.loop = Loop::kGenerational;
  p.elitism = 2;
  Evolution evo(p, Language(), Fitness, nullptr, 4);
  evo.Initialise();
  double prev = evo.Stats()[0].best;
  while (!evo.Done()) {
    evo.RunGeneration();
    EXPECT_GE(evo.Stats().back().best, prev);
    prev = evo.Stats().back().best;
  }
}

TEST(EvolutionTest, MigrationHooksMoveTheBest) {
  GpParams p = Small();
  p.population = 10;
  p.islands.count = 2;
  p.islands.migrants = 2;
  Evolution evo(p, Language(), Fitness, nullptr, 8);
  evo.SetInternalMigration(false);
  evo.Initialise();
  const auto out = evo.Emigrants(0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_GE(out[0].fitness, out[1].fitness);
  double best0 = -1e9;
  for (const auto& ind : evo.Population(0)) best0 = std::max(best0, ind.fitness);
  EXPECT_EQ(out[0].fitness, best0);
  evo.Immigrate(1, out);
  int found = 0;
  for (const auto& ind : evo.Population(1)) found += ind.SameTrees(out[0]);
  EXPECT_GE(found, 1);
  EXPECT_EQ(evo.Population(1).size(), 10u);
}

TEST(EvolutionTest, ValidateNamesTheKey) {
  auto key_of = [](const GpParams& p) {
    try {
      p.Validate();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(valid)");
  };
  GpParams p;
  EXPECT_EQ(key_of(p), "(valid)");
  p.mutation = 0.55;  // table 8.1 literally: sums to 1.1
  EXPECT_EQ(key_of(p), "mutation");
  p = GpParams{};
  p.max_depth_crossover = 4;
  EXPECT_EQ(key_of(p), "max_depth_crossover");
  p = GpParams{};
  p.cellular.enabled = true;
  p.cellular.width = 7;
  EXPECT_EQ(key_of(p), "cellular.width");
  p = GpParams{};
  p.tournament = 0;
  EXPECT_EQ(key_of(p), "tournament");
  p = GpParams{};
  p.islands.migrants = 30;
  EXPECT_EQ(key_of(p), "islands.migrants");
  p = GpParams{};
  p.min_depth_new = 1;
  p.max_depth_new = 1;  // controller trees need 2 levels
  EXPECT_THROW(Evolution(p, Language(), Fitness, nullptr, 1), InputError);
}

TEST(EvolutionTest, GoldenHashOfARun) {
  Fnv1a h;
  h.Add(RunToEnd(Small(), 1, 2026));
  EXPECT_EQ(h.value(), 9775161407545907857u) << "golden hash: update only for a deliberate change";
}

}  // namespace
}  // namespace evoball::gp
